# One Catch2 executable per folder, mirroring the source tree.
# Test cases are registered with ctest one by one (catch_discover_tests).
add_library(termes_catch_main STATIC catch_main.cpp)
target_link_libraries(termes_catch_main PUBLIC Catch2::Catch2)

# termes_add_test_executable(NAME SOURCES... LIBRARIES ...)
function(termes_add_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE termes_catch_main termes_warnings ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE
    TERMES_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TERMES_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Build time (docs/results.md, "CI"): the test files of one executable are compiled as a few
  # unity files of up to 8 sources each, so the Catch2 header and the heavy headers of the
  # libraries (Boost.Graph, Eigen, fmt, nlohmann/json) are parsed, and their templates
  # instantiated and optimised, once per batch rather than once per file. The files of a batch
  # share one translation unit: helpers in anonymous namespaces need distinct names.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  # --warn NoTests: a ctest entry whose name matches no test case fails instead of passing.
  catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests)
endfunction()

foreach(folder csp termes bfd apps browser)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# The layout of .clang-format (Debian's clang-format 14; build.sh installs it). Skipped without it.
find_program(CLANG_FORMAT NAMES clang-format-14 clang-format)
if(CLANG_FORMAT)
  add_test(NAME sources_follow_clang_format
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${CLANG_FORMAT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
endif()

add_test(NAME test_names_have_no_semicolons
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)

# The installed package as its users see it (cmake/install.cmake, tests/consumer): the build
# installed into a prefix in the build folder, and the consumer project, a CMake project of its
# own, configured against it from scratch, built and run (its own ctest), three ways. Packages a
# library must not need are made unfindable (CMAKE_DISABLE_FIND_PACKAGE_...): the compilers
# build without Eigen and NLopt, the engine without any package at all, also as
# add_subdirectory(csp) of another project.
if(TERMES_PACKAGING_TESTS)
  set(consumer_prefix ${CMAKE_CURRENT_BINARY_DIR}/consumer/prefix)
  add_test(NAME install_to_prefix
           COMMAND sh -c "rm -rf \"$1\" && \"$0\" --install \"$2\" --prefix \"$1\" >/dev/null"
                   ${CMAKE_COMMAND} ${consumer_prefix} ${PROJECT_BINARY_DIR})
  set_tests_properties(install_to_prefix PROPERTIES FIXTURES_SETUP termes_installed)

  # Without optimisation (no build type): the programs are small, and the engine's sources
  # compile faster for add_subdirectory(csp).
  set(consumer_common -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                      -DCMAKE_CXX_FLAGS=-Wall\ -Wextra\ -Wpedantic\ -Werror)
  set(consumer_without_outside_packages)
  foreach(package Boost fmt nlohmann_json Eigen3 NLopt CaDiCaL)
    list(APPEND consumer_without_outside_packages -DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON)
  endforeach()
  set(consumer_installed_options -DCMAKE_PREFIX_PATH=${consumer_prefix}
      -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON)
  set(consumer_csp_only_options -DCMAKE_PREFIX_PATH=${consumer_prefix}
      -DCONSUMER_WITH_COMPILERS=OFF ${consumer_without_outside_packages})
  set(consumer_csp_add_subdirectory_options -DCONSUMER_CSP_SOURCE_DIR=${PROJECT_SOURCE_DIR}/csp
      -DCONSUMER_WITH_COMPILERS=OFF ${consumer_without_outside_packages})
  foreach(variant installed csp_only csp_add_subdirectory)
    set(folder ${CMAKE_CURRENT_BINARY_DIR}/consumer/${variant})
    add_test(NAME consumer_${variant}
             COMMAND sh -c "rm -rf \"$0\" && exec \"$@\"" ${folder}
                     ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                     ${folder} --build-generator ${CMAKE_GENERATOR}
                     --build-options ${consumer_common} ${consumer_${variant}_options}
                     --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
    set_tests_properties(consumer_${variant} PROPERTIES TIMEOUT 300)
    if(NOT variant STREQUAL "csp_add_subdirectory")
      set_tests_properties(consumer_${variant} PROPERTIES FIXTURES_REQUIRED termes_installed)
    endif()
  endforeach()
endif()

# bench/fig4/slurm-array.sh on a one-node Slurm cluster started and stopped by the test
# (tests/slurm/fig4_on_slurm.sh; skipped, exit 77, where Slurm cannot start). It occupies the
# machine's cores while it runs, so it runs alone.
if(TERMES_PACKAGING_TESTS)
  add_test(NAME fig4_on_slurm
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/fig4_on_slurm.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:termes-bench> ${CMAKE_CURRENT_BINARY_DIR}/slurm)
  set_tests_properties(fig4_on_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
endif()
