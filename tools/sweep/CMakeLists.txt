# libvfsim_sweep: `vfsim sweep STUDY.toml` (sweep.hpp): the study file, the cases as child
# processes, the study table, and the ranks of an MPI job (ranks.hpp).
vfsim_add_tool(sweep sweep.cpp study.cpp table.cpp ranks.cpp)

# libvfsim_mpi: the ranks of `mpirun -np N vfsim sweep`, loaded by the sweep only when an MPI
# launcher started it (ranks.cpp), so nothing else depends on MPI. It implements the Ranks
# interface of ranks.hpp (header only) and needs the kernel for vfsim::Error alone. Optional:
# without Open MPI's -dev package the sweep runs on one machine only.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API from C++; not the deprecated C++ bindings
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(vfsim_mpi MODULE mpi/mpi_ranks.cpp)
  target_include_directories(vfsim_mpi PRIVATE ${VFSIM_TOOLS_DIR})
  target_link_libraries(vfsim_mpi PRIVATE MPI::MPI_CXX vfsim::kernel)
  set_target_properties(vfsim_mpi PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  vfsim_warnings(vfsim_mpi)
  install(TARGETS vfsim_mpi LIBRARY DESTINATION lib)
else()
  message(STATUS "vfsim: MPI not found (apt install libopenmpi-dev): `mpirun ... vfsim sweep` disabled")
endif()
