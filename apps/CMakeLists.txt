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

# The allocator of the programs that compile structures (TERMES_MIMALLOC, CMakeLists.txt).
# Linked as a shared library, it takes the place of malloc for the whole process; the
# program's own operator new keeps std::bad_alloc when memory runs out (common/operator_new.cpp).
add_library(termes_allocator INTERFACE)
if(TERMES_MIMALLOC)
  target_link_libraries(termes_allocator INTERFACE mimalloc)
  target_sources(termes_allocator INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/operator_new.cpp)
endif()
foreach(app termes termes-bench)
  if(TARGET ${app})
    target_link_libraries(${app} PRIVATE termes_allocator)
  endif()
endforeach()
