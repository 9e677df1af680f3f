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
# Every .cpp of a folder belongs to that folder's library, and every header of the folder's
# include/termes/FOLDER to its interface (a header file set, installed as include/termes/FOLDER;
# cmake/install.cmake), except where a library is carved out of a folder below.
#
# Dependencies: PUBLIC where a public header includes them (Boost.Graph in model/grid.hpp,
# nlohmann/json_fwd.hpp in io/map_json.hpp, Eigen in construction/probabilities.hpp, the engine in
# csp_models/map_csp.hpp), PRIVATE otherwise. Header-only libraries used privately are wrapped in
# $<BUILD_INTERFACE:...>: they are needed to compile the library, never to link with it, so the
# installed package does not ask its users for them.
set(termes_include_dir ${CMAKE_CURRENT_SOURCE_DIR}/include)

# termes_add_library(NAME FOLDER [EXCEPT STEM...]): the static library NAME of the sources in
# src/FOLDER and the headers in include/termes/FOLDER, without the files named STEM.cpp/STEM.hpp.
function(termes_add_library name folder)
  cmake_parse_arguments(ARG "" "" "EXCEPT" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${folder}/*.cpp)
  file(GLOB headers CONFIGURE_DEPENDS ${termes_include_dir}/termes/${folder}/*.hpp)
  foreach(stem ${ARG_EXCEPT})
    list(FILTER sources EXCLUDE REGEX "/${stem}\\.cpp$")
    list(FILTER headers EXCLUDE REGEX "/${stem}\\.hpp$")
  endforeach()
  add_library(${name} STATIC ${sources})
  termes_add_headers(${name} ${headers})
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:termes_warnings>)
endfunction()

# termes_add_headers(NAME HEADER...): HEADER... (under include/) are part of NAME's interface.
function(termes_add_headers name)
  target_sources(${name} PUBLIC FILE_SET HEADERS BASE_DIRS ${termes_include_dir} FILES ${ARGN})
endfunction()

termes_add_library(termes_model model)
target_link_libraries(termes_model PUBLIC Boost::headers PRIVATE fmt::fmt)

termes_add_library(termes_io io)
target_link_libraries(termes_io PUBLIC termes_model nlohmann_json::nlohmann_json PRIVATE fmt::fmt)

termes_add_library(termes_compilers compilers)
target_link_libraries(termes_compilers PUBLIC termes_model PRIVATE fmt::fmt)

termes_add_library(termes_csp_models compilers/csp_models)
target_link_libraries(termes_csp_models PUBLIC termes_compilers termes_csp PRIVATE fmt::fmt)

# Sec. 8 is two libraries. termes_construction_quality is the construction-time estimate that
# exact uses to choose among maps (construction/construction_quality.hpp, its interface, needs
# neither Eigen nor NLopt), with what it is computed from: the visiting probabilities (Eigen,
# inside) and the projected gradient. termes_construction is the rest: the interface of the
# probabilities and their optimisation (Eigen's sparse matrices in probabilities.hpp), SLSQP
# (NLopt, construction/slsqp.cpp), the simulator, replays, heatmaps. So the compilers, which
# link only the estimate, reach neither NLopt nor Eigen.
set(termes_construction_quality_stems construction_quality probabilities optimization)
list(TRANSFORM termes_construction_quality_stems PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/construction/
     OUTPUT_VARIABLE termes_construction_quality_sources)
list(TRANSFORM termes_construction_quality_sources APPEND .cpp)
add_library(termes_construction_quality STATIC ${termes_construction_quality_sources})
termes_add_headers(termes_construction_quality
                   ${termes_include_dir}/termes/construction/construction_quality.hpp)
target_link_libraries(termes_construction_quality PUBLIC termes_model
                      PRIVATE $<BUILD_INTERFACE:termes_warnings> $<BUILD_INTERFACE:Eigen3::Eigen>
                              fmt::fmt)

termes_add_library(termes_construction construction EXCEPT ${termes_construction_quality_stems})
# probabilities.hpp and optimization.hpp are this library's interface (their code is compiled
# into termes_construction_quality, which this library links).
termes_add_headers(termes_construction ${termes_include_dir}/termes/construction/probabilities.hpp
                   ${termes_include_dir}/termes/construction/optimization.hpp)
target_link_libraries(termes_construction PUBLIC termes_model termes_construction_quality
                      Eigen3::Eigen PRIVATE termes_io NLopt::nlopt fmt::fmt
                      $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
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
termes_add_headers(termes_certificates ${termes_include_dir}/termes/compilers/exact/certificates.hpp)
target_link_libraries(termes_certificates PUBLIC termes_model
                      PRIVATE $<BUILD_INTERFACE:termes_warnings> fmt::fmt)

termes_add_library(termes_exact compilers/exact EXCEPT certificates)
target_link_libraries(termes_exact PUBLIC termes_compilers
                      PRIVATE termes_certificates termes_csp_models termes_construction_quality
                              CaDiCaL::cadical fmt::fmt)

termes_add_library(termes_generators generators)
target_link_libraries(termes_generators PUBLIC termes_model PRIVATE termes_certificates fmt::fmt)

termes_add_library(termes_repair repair)
target_link_libraries(termes_repair PUBLIC termes_compilers
                      PRIVATE termes_exact CaDiCaL::cadical fmt::fmt)
