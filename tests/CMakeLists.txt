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
  # --warn NoTests: a ctest entry whose name matches no test case fails instead of passing.
  catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests)
endfunction()

foreach(folder csp termes bfd apps browser)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

add_test(NAME test_names_have_no_semicolons
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)
