# Benchmarks (not tests): built with the tree, run by hand.
#   build/bench/bench_solvers_3d inputs/decks/m5_3d_swelling.toml
find_library(VFSIM_UMFPACK_LIB umfpack)
find_library(VFSIM_CHOLMOD_LIB cholmod)
if(VFSIM_UMFPACK_LIB AND VFSIM_CHOLMOD_LIB)
  add_executable(bench_solvers_3d solvers_3d.cpp)
  target_link_libraries(bench_solvers_3d PRIVATE vfsim::kernel_internal ${VFSIM_UMFPACK_LIB} ${VFSIM_CHOLMOD_LIB})
  set_target_properties(bench_solvers_3d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()

# The floor kernel (issue 16): µs per residual, residual + Jacobian, solve and refactorisation of
# a lean kernel on the deck's mesh; bench/run_bench.py prints vfsim's ratio to it.
#   build/bench/bench_floor_kernel inputs/decks/m5_swelling.toml [--set mesh.file=...] [--json]
add_executable(bench_floor_kernel floor_kernel.cpp)
target_link_libraries(bench_floor_kernel PRIVATE vfsim::kernel_internal)
set_target_properties(bench_floor_kernel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
vfsim_warnings(bench_floor_kernel)
# The floor computes vfsim's residual and Jacobian (same terms, same state) to round-off, in 2D
# (the default deck) and 3D (the test mesh of the 3D deck); no timing, a second or two.
if(BUILD_TESTING)
  add_test(NAME bench_floor_kernel_check_2d
    COMMAND bench_floor_kernel ${CMAKE_SOURCE_DIR}/inputs/decks/m5_swelling.toml --check)
  add_test(NAME bench_floor_kernel_check_3d
    COMMAND bench_floor_kernel ${CMAKE_SOURCE_DIR}/inputs/decks/m5_3d_swelling.toml
            --set "mesh.file=\"../m5/m5_ga3_3d_nz15_cl3.00.msh\"" --check)
endif()
