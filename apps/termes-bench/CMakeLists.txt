# `termes-bench`: the benchmark program (docs/bench.md). scaling/ holds its logic, this folder
# its command-line front end.
add_subdirectory(scaling)
file(GLOB termes_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(termes-bench ${termes_bench_sources})
target_link_libraries(termes-bench PRIVATE termes_scaling termes_libraries termes_front_end
                      termes_warnings)
