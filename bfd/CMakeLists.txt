# bfd/: the breadth-first-disassembly compilers (Sec. 6: bfd0, bfd, bfd-planar) and the greedy
# policies that exact runs; and, at the top of the libraries, the registry of all compilers.
file(GLOB termes_bfd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER termes_bfd_sources EXCLUDE REGEX "/registry\\.cpp$")
add_library(termes_bfd STATIC ${termes_bfd_sources})
target_include_directories(termes_bfd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(termes_bfd PUBLIC termes_compilers PRIVATE termes_warnings)

# The registry knows every compiler, so it links them all.
add_library(termes_registry STATIC src/registry.cpp)
target_include_directories(termes_registry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(termes_registry PUBLIC termes_bfd termes_exact termes_csp_models
                      PRIVATE termes_warnings)

# Everything of termes/ and bfd/, for the programs, the tests and the Python module.
add_library(termes_libraries INTERFACE)
target_link_libraries(termes_libraries INTERFACE termes_registry termes_io termes_generators
                      termes_construction termes_repair)
