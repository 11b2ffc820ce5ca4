# vfsim_add_plugin(NAME SOURCES src... [OUTPUT_DIRECTORY dir])
# Builds lib<NAME>.so as a MODULE: hidden visibility, a linker version script that exports
# only the ABI entry point `vfsim_plugin`, and the kernel's flags (so the build fingerprint
# matches). Without OUTPUT_DIRECTORY the library lands in <build>/lib/vfsim/plugins and is
# installed to <prefix>/lib/vfsim/plugins, the folder `vfsim` searches first; name it
# vfsim_<something> so that folder loading (libvfsim_*.so) picks it up.
#
# vfsim_add_conformance_test(TARGET [TYPE type] [NAME test])
# Registers a CTest test (label "conformance") running `vfsim conform` on the plugin TARGET.
#
# This file serves the vfsim tree itself and, installed with the CMake package, out-of-tree
# plugin projects. From the installed package vfsim_add_plugin refuses at configure time a
# build that the kernel would refuse at load time (the fingerprint of plugin.hpp): another
# Release/Debug mode (NDEBUG), another compiler or compiler major version (CMake's GNU 12 is the
# fingerprint's "gcc-12", Clang 14 its "clang-14"), another Eigen version, libstdc++'s debug mode
# (-D_GLIBCXX_DEBUG) on one side only. The string ABI (_GLIBCXX_USE_CXX11_ABI) is left to the
# load-time check.
set(VFSIM_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})
if(NOT DEFINED VFSIM_PLUGIN_SUBDIR)
  set(VFSIM_PLUGIN_SUBDIR lib/vfsim/plugins)
endif()
if(NOT DEFINED VFSIM_PLUGIN_OUTPUT_DIR)
  set(VFSIM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${VFSIM_PLUGIN_SUBDIR})
endif()

# "release" when the build type defines NDEBUG (CMake's Release, RelWithDebInfo, MinSizeRel).
function(_vfsim_build_mode build_type out)
  string(TOUPPER "${build_type}" bt)
  if(bt STREQUAL "RELEASE" OR bt STREQUAL "RELWITHDEBINFO" OR bt STREQUAL "MINSIZEREL")
    set(${out} release PARENT_SCOPE)
  else()
    set(${out} debug PARENT_SCOPE)
  endif()
endfunction()

# ON when the C++ flags of this build (CMAKE_CXX_FLAGS and those of its build type) define
# _GLIBCXX_DEBUG, else OFF.
function(_vfsim_glibcxx_debug out)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" bt)
  if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${bt}}" MATCHES "-D_GLIBCXX_DEBUG([ =]|$)")
    set(${out} ON PARENT_SCOPE)
  else()
    set(${out} OFF PARENT_SCOPE)
  endif()
endfunction()

function(_vfsim_check_against_kernel name)
  if(NOT DEFINED VFSIM_KERNEL_BUILD_TYPE)
    return()  # inside the vfsim tree: same build by construction
  endif()
  if(CMAKE_CONFIGURATION_TYPES)
    message(WARNING "vfsim_add_plugin(${name}): multi-config generator; build the "
                    "'${VFSIM_KERNEL_BUILD_TYPE}' configuration only (the kernel's).")
  else()
    _vfsim_build_mode("${VFSIM_KERNEL_BUILD_TYPE}" kernel_mode)
    _vfsim_build_mode("${CMAKE_BUILD_TYPE}" plugin_mode)
    if(NOT kernel_mode STREQUAL plugin_mode)
      message(FATAL_ERROR
        "vfsim_add_plugin(${name}): this project is configured with CMAKE_BUILD_TYPE="
        "'${CMAKE_BUILD_TYPE}' (a ${plugin_mode} build), but the installed vfsim kernel is a "
        "${kernel_mode} build (CMAKE_BUILD_TYPE='${VFSIM_KERNEL_BUILD_TYPE}'). The kernel refuses "
        "plugins whose NDEBUG setting differs from its own (build fingerprint). Configure with "
        "-DCMAKE_BUILD_TYPE=${VFSIM_KERNEL_BUILD_TYPE}.")
    endif()
  endif()
  string(REGEX MATCH "^[0-9]+" kernel_major "${VFSIM_KERNEL_CXX_COMPILER_VERSION}")
  string(REGEX MATCH "^[0-9]+" plugin_major "${CMAKE_CXX_COMPILER_VERSION}")
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL VFSIM_KERNEL_CXX_COMPILER_ID OR NOT kernel_major STREQUAL plugin_major)
    message(FATAL_ERROR
      "vfsim_add_plugin(${name}): the compiler is ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, "
      "but the vfsim kernel was built with ${VFSIM_KERNEL_CXX_COMPILER_ID} "
      "${VFSIM_KERNEL_CXX_COMPILER_VERSION}; the compiler and its major version must match.")
  endif()
  _vfsim_glibcxx_debug(plugin_debug)
  if(DEFINED VFSIM_KERNEL_GLIBCXX_DEBUG AND NOT plugin_debug STREQUAL VFSIM_KERNEL_GLIBCXX_DEBUG)
    message(FATAL_ERROR
      "vfsim_add_plugin(${name}): libstdc++'s debug mode (-D_GLIBCXX_DEBUG) is ${plugin_debug} in this "
      "project's CMAKE_CXX_FLAGS but ${VFSIM_KERNEL_GLIBCXX_DEBUG} in the vfsim kernel's; it changes the "
      "layout of the std containers the plugin interfaces pass, so it must match.")
  endif()
  if(VFSIM_KERNEL_EIGEN_VERSION AND Eigen3_VERSION AND NOT Eigen3_VERSION VERSION_EQUAL VFSIM_KERNEL_EIGEN_VERSION)
    message(FATAL_ERROR
      "vfsim_add_plugin(${name}): Eigen ${Eigen3_VERSION} was found, but the vfsim kernel was built "
      "with Eigen ${VFSIM_KERNEL_EIGEN_VERSION}; use the same Eigen (set Eigen3_DIR).")
  endif()
endfunction()

function(vfsim_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  _vfsim_check_against_kernel(${name})
  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE vfsim::kernel)
  set_target_properties(${name} PROPERTIES
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON
    PREFIX "lib")
  if(P_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIRECTORY})
  else()
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VFSIM_PLUGIN_OUTPUT_DIR})
    install(TARGETS ${name} LIBRARY DESTINATION ${VFSIM_PLUGIN_SUBDIR})
  endif()
  target_link_options(${name} PRIVATE
    "-Wl,--version-script=${VFSIM_CMAKE_DIR}/plugin_exports.map" "-Wl,--no-undefined")
  if(COMMAND vfsim_warnings)
    vfsim_warnings(${name})  # the vfsim tree's strict warnings (not imposed on outside projects)
  endif()
endfunction()

function(vfsim_add_conformance_test target)
  cmake_parse_arguments(C "" "TYPE;NAME" "" ${ARGN})
  if(NOT C_NAME)
    set(C_NAME conform_${target})
  endif()
  set(args conform $<TARGET_FILE:${target}>)
  if(C_TYPE)
    list(APPEND args --type ${C_TYPE})
  endif()
  add_test(NAME ${C_NAME} COMMAND $<TARGET_FILE:vfsim::vfsim> ${args})
  set_tests_properties(${C_NAME} PROPERTIES LABELS conformance)
endfunction()
