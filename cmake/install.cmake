# What `cmake --install BUILD --prefix P` installs, and the CMake package `termes` that
# `find_package(termes CONFIG)` finds under P/lib/cmake/termes (docs/architecture.md, "Installed
# package"). Included at the end of CMakeLists.txt, once every target exists.
#
#   P/bin                      termes, termes-bench, csp-examples            (component programs)
#   P/include/csp, termes/X, bfd   the public headers, one folder per library (component dev)
#   P/lib/libtermes_*.a        the static libraries                          (component dev)
#   P/lib/cmake/termes         termesConfig.cmake, its version file, one targets file per
#                              library, FindCaDiCaL.cmake                     (component dev)
# (the Python module, man pages and bash completion: python/CMakeLists.txt, packaging/.)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(TERMES_CMAKE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/termes)

# The libraries of the package, each as its target here and its name there (termes::NAME), in
# an order where every library comes after those it links (checked below). termes::compilers is
# the registry: every compiler by name, what `termes compile` uses.
set(termes_package_libraries
  termes_csp csp
  termes_model model
  termes_io io
  termes_compilers compiler_interface
  termes_csp_models csp_models
  termes_certificates certificates
  termes_construction_quality construction_quality
  termes_exact exact
  termes_bfd bfd
  termes_registry compilers
  termes_construction construction
  termes_generators generators
  termes_repair repair)

# The packages outside the project that a library can need (its link interface names one of the
# targets): the arguments of find_package in termesConfig.cmake and the Debian package that has
# it (the dependencies of the Debian package libtermes-dev, packaging/CMakeLists.txt).
set(termes_dependency_packages Boost fmt nlohmann_json Eigen3 NLopt CaDiCaL)
set(termes_dependency_target_Boost Boost::headers)
set(termes_dependency_find_Boost "Boost 1.74")
set(termes_dependency_debian_Boost libboost-graph-dev)
set(termes_dependency_target_fmt fmt::fmt)
set(termes_dependency_find_fmt fmt)
set(termes_dependency_debian_fmt libfmt-dev)
set(termes_dependency_target_nlohmann_json nlohmann_json::nlohmann_json)
set(termes_dependency_find_nlohmann_json "nlohmann_json 3.10")
set(termes_dependency_debian_nlohmann_json nlohmann-json3-dev)
set(termes_dependency_target_Eigen3 Eigen3::Eigen)
set(termes_dependency_find_Eigen3 "Eigen3 3.4 NO_MODULE")
set(termes_dependency_debian_Eigen3 libeigen3-dev)
set(termes_dependency_target_NLopt NLopt::nlopt)
set(termes_dependency_find_NLopt NLopt)
set(termes_dependency_debian_NLopt libnlopt-cxx-dev)
set(termes_dependency_target_CaDiCaL CaDiCaL::cadical)
set(termes_dependency_find_CaDiCaL CaDiCaL)
set(termes_dependency_debian_CaDiCaL libcadical-dev)

# For each library: the libraries of the package and the outside packages its link interface
# names. A static library's link interface holds its PRIVATE dependencies too ($<LINK_ONLY:X>):
# its users link them. What is wrapped in $<BUILD_INTERFACE:...> (the warning flags, header-only
# libraries used inside a library) is not part of the installed package.
set(termes_component_table "")
set(termes_components "")
set(termes_package_debian_depends "")
while(termes_package_libraries)
  list(POP_FRONT termes_package_libraries target name)
  list(APPEND termes_components ${name})
  set(termes_component_of_${target} ${name})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(${target} PUBLIC cxx_std_20)  # what its headers need of a user
  if(NOT TARGET termes::${name})
    add_library(termes::${name} ALIAS ${target})
  endif()
  get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  if(NOT links)
    set(links "")
  endif()
  set(requires "")
  set(packages "")
  foreach(link IN LISTS links)
    if(link MATCHES "BUILD_INTERFACE")
      continue()
    endif()
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
    if(DEFINED termes_component_of_${link})
      list(APPEND requires ${termes_component_of_${link}})
      continue()
    endif()
    set(package "")
    foreach(candidate IN LISTS termes_dependency_packages)
      if(link STREQUAL termes_dependency_target_${candidate})
        set(package ${candidate})
      endif()
    endforeach()
    if(package STREQUAL "")
      message(FATAL_ERROR "${target} links ${link}, which is neither a library listed before it in "
              "cmake/install.cmake nor a known outside package: add it there")
    endif()
    list(APPEND packages ${package})
    list(APPEND termes_package_debian_depends ${termes_dependency_debian_${package}})
  endforeach()
  list(REMOVE_DUPLICATES requires)
  list(REMOVE_DUPLICATES packages)
  string(APPEND termes_component_table
         "set(_termes_requires_${name} \"${requires}\")\nset(_termes_packages_${name} \"${packages}\")\n")

  install(TARGETS ${target} EXPORT termes-${name}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
          FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
  install(EXPORT termes-${name}-targets NAMESPACE termes:: DESTINATION ${TERMES_CMAKE_PACKAGE_DIR}
          COMPONENT dev)
endwhile()
list(REMOVE_DUPLICATES termes_package_debian_depends)
foreach(package IN LISTS termes_dependency_packages)
  string(APPEND termes_component_table
         "set(_termes_find_${package} ${termes_dependency_find_${package}})\n"
         "set(_termes_debian_${package} ${termes_dependency_debian_${package}})\n")
endforeach()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/termesConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/termesConfig.cmake
                              INSTALL_DESTINATION ${TERMES_CMAKE_PACKAGE_DIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/termesConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/termesConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/termesConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/FindCaDiCaL.cmake
        DESTINATION ${TERMES_CMAKE_PACKAGE_DIR} COMPONENT dev)

install(TARGETS termes termes-bench csp-examples RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        COMPONENT programs)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT programs)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT programs
        FILES_MATCHING PATTERN "*.md" PATTERN "examples/*.txt" PATTERN "examples/*.json"
                       PATTERN "images" EXCLUDE)
