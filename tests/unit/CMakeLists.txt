# Catch2 tests of kernel pieces.
vfsim_add_test(test_io SOURCES test_io.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_gmsh_reader SOURCES test_gmsh_reader.cpp LIBS vfsim_kernel_internal)
target_compile_definitions(test_gmsh_reader PRIVATE VFSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
vfsim_add_test(test_deck SOURCES test_deck.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_tensor_helpers SOURCES test_tensor_helpers.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_reader_limits SOURCES test_reader_limits.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_lu_ordering SOURCES test_lu_ordering.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_newton_broyden SOURCES test_newton_broyden.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_newton_record SOURCES test_newton_record.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_reference_convergence SOURCES test_reference_convergence.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_contact_update SOURCES test_contact_update.cpp
  ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_kernel_analytic SOURCES test_kernel_analytic.cpp
  ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_system_jacobian SOURCES test_system_jacobian.cpp
  ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_swelling_model SOURCES test_swelling_model.cpp
  ${CMAKE_SOURCE_DIR}/materials/swelling_svk/swelling_svk.cpp LIBS vfsim_kernel_internal)
target_compile_definitions(test_swelling_model PRIVATE VFSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  VFSIM_PLUGIN_DIR="${VFSIM_PLUGIN_OUTPUT_DIR}")
vfsim_add_test(test_kernel_3d SOURCES test_kernel_3d.cpp
  ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp LIBS vfsim_kernel_internal)
vfsim_add_test(test_simulation_3d SOURCES test_simulation_3d.cpp
  ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp LIBS vfsim_kernel_internal)
target_compile_definitions(test_simulation_3d PRIVATE VFSIM_PLUGIN_DIR="${VFSIM_PLUGIN_OUTPUT_DIR}")
vfsim_add_test(test_dof_map SOURCES test_dof_map.cpp LIBS vfsim_kernel_internal)
# GCC 12 reports a false "may be used uninitialized" when node_vector() is inlined into Catch's
# expression templates here (the vectors are filled two lines before).
target_compile_options(test_dof_map PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)  # a GCC-only warning
# Check C9 (physics-spec-3d-growth.md A11): a material parameter per cell from an earlier run.
vfsim_add_test(test_cell_parameter SOURCES test_cell_parameter.cpp
  ${CMAKE_SOURCE_DIR}/materials/swelling_svk/swelling_svk.cpp LIBS vfsim_kernel_internal)
target_compile_definitions(test_cell_parameter PRIVATE VFSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  VFSIM_PLUGIN_DIR="${VFSIM_PLUGIN_OUTPUT_DIR}")
# Surface laws in blocks (ABI 2.5) against their per-facet calls through the assembly, bit for bit.
vfsim_add_test(test_surface_blocks SOURCES test_surface_blocks.cpp
  ${CMAKE_SOURCE_DIR}/materials/epithelium_membrane/epithelium_membrane.cpp
  ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp LIBS vfsim_kernel_internal)
# The mass product node by node against Eigen's, bit for bit.
vfsim_add_test(test_node_mass SOURCES test_node_mass.cpp LIBS vfsim_kernel_internal)
# Block evaluation of the cell laws (ABI 2.2) against the per-cell interface, bit for bit.
vfsim_add_test(test_cell_blocks SOURCES test_cell_blocks.cpp
  ${CMAKE_SOURCE_DIR}/materials/swelling_svk/swelling_svk.cpp
  ${CMAKE_SOURCE_DIR}/materials/kelvin_voigt/kelvin_voigt.cpp LIBS vfsim_kernel_internal)
