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

# The page of the construction replay (termes/replay.hpp) is written and edited as HTML,
# termes/src/replay_page.html, and compiled in as one string literal.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/replay_page.html TERMES_REPLAY_PAGE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/src/replay_page.html)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/replay_page.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/replay_page.cpp @ONLY)
target_sources(termes_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/replay_page.cpp)
