# cmake -DHELP2MAN=... -DPROGRAM=... -DNAME=... -DDESCRIPTION=... -DOUTPUT=FILE.1.gz -P man_page.cmake
# The man page of PROGRAM from its --help and --version (help2man), gzip-compressed. For a
# program with subcommands (its --help has a "Subcommands:" section, as termes), a section
# COMMANDS holds each subcommand's own --help. Run by the build (packaging/CMakeLists.txt).
get_filename_component(folder "${OUTPUT}" DIRECTORY)
string(REGEX REPLACE "\\.gz$" "" page "${OUTPUT}")
set(include_file "${page}.include")

execute_process(COMMAND "${PROGRAM}" --help OUTPUT_VARIABLE help RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --help failed (exit status ${status})")
endif()

# roff: a backslash is \e; a line that starts with . or ' would be a request.
function(roff_text text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

set(sections "[SEE ALSO]\ntermes(1), termes-bench(1), csp-examples(1); the guides in /usr/share/doc/termes\n(docs/ of the repository): guide.md, formats.md, compilers.md, bench.md, python.md.\n")
string(FIND "${help}" "\nSubcommands:\n" at)
if(at GREATER -1)
  string(SUBSTRING "${help}" ${at} -1 rest)
  string(REGEX MATCHALL "\n  [a-z][a-z0-9-]+ " names "${rest}")
  string(APPEND sections "[COMMANDS]\n")
  foreach(name ${names})
    string(STRIP "${name}" name)
    execute_process(COMMAND "${PROGRAM}" ${name} --help OUTPUT_VARIABLE sub_help
                    RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "${PROGRAM} ${name} --help failed (exit status ${status})")
    endif()
    roff_text("${sub_help}" sub_help)
    get_filename_component(program_name "${PROGRAM}" NAME)
    string(APPEND sections ".SS \"${program_name} ${name}\"\n.nf\n${sub_help}.fi\n")
  endforeach()
endif()
file(WRITE "${include_file}" "${sections}")

execute_process(COMMAND "${HELP2MAN}" --no-info --section=1 "--name=${DESCRIPTION}"
                        "--include=${include_file}" "--output=${page}" "${PROGRAM}"
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man failed on ${PROGRAM} (exit status ${status})")
endif()
file(ARCHIVE_CREATE OUTPUT "${OUTPUT}" PATHS "${page}" FORMAT raw COMPRESSION GZip)
file(REMOVE "${include_file}" "${page}")
