# Thin command-line front ends; each lives in its own folder. common/ holds what they share.
add_library(termes_front_end INTERFACE)
target_include_directories(termes_front_end INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(termes_front_end INTERFACE CLI11::CLI11)
# `--version` of every program.
target_compile_definitions(termes_front_end INTERFACE TERMES_VERSION="${PROJECT_VERSION}")

foreach(app termes termes-bench csp-examples)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt)
    add_subdirectory(${app})
  endif()
endforeach()
