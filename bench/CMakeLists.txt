# Benchmarks (not tests): built with the tree, run by hand.
#   build/bench/bench_solvers_3d inputs/decks/m5_3d_swelling.toml
find_library(VFSIM_UMFPACK_LIB umfpack)
find_library(VFSIM_CHOLMOD_LIB cholmod)
if(VFSIM_UMFPACK_LIB AND VFSIM_CHOLMOD_LIB)
  add_executable(bench_solvers_3d solvers_3d.cpp)
  target_link_libraries(bench_solvers_3d PRIVATE vfsim::kernel_internal ${VFSIM_UMFPACK_LIB} ${VFSIM_CHOLMOD_LIB})
  set_target_properties(bench_solvers_3d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
