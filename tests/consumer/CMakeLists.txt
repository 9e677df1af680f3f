# A project of its own that uses the TERMES toolkit as its users do (docs/csp-tutorial.md, step 0):
#
#   cmake --install build/release --prefix P
#   cmake -S tests/consumer -B build/consumer -DCMAKE_PREFIX_PATH=P
#   cmake --build build/consumer && ctest --test-dir build/consumer
#
# graph_colouring        a model on the CSP engine alone (termes::csp)
# compile_and_validate   a structure compiled by every compiler of the registry (termes::compilers),
#                        each map checked by the validator
# -DCONSUMER_WITH_COMPILERS=OFF builds only the first; -DCONSUMER_CSP_SOURCE_DIR=<repository>/csp
# takes the engine from its sources (add_subdirectory) instead of the installed package. The
# project's own tests (tests/CMakeLists.txt, "consumer_*") build it all three ways, with the
# packages the libraries must not need made unfindable.
cmake_minimum_required(VERSION 3.25)
project(termes_consumer LANGUAGES CXX)

option(CONSUMER_WITH_COMPILERS "Build compile_and_validate (termes::compilers, termes::io)" ON)
set(CONSUMER_CSP_SOURCE_DIR "" CACHE PATH "The engine's sources (<repository>/csp), if not installed")

if(CONSUMER_CSP_SOURCE_DIR)
  add_subdirectory(${CONSUMER_CSP_SOURCE_DIR} termes_csp)
else()
  find_package(termes 0.1 CONFIG REQUIRED COMPONENTS csp)
endif()
add_executable(graph_colouring graph_colouring.cpp)
target_link_libraries(graph_colouring PRIVATE termes::csp)

enable_testing()
add_test(NAME graph_colouring COMMAND graph_colouring)

if(CONSUMER_WITH_COMPILERS)
  find_package(termes 0.1 CONFIG REQUIRED COMPONENTS compilers io)
  add_executable(compile_and_validate compile_and_validate.cpp)
  target_link_libraries(compile_and_validate PRIVATE termes::compilers termes::io)
  add_test(NAME compile_and_validate
           COMMAND compile_and_validate ${CMAKE_CURRENT_SOURCE_DIR}/stuck_bfd.txt)
endif()
