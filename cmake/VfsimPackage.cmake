# The installed CMake package: <prefix>/lib/cmake/vfsim/ with
#   vfsimConfig.cmake         find_dependency(Eigen3, Boost), the targets, the kernel's build
#                             settings, VFSIM_EXECUTABLE and VfsimPlugin.cmake
#   vfsimConfigVersion.cmake  SameMajorVersion
#   vfsimTargets*.cmake       vfsim::kernel (libvfsim_kernel), vfsim::vfsim (the executable)
#   VfsimPlugin.cmake, plugin_exports.map   vfsim_add_plugin() and its version script
# so that an outside project does
#   find_package(vfsim 0.1 CONFIG REQUIRED)
#   vfsim_add_plugin(vfsim_my_law SOURCES my_law.cpp)
#   vfsim_add_conformance_test(vfsim_my_law)
include(CMakePackageConfigHelpers)
set(VFSIM_PACKAGE_DIR lib/cmake/vfsim)
set(VFSIM_INSTALL_BINDIR bin)

# What the plugin build must match (vfsim_add_plugin checks it at configure time; the kernel
# re-checks the fingerprint at load time).
set(VFSIM_KERNEL_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
set(VFSIM_KERNEL_CXX_COMPILER_ID "${CMAKE_CXX_COMPILER_ID}")
set(VFSIM_KERNEL_CXX_COMPILER_VERSION "${CMAKE_CXX_COMPILER_VERSION}")
set(VFSIM_KERNEL_EIGEN_VERSION "${Eigen3_VERSION}")
_vfsim_glibcxx_debug(VFSIM_KERNEL_GLIBCXX_DEBUG)

configure_package_config_file(${VFSIM_CMAKE_DIR}/vfsimConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/vfsimConfig.cmake
  INSTALL_DESTINATION ${VFSIM_PACKAGE_DIR}
  PATH_VARS VFSIM_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/vfsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(EXPORT vfsimTargets NAMESPACE vfsim:: DESTINATION ${VFSIM_PACKAGE_DIR})
install(FILES ${CMAKE_BINARY_DIR}/cmake/vfsimConfig.cmake ${CMAKE_BINARY_DIR}/cmake/vfsimConfigVersion.cmake
  ${VFSIM_CMAKE_DIR}/VfsimPlugin.cmake ${VFSIM_CMAKE_DIR}/plugin_exports.map
  DESTINATION ${VFSIM_PACKAGE_DIR})
