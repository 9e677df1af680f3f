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
