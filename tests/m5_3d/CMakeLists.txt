# The 3D extruded M5 model (physics-spec-3d-growth.md Part A, checks of Part C).
#   ctest -R m5_3d --output-on-failure

# C1 on vfsim's own meshes inputs/m5/m5_ga3_3d_*.msh (< 1 s).
add_test(NAME m5_3d_mesh_c1
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mesh_c1.py ${CMAKE_SOURCE_DIR})
# C1 on the authors' CL0.75 mesh (../shared/meshes, read in place; skipped without it).
add_test(NAME m5_3d_mesh_c1_authors
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mesh_c1.py ${CMAKE_SOURCE_DIR} --authors)
set_tests_properties(m5_3d_mesh_c1 m5_3d_mesh_c1_authors PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)

# C3: the extrusion identity of the residual, term by term (< 1 s).
vfsim_add_test(test_m5_3d_extrusion SOURCES test_extrusion_identity.cpp
  ${CMAKE_SOURCE_DIR}/materials/swelling_svk/swelling_svk.cpp
  ${CMAKE_SOURCE_DIR}/materials/kelvin_voigt/kelvin_voigt.cpp
  ${CMAKE_SOURCE_DIR}/materials/epithelium_membrane/epithelium_membrane.cpp
  ${CMAKE_SOURCE_DIR}/contacts/cubic_penalty/cubic_penalty.cpp
  LIBS vfsim_kernel_internal)
target_compile_definitions(test_m5_3d_extrusion PRIVATE VFSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# C2 (NZ = 1), C6 (end strips, q-bar, gw) and C10 (static invariance) on whole runs of the
# 3D deck on the coarse cl3.00 meshes (about 20 s).
add_test(NAME m5_3d_runs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_runs_3d.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/m5_3d)
set_tests_properties(m5_3d_runs PROPERTIES TIMEOUT 300 LABELS physics)
