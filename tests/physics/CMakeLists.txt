# Physics-level checks of whole runs on the M5 decks (tests/physics/check_m5_runs.py).
#   ctest -L physics --output-on-failure      (about 30 s on 2 cores; the full run dominates)
set(VFSIM_PHYSICS_WORK_DIR ${CMAKE_BINARY_DIR}/physics)

# full_run: the default deck over 0.5 s (40 000 steps, about 25 s): f0, periodicity, collision.
# newton_failure: exit 3 and a clean partial result. deck_params: params.v/m_slope on every
# shipped deck. swelling_table: our mesh at v = 1.0 … 1.3 (static only, < 1 s each).
foreach(part full_run newton_failure deck_params swelling_table)
  add_test(NAME physics_m5_${part}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_m5_runs.py
            $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${VFSIM_PHYSICS_WORK_DIR} --part ${part})
  set_tests_properties(physics_m5_${part} PROPERTIES LABELS physics TIMEOUT 300
    SKIP_RETURN_CODE 77)
endforeach()
# Start the long run first under ctest -j (COST orders the tests before any timing exists).
set_tests_properties(physics_m5_full_run PROPERTIES COST 30)

# flow_work_balance: the flow's work per cycle against the viscous dissipation on the unswollen
# deck at three time steps, 0.3 s each (models spec §5 energy balance; about 30 s).
add_test(NAME physics_flow_work_balance
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_flow_work.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${VFSIM_PHYSICS_WORK_DIR}/flow_work)
set_tests_properties(physics_flow_work_balance PROPERTIES LABELS physics TIMEOUT 600 COST 20)

# ap_tension_f0: inputs/decks/m5_ap_tension.toml raises f0 with the fibre prestress (3 runs of
# 0.2 s, about 30 s).
add_test(NAME physics_ap_tension_f0
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ap_tension.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${VFSIM_PHYSICS_WORK_DIR}/ap_tension)
set_tests_properties(physics_ap_tension_f0 PROPERTIES LABELS physics TIMEOUT 600 COST 15)
