cmake_minimum_required(VERSION 3.25)
project(termes VERSION 0.1.0
        DESCRIPTION "Compilers and tools for TERMES robot-collective structures"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TERMES_WERROR "Treat compiler warnings as errors" OFF)
option(TERMES_BUILD_TESTS "Build the Catch2 test suite" ON)
option(TERMES_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; see the fuzz preset)" OFF)
option(TERMES_PYTHON "Build the Python module `termes` (pybind11; see docs/python.md)" ON)
option(TERMES_PACKAGING_TESTS "Test the installed package, the Debian packages, pip install and the fig4 run on Slurm (they need the whole build; off in the asan preset)" ON)
option(TERMES_MIMALLOC "Link termes and termes-bench with mimalloc (Debian libmimalloc-dev) in place of glibc's malloc" ON)

# The Python module is a shared object that links the static libraries of the project, so
# their code must be position independent.
if(TERMES_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # With -fPIC, GCC assumes that any exported function may be replaced at load time and stops
  # inlining such functions within their own file; nothing here relies on that interposition.
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endif()

# Every target of the project links this to get the same warning set.
add_library(termes_warnings INTERFACE)
target_compile_options(termes_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${TERMES_WERROR}>:-Werror>)

# Dependencies: Debian 12 packages (see README.md and .ci/install-dependencies).
find_package(Boost 1.74 REQUIRED)          # header-only parts of Boost.Graph
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
# CaDiCaL (Debian libcadical-dev) ships a static library and one header, no CMake package:
# cmake/FindCaDiCaL.cmake finds it (and is installed for the package's users).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(CaDiCaL REQUIRED)
# mimalloc replaces malloc in the programs that compile structures: CaDiCaL allocates every
# clause and every watch list on its own, and glibc's per-block overhead and scattered freed
# blocks cost about 15% of the peak memory at 10^6 locations, and time (docs/results.md, "The
# sat compiler"). Off in the sanitizer presets, whose runtimes replace malloc themselves.
if(TERMES_MIMALLOC)
  find_package(mimalloc 2 REQUIRED)
endif()

add_subdirectory(csp)
add_subdirectory(termes)
add_subdirectory(bfd)
# Build time (docs/results.md, "CI"): every file of the command-line programs includes CLI11,
# whose header-only parser each file compiles anew (up to 110 s a file in the asan preset, 20 s
# in Release). Their files are compiled as unity builds: one translation unit per program of up
# to 8 files, so CLI11 is compiled once per program.
block(SCOPE_FOR VARIABLES)
  set(CMAKE_UNITY_BUILD ON)
  add_subdirectory(apps)
endblock()
add_subdirectory(bench)

if(TERMES_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()

if(TERMES_PYTHON)
  add_subdirectory(python)
endif()

if(TERMES_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# What `cmake --install` installs and the CMake package termes (cmake/install.cmake); man pages,
# bash completion and the Debian packages of `cpack -G DEB` (packaging/).
include(cmake/install.cmake)
add_subdirectory(packaging)
