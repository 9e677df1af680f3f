# python/: the Python module `termes` (docs/python.md): a pybind11 extension `termes._termes`
# over the C++ libraries, and a thin pure-Python layer in termes/. Both end up in
# ${CMAKE_CURRENT_BINARY_DIR}/termes, so that PYTHONPATH=<build>/python makes `import termes` work.

# Debian's interpreter, which the Debian packages python3-numpy, python3-networkx and
# python3-pytest belong to; another python3 first on PATH (pyenv, a venv) would lack them or
# have an ABI the module was not built for. Python3_EXECUTABLE=... on the command line overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the termes module")
endif()
find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
# Found Python3 first, pybind11 uses it (its FindPython mode) instead of searching again.
find_package(pybind11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

# NO_EXTRAS: no link-time optimisation (the static libraries are not LTO objects, so it would
# only re-optimise this file, serially, with GCC 12's false -Wstringop-overflow warnings).
pybind11_add_module(termes_python NO_EXTRAS src/termes_module.cpp)
set_target_properties(termes_python PROPERTIES
  OUTPUT_NAME _termes
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/termes)
target_compile_definitions(termes_python PRIVATE TERMES_VERSION="${PROJECT_VERSION}")
target_link_libraries(termes_python PRIVATE termes_libraries Threads::Threads termes_warnings)
# The static libraries' symbols stay inside the module instead of being exported from it.
target_link_options(termes_python PRIVATE -Wl,--exclude-libs,ALL)

# The pure-Python part, copied next to the extension (configure_file re-runs on a change).
file(GLOB termes_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/termes/*.py)
foreach(source ${termes_python_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${CMAKE_CURRENT_BINARY_DIR}/termes/${name} COPYONLY)
endforeach()

# Which interpreter the extension is for, so that termes/_loading.py can say so to one that
# cannot load it.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/termes/_build_info.py CONTENT
"# Written by the build (python/CMakeLists.txt): the interpreter the extension was built for.
python_version = \"${Python3_VERSION}\"
python_executable = \"${Python3_EXECUTABLE}\"
extension_file = \"$<TARGET_FILE_NAME:termes_python>\"
")

# The Debian package python3-termes depends on this minor version of Python (packaging/).
set_property(GLOBAL PROPERTY TERMES_PYTHON_VERSION
             ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})

# Installed (component python; the Debian package python3-termes, packaging/) where Debian's
# python3 finds it. `pip install ./python` is the other way (build_backend/, docs/python.md).
set(TERMES_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the package termes, relative to the prefix")
install(TARGETS termes_python LIBRARY DESTINATION ${TERMES_PYTHON_INSTALL_DIR}/termes
        COMPONENT python)
install(FILES ${termes_python_sources} ${CMAKE_CURRENT_BINARY_DIR}/termes/_build_info.py
        DESTINATION ${TERMES_PYTHON_INSTALL_DIR}/termes COMPONENT python)

if(TERMES_BUILD_TESTS)
  # pytest writes its cache into the build folder, never into the sources.
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1"
    LABELS python)
endif()

if(TERMES_BUILD_TESTS AND TERMES_PACKAGING_TESTS)
  # `pip install ./python` into a fresh virtual environment, without a package index, and the
  # module imported from outside the repository (tests/install/pip_install.sh).
  add_test(NAME python_pip_install
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/pip_install.sh ${Python3_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pip-install)
  set_tests_properties(python_pip_install PROPERTIES TIMEOUT 300 LABELS python
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
