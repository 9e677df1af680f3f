# A ctest check that the C++ sources keep the layout of the committed .clang-format (run
# `clang-format -i FILE` to fix a file). The project's folders only, never a build folder.
set(sources "")
foreach(folder csp termes bfd apps tests bench python)
  file(GLOB_RECURSE found "${SOURCE_DIR}/${folder}/*.cpp" "${SOURCE_DIR}/${folder}/*.hpp")
  list(APPEND sources ${found})
endforeach()
list(FILTER sources EXCLUDE REGEX "/tests/fuzz/corpus/")
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${sources}
                WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE status ERROR_VARIABLE report)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "not laid out as .clang-format says (clang-format -i FILE fixes it):\n${report}")
endif()
