# bfd/: the breadth-first-disassembly compilers (Sec. 6: bfd0, bfd, bfd-planar) and the greedy
# policies that exact runs; and, at the top of the libraries, the registry of all compilers.
file(GLOB termes_bfd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB termes_bfd_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/bfd/*.hpp)
list(FILTER termes_bfd_sources EXCLUDE REGEX "/registry\\.cpp$")
list(FILTER termes_bfd_headers EXCLUDE REGEX "/registry\\.hpp$")
add_library(termes_bfd STATIC ${termes_bfd_sources})
target_sources(termes_bfd PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include
                                 FILES ${termes_bfd_headers})
target_link_libraries(termes_bfd PUBLIC termes_compilers
                      PRIVATE $<BUILD_INTERFACE:termes_warnings> fmt::fmt)

# The registry knows every compiler, so it links them all; its interface is the Compiler one
# (bfd/registry.hpp). Installed, it is termes::compilers (cmake/install.cmake).
add_library(termes_registry STATIC src/registry.cpp)
target_sources(termes_registry PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      FILES ${CMAKE_CURRENT_SOURCE_DIR}/include/bfd/registry.hpp)
target_link_libraries(termes_registry PUBLIC termes_compilers
                      PRIVATE termes_bfd termes_exact termes_csp_models
                              $<BUILD_INTERFACE:termes_warnings>)

# Everything of csp/, termes/ and bfd/, for the programs, the tests, the Python module and the
# benchmarks, which also use fmt themselves.
add_library(termes_libraries INTERFACE)
target_link_libraries(termes_libraries INTERFACE termes_registry termes_bfd termes_exact
                      termes_certificates termes_csp_models termes_csp termes_io termes_generators
                      termes_construction termes_construction_quality termes_repair fmt::fmt)
