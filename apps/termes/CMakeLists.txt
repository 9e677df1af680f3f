# `termes`: main.cpp plus one command_*.cpp per subcommand.
file(GLOB termes_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(termes ${termes_cli_sources})
target_link_libraries(termes PRIVATE termes_libraries termes_front_end termes_warnings)
