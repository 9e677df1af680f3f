# libFuzzer harnesses (docs/results.md, "Fuzzing"). Only with -DTERMES_FUZZ=ON and clang: the
# `fuzz` preset compiles the whole project with -fsanitize=fuzzer-no-link,address,undefined;
# the harnesses alone link libFuzzer's main (-fsanitize=fuzzer).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TERMES_FUZZ needs clang++ (libFuzzer); use the fuzz preset")
endif()

set(termes_fuzz_harnesses structure_text map_json probabilities compile_pipeline)
foreach(harness ${termes_fuzz_harnesses})
  add_executable(fuzz_${harness} fuzz_${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE termes_libraries termes_warnings)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
list(TRANSFORM termes_fuzz_harnesses PREPEND fuzz_ OUTPUT_VARIABLE termes_fuzz_targets)
add_custom_target(fuzz_harnesses DEPENDS ${termes_fuzz_targets})
