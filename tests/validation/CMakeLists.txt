# Validation against the reference implementation's outputs (../shared/reference, not part of
# the repository). Without those data the tests are skipped (exit 77), unless CI=true.
#   ctest -L validation --output-on-failure      (about 25 s on 2 cores)
set(VFSIM_VALIDATION_WORK_DIR ${CMAKE_BINARY_DIR}/validation)

# The static swollen state of every case (t_end = 0): areas, gap, surface nodes. < 1 s.
add_test(NAME validation_reference_static
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${VFSIM_VALIDATION_WORK_DIR} --part static)

# The full 0.5 s run per case (10 000 steps, about 10 s each): series, f0, amplitude.
# One test per case so that `ctest -j2` runs them side by side.
foreach(case v1.00_m0.00 v1.30_m-0.80)
  add_test(NAME validation_reference_transient_${case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.py
            $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${VFSIM_VALIDATION_WORK_DIR}
            --part transient --case ${case})
  set_tests_properties(validation_reference_transient_${case} PROPERTIES TIMEOUT 300 COST 10)
  # The same with the reference code's own Newton test ([newton] convergence = "reference"):
  # 3.0 instead of 5.4 solves per step, the same reference tolerances (about 5 s).
  add_test(NAME validation_reference_convergence_${case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.py
            $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${VFSIM_VALIDATION_WORK_DIR}
            --part transient --case ${case} --convergence reference)
  set_tests_properties(validation_reference_convergence_${case} PROPERTIES TIMEOUT 300 COST 5
    LABELS validation SKIP_RETURN_CODE 77)
endforeach()

# The deck as shipped (reused Jacobian) on a case beyond the reference's, v = 1.3, m' = -1.6,
# against the same deck with exact Newton (about 20 s): reuse must not give up where exact
# Newton converges (it once stopped there at t = 0.154 s with "diverging").
add_test(NAME validation_reuse_vs_exact_v1.30_m-1.60
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${VFSIM_VALIDATION_WORK_DIR}
          --part reuse-vs-exact --v 1.3 --m-slope -1.6)
set_tests_properties(validation_reuse_vs_exact_v1.30_m-1.60 PROPERTIES TIMEOUT 400 COST 20)

set_tests_properties(validation_reference_static
  validation_reference_transient_v1.00_m0.00 validation_reference_transient_v1.30_m-0.80
  validation_reuse_vs_exact_v1.30_m-1.60
  PROPERTIES LABELS validation SKIP_RETURN_CODE 77)
set_tests_properties(validation_reference_static PROPERTIES TIMEOUT 120)

# The 3D model (physics-spec-3d-growth.md) against shared/reference/3d: the coarse 3D case on
# the authors' NZ15 CL0.75 mesh, static swollen state and the first 0.02 s (400 steps).
# About 2 min alone on 2 cores (the static solve dominates; under load up to 6 min).
add_test(NAME validation_reference_3d
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reference_3d.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${VFSIM_VALIDATION_WORK_DIR})
set_tests_properties(validation_reference_3d PROPERTIES LABELS validation SKIP_RETURN_CODE 77 TIMEOUT 900 COST 20)
