# The logic of termes-bench that does not print: size ladders, the fig4 experiment, sharding,
# isolated runs (one child process per run), CSV rows, per-size statistics and the log-log
# slope. Its own library, so that the tests (tests/apps) check it without the front end.
file(GLOB termes_scaling_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(termes_scaling STATIC ${termes_scaling_sources})
target_include_directories(termes_scaling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(termes_scaling PUBLIC termes_libraries PRIVATE termes_warnings)
