# Every test_*.cpp of this folder goes into one Catch2 executable.
file(GLOB apps_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(apps_test_sources)
  # termes_scaling: termes-bench's isolated runs are also tested directly (test_isolated_run).
  termes_add_test_executable(apps_tests SOURCES ${apps_test_sources}
                             LIBRARIES termes_libraries termes_scaling)
endif()
if(TARGET apps_tests)
  # The CLI tests run the real programs.
  foreach(program termes termes-bench csp-examples)
    if(TARGET ${program})
      add_dependencies(apps_tests ${program})
    endif()
  endforeach()
endif()
