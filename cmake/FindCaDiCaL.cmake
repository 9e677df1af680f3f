# FindCaDiCaL: the SAT solver CaDiCaL (Debian libcadical-dev), which ships a static library and
# one header but no CMake package. Defines the imported target CaDiCaL::cadical and
# CaDiCaL_FOUND. Used by the build (CMakeLists.txt) and, installed beside termesConfig.cmake, by
# the package's users: termes::exact, termes::compilers and termes::repair link CaDiCaL.
find_path(CaDiCaL_INCLUDE_DIR cadical.hpp)
find_library(CaDiCaL_LIBRARY NAMES cadical)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CaDiCaL REQUIRED_VARS CaDiCaL_LIBRARY CaDiCaL_INCLUDE_DIR)
if(CaDiCaL_FOUND AND NOT TARGET CaDiCaL::cadical)
  add_library(CaDiCaL::cadical UNKNOWN IMPORTED)
  set_target_properties(CaDiCaL::cadical PROPERTIES IMPORTED_LOCATION "${CaDiCaL_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${CaDiCaL_INCLUDE_DIR}")
endif()
mark_as_advanced(CaDiCaL_INCLUDE_DIR CaDiCaL_LIBRARY)
