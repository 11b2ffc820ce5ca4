# FindKLU: SuiteSparse 5.x ships no CMake package, so find KLU (and the ordering libraries it
# needs) the classic way. Defines the imported target SuiteSparse::KLU. CHOLMOD comes along for
# its METIS nested dissection (Debian's CHOLMOD is built with METIS), KLU's ordering on 3D meshes.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse)
find_library(KLU_LIBRARY klu)
find_library(AMD_LIBRARY amd)
find_library(COLAMD_LIBRARY colamd)
find_library(BTF_LIBRARY btf)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
find_library(CHOLMOD_LIBRARY cholmod)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(KLU REQUIRED_VARS KLU_LIBRARY KLU_INCLUDE_DIR AMD_LIBRARY
  COLAMD_LIBRARY BTF_LIBRARY SUITESPARSECONFIG_LIBRARY CHOLMOD_LIBRARY)
if(KLU_FOUND AND NOT TARGET SuiteSparse::KLU)
  add_library(SuiteSparse::KLU UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::KLU PROPERTIES
    IMPORTED_LOCATION "${KLU_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${KLU_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${CHOLMOD_LIBRARY};${AMD_LIBRARY};${COLAMD_LIBRARY};${BTF_LIBRARY};${SUITESPARSECONFIG_LIBRARY}")
endif()
