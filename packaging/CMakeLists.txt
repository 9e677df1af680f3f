# packaging/: what the programs bring besides themselves (man pages made from their --help by
# help2man, bash completion), and the Debian packages of `cpack -G DEB` (docs/guide.md,
# "Installing"): run in the build folder after the build,
#   cpack -G DEB     ->  termes_VERSION_ARCH.deb          the programs, man pages, completion, docs
#                        libtermes-dev_VERSION_ARCH.deb   headers, static libraries, CMake package
#                        python3-termes_VERSION_ARCH.deb  the module for Debian's python3
# Each declares what it needs (dpkg-shlibdeps for the programs and the module; the -dev
# packages of what the libraries link for libtermes-dev), so `apt-get install ./termes_*.deb`
# on Debian 12 brings the rest.

# Man pages: termes(1) with a section per subcommand, termes-bench(1), csp-examples(1).
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(termes_man_pages "")
  foreach(entry
      "termes|compile, check, draw, optimise and simulate maps for TERMES robot structures"
      "termes-bench|scaling measurements of the TERMES compilers (the paper's Fig. 4)"
      "csp-examples|N-Queens, graph colouring and Sudoku on the generic CSP engine of TERMES")
    string(REPLACE "|" ";" entry "${entry}")
    list(GET entry 0 program)
    list(GET entry 1 description)
    set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${program}.1.gz)
    add_custom_command(OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${HELP2MAN} -DPROGRAM=$<TARGET_FILE:${program}>
              -DDESCRIPTION=${description} -DOUTPUT=${page}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
      DEPENDS ${program} ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
      COMMENT "Man page of ${program} (help2man)" VERBATIM)
    list(APPEND termes_man_pages ${page})
  endforeach()
  add_custom_target(man_pages ALL DEPENDS ${termes_man_pages})
  install(FILES ${termes_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT programs)
else()
  message(STATUS "help2man not found: no man pages (Debian package help2man; build.sh installs it)")
endif()

# Bash completion, read from the programs' own --help at the time of completion.
install(FILES bash-completion/termes DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        COMPONENT programs)
install(FILES bash-completion/termes DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME termes-bench COMPONENT programs)

# The Debian packages.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME termes)
set(CPACK_PACKAGE_VENDOR "TERMES toolkit")
set(CPACK_PACKAGE_CONTACT "TERMES toolkit developers <termes-toolkit@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL programs dev)
if(TERMES_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)

set(CPACK_DEBIAN_PROGRAMS_PACKAGE_NAME termes)
set(CPACK_COMPONENT_PROGRAMS_DESCRIPTION
    "compilers and tools for TERMES robot-collective structures\n The TERMES robots build structures of bricks, coordinated only through the\n structure and a map. termes compiles a blueprint into a map (exact, SAT, BFD and\n CSP compilers), validates, generates, renders, repairs, optimises transition\n probabilities and simulates construction; termes-bench replicates the scaling\n curves of the paper (Fig. 4); csp-examples runs the generic CSP engine.")
# rsvg-convert for `termes render --output FILE.png`; gnuplot for the plots of bench/fig4.
set(CPACK_DEBIAN_PROGRAMS_PACKAGE_RECOMMENDS "librsvg2-bin")
set(CPACK_DEBIAN_PROGRAMS_PACKAGE_SUGGESTS "gnuplot-nox, bash-completion")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME libtermes-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
string(REPLACE ";" ", " termes_dev_depends "${termes_package_debian_depends}")
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${termes_dev_depends}")
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "TERMES toolkit: headers, static libraries and CMake package\n find_package(termes CONFIG) gives termes::csp (a generic constraint-\n satisfaction engine), termes::model, termes::io, termes::compilers (every\n compiler by name), termes::construction and the other libraries.")

set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-termes)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
if(TERMES_PYTHON)
  # The extension is for one minor version of Python (python/CMakeLists.txt).
  get_property(termes_python_version GLOBAL PROPERTY TERMES_PYTHON_VERSION)
  string(REPLACE "." ";" termes_python_parts "${termes_python_version}")
  list(GET termes_python_parts 0 termes_python_major)
  list(GET termes_python_parts 1 termes_python_minor)
  math(EXPR termes_python_next "${termes_python_minor} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "python3 (>= ${termes_python_version}), python3 (<< ${termes_python_major}.${termes_python_next}), python3-numpy")
endif()
set(CPACK_DEBIAN_PYTHON_PACKAGE_RECOMMENDS "python3-networkx")
set(CPACK_COMPONENT_PYTHON_DESCRIPTION
    "TERMES toolkit: the Python module termes\n import termes: structures, every registered compiler, the validator, the\n generators, transition probabilities and the construction simulator.")
include(CPack)

if(TERMES_BUILD_TESTS AND TERMES_PACKAGING_TESTS)
  # The Debian packages built and checked: contents, declared dependencies (apt-get resolves
  # them without installing), and the programs run from an extracted package.
  add_test(NAME debian_packages
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_debian_packages.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/debian ${PROJECT_VERSION} $<BOOL:${HELP2MAN}>
                   $<BOOL:${TERMES_PYTHON}> ${PROJECT_SOURCE_DIR}/tests/consumer)
  set_tests_properties(debian_packages PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  # The bash completion against the real programs.
  add_test(NAME bash_completion
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bash_completion.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/bash-completion/termes $<TARGET_FILE_DIR:termes>
                   $<TARGET_FILE_DIR:termes-bench>)
endif()
