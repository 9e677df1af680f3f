# The generic CSP engine: a static library that knows nothing of TERMES, and depends on nothing
# but the C++20 standard library. It builds inside the project and on its own:
# `add_subdirectory(<repository>/csp)` in another project gives the target termes::csp
# (docs/csp-tutorial.md); installed, `find_package(termes COMPONENTS csp)` gives the same.
add_library(termes_csp STATIC
  src/binary_network.cpp
  src/branchers.cpp
  src/domain_store.cpp
  src/domain_view.cpp
  src/kernel.cpp
  src/model.cpp
  src/search.cpp
  src/solver.cpp
  src/variable_orderings.cpp)
add_library(termes::csp ALIAS termes_csp)
set_target_properties(termes_csp PROPERTIES EXPORT_NAME csp)
# The public headers (installed as include/csp/*.hpp); src/ holds the private ones.
file(GLOB termes_csp_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/csp/*.hpp)
target_sources(termes_csp PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include
                                 FILES ${termes_csp_headers})
target_include_directories(termes_csp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(termes_csp PUBLIC cxx_std_20)
# The project's warning set when built inside it; another project brings its own.
if(TARGET termes_warnings)
  target_link_libraries(termes_csp PRIVATE $<BUILD_INTERFACE:termes_warnings>)
endif()
