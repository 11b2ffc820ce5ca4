# libvfsim_kernel: mesh, dofs, assembly, Newton, linear solver, drivers, registry, deck, writers.
# It knows no constitutive law by name; every law is a plugin loaded at run time.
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
vfsim_warnings(vfsim_kernel)

# Kernel internals for the kernel's own unit tests (not part of the installed SDK).
add_library(vfsim_kernel_internal INTERFACE)
target_include_directories(vfsim_kernel_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vfsim_kernel_internal INTERFACE vfsim_kernel tomlplusplus::tomlplusplus
  SuiteSparse::KLU Boost::filesystem)

# libvfsim_mpi: the ranks of `mpirun -np N vfsim sweep`, loaded by the sweep only when an MPI
# launcher started it (sweep/ranks.cpp), so nothing else depends on MPI. Optional: without
# Open MPI's -dev package the sweep runs on one machine only.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API from C++; not the deprecated C++ bindings
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(vfsim_mpi MODULE mpi/mpi_ranks.cpp)
  target_link_libraries(vfsim_mpi PRIVATE MPI::MPI_CXX vfsim_kernel_internal)
  set_target_properties(vfsim_mpi PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  vfsim_warnings(vfsim_mpi)
  install(TARGETS vfsim_mpi LIBRARY DESTINATION lib)
else()
  message(STATUS "vfsim: MPI not found (apt install libopenmpi-dev): `mpirun ... vfsim sweep` disabled")
endif()

add_executable(vfsim app/main.cpp)
target_link_libraries(vfsim PRIVATE vfsim_kernel_internal)
vfsim_warnings(vfsim)
set_target_properties(vfsim PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")

# The installed SDK: headers, libvfsim_kernel (exported as vfsim::kernel) and vfsim
# (vfsim::vfsim), with the CMake package of cmake/VfsimPackage.cmake.
target_compile_features(vfsim_kernel PUBLIC cxx_std_20)
set_target_properties(vfsim_kernel PROPERTIES EXPORT_NAME kernel)
set_target_properties(vfsim PROPERTIES EXPORT_NAME vfsim)
add_executable(vfsim::vfsim ALIAS vfsim)
install(TARGETS vfsim_kernel EXPORT vfsimTargets LIBRARY DESTINATION lib)
install(TARGETS vfsim EXPORT vfsimTargets RUNTIME DESTINATION bin)
install(DIRECTORY include/vfsim DESTINATION include)
include(VfsimPackage)

# `vfsim plot` runs a Python script found relative to the executable: build/share/vfsim/ in the
# build tree, share/vfsim/ in an installed prefix (configure_file re-copies it when it changes).
configure_file(share/vfsim/plot_study.py ${CMAKE_BINARY_DIR}/share/vfsim/plot_study.py COPYONLY)
install(FILES share/vfsim/plot_study.py DESTINATION share/vfsim)
