# Every test_*.cpp of this folder goes into one Catch2 executable.
file(GLOB termes_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(termes_test_sources)
  termes_add_test_executable(termes_tests SOURCES ${termes_test_sources} LIBRARIES termes_libraries)
endif()
