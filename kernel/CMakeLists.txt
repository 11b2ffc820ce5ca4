# libvfsim_kernel: the FE core (mesh, dofs, assembly, Newton, linear solver, drivers), the
# plugin system (registry, loader, parameters), the deck and its section table, the writers and
# the run of one simulation. It knows no constitutive law by name (every law is a plugin loaded
# at run time) and none of the tools built on it (tools/: sweep, conform, docs, plot); an
# out-of-tree plugin links this library alone.
file(GLOB_RECURSE VFSIM_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vfsim_kernel SHARED ${VFSIM_KERNEL_SOURCES})
add_library(vfsim::kernel ALIAS vfsim_kernel)
target_include_directories(vfsim_kernel
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vfsim_kernel
  PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE Boost::filesystem tomlplusplus::tomlplusplus SuiteSparse::KLU ${CMAKE_DL_LIBS})
target_compile_definitions(vfsim_kernel PRIVATE
  VFSIM_PLUGIN_SUBDIR="${VFSIM_PLUGIN_SUBDIR}" VFSIM_VERSION="${PROJECT_VERSION}")
# The git description, refreshed at every build (cmake/VfsimGitDescribe.cmake); only
# version.cpp includes it, so a new commit recompiles one file.
set(VFSIM_GIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/vfsim_git_describe.h)
add_custom_target(vfsim_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${VFSIM_GIT_HEADER}
          -DGIT_EXECUTABLE=${GIT_EXECUTABLE} -P ${PROJECT_SOURCE_DIR}/cmake/VfsimGitDescribe.cmake
  BYPRODUCTS ${VFSIM_GIT_HEADER}
  COMMENT "git describe for the version string"
  VERBATIM)
add_dependencies(vfsim_kernel vfsim_git_describe)
set_source_files_properties(src/version.cpp PROPERTIES
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_BINARY_DIR}/generated
  OBJECT_DEPENDS ${VFSIM_GIT_HEADER})
target_compile_features(vfsim_kernel PUBLIC cxx_std_20)
set_target_properties(vfsim_kernel PROPERTIES EXPORT_NAME kernel)
vfsim_warnings(vfsim_kernel)

# vfsim::kernel_internal: the kernel's internal headers (kernel/src: Deck, PluginManager,
# Simulation, the section table, the writers) for what is built on the kernel inside this tree
# — the tools, the app and the kernel's own tests. Not installed: the SDK is include/vfsim.
add_library(vfsim_kernel_internal INTERFACE)
add_library(vfsim::kernel_internal ALIAS vfsim_kernel_internal)
target_include_directories(vfsim_kernel_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vfsim_kernel_internal INTERFACE vfsim_kernel tomlplusplus::tomlplusplus
  SuiteSparse::KLU Boost::filesystem)

# The installed SDK: the headers and libvfsim_kernel (exported as vfsim::kernel); the vfsim
# executable joins the same export set in app/, and cmake/VfsimPackage.cmake writes the package.
install(TARGETS vfsim_kernel EXPORT vfsimTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/vfsim DESTINATION include)
