# termes/: the TERMES domain, one static library per folder of src/ (and of include/termes/),
# split by what each needs, so that Eigen, NLopt, nlohmann-json and CaDiCaL reach only the code
# that uses them (docs/architecture.md):
#   model         structures, maps, the one validator, the faces of the location graph, errors
#   io            the structure text format, map JSON, ASCII/SVG and isometric pictures
#   compilers     the compiler interface and run_compiler (compilers/compiler.hpp)
#   csp_models    the Edge-CSP and Location-CSP models on the csp/ engine (Sec. 4, 5)
#   exact         the default compiler: its certificates, the face encoding, the SAT compiler
#   construction  Sec. 8: transition probabilities, their optimisation, the simulator, replays
#   generators    structure families
#   repair        the fewest height changes that make a structure buildable
# Every .cpp of a folder belongs to that folder's library.
set(termes_include_dir ${CMAKE_CURRENT_SOURCE_DIR}/include)

# termes_add_library(NAME FOLDER): the static library NAME of the sources in src/FOLDER.
function(termes_add_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${folder}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${termes_include_dir})
  target_link_libraries(${name} PRIVATE termes_warnings)
endfunction()

termes_add_library(termes_model model)
target_link_libraries(termes_model PUBLIC fmt::fmt Boost::headers)

termes_add_library(termes_io io)
target_link_libraries(termes_io PUBLIC termes_model nlohmann_json::nlohmann_json)

termes_add_library(termes_compilers compilers)
target_link_libraries(termes_compilers PUBLIC termes_model)

termes_add_library(termes_csp_models compilers/csp_models)
target_link_libraries(termes_csp_models PUBLIC termes_compilers termes_csp)

termes_add_library(termes_construction construction)
target_link_libraries(termes_construction PUBLIC termes_model Eigen3::Eigen
                      PRIVATE termes_io NLopt::nlopt)
# The page of the construction replay (construction/replay.hpp) is written and edited as HTML,
# src/construction/replay_page.html, and compiled in as one string literal.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/construction/replay_page.html TERMES_REPLAY_PAGE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/src/construction/replay_page.html)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/construction/replay_page.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/replay_page.cpp @ONLY)
target_sources(termes_construction PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/replay_page.cpp)

# The certificates are their own library: the generators use them to label what they make.
add_library(termes_certificates STATIC src/compilers/exact/certificates.cpp)
target_include_directories(termes_certificates PUBLIC ${termes_include_dir})
target_link_libraries(termes_certificates PUBLIC termes_model PRIVATE termes_warnings)

termes_add_library(termes_exact compilers/exact)
get_target_property(exact_sources termes_exact SOURCES)
list(FILTER exact_sources EXCLUDE REGEX "/certificates\\.cpp$")
set_property(TARGET termes_exact PROPERTY SOURCES ${exact_sources})
target_link_libraries(termes_exact
  PUBLIC termes_compilers termes_certificates termes_csp_models termes_construction
  PRIVATE CaDiCaL::cadical)

termes_add_library(termes_generators generators)
target_link_libraries(termes_generators PUBLIC termes_model PRIVATE termes_certificates)

termes_add_library(termes_repair repair)
target_link_libraries(termes_repair PUBLIC termes_compilers PRIVATE termes_exact CaDiCaL::cadical)
