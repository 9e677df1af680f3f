# The generic CSP engine: a static library that knows nothing of TERMES.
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
target_include_directories(termes_csp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(termes_csp PUBLIC cxx_std_20)
target_link_libraries(termes_csp PRIVATE termes_warnings)
