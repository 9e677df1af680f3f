# termes/: the TERMES domain (structures, maps, the one validator, formats, generators,
# certificates, the compiler interface, the CSP models, probabilities and simulation).
# Every src/*.cpp belongs to the library.
file(GLOB termes_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(termes_core STATIC ${termes_core_sources})
target_include_directories(termes_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(termes_core
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json Boost::headers Eigen3::Eigen NLopt::nlopt
  PRIVATE termes_warnings CaDiCaL::cadical)
if(TARGET termes_csp)
  target_link_libraries(termes_core PUBLIC termes_csp)
endif()
