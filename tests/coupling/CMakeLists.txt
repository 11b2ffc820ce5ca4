# Stateful, chained couplings (kernel 2): tests/coupling/lag_pressure.cpp lags the flow rate of
# a Bernoulli flow and feeds it back as the flow's p_sup. check_stateful_coupling.py runs
# tests/coupling/lagged_tract.toml uninterrupted, restarted from a periodic checkpoint and
# interrupted by SIGTERM (bitwise equal results), and with a forced cut step (the lag's state
# is advanced once per accepted level). About 10 s.
set(VFSIM_COUPLING_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
vfsim_add_plugin(vfsim_test_lag_pressure SOURCES lag_pressure.cpp OUTPUT_DIRECTORY ${VFSIM_COUPLING_TEST_DIR})
vfsim_add_plugin(vfsim_test_memory_svk SOURCES memory_svk.cpp OUTPUT_DIRECTORY ${VFSIM_COUPLING_TEST_DIR})
add_test(NAME coupling_stateful_chain
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stateful_coupling.py $<TARGET_FILE:vfsim>
          ${CMAKE_CURRENT_SOURCE_DIR}/lagged_tract.toml ${VFSIM_COUPLING_TEST_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(coupling_stateful_chain PROPERTIES LABELS "coupling;robustness" TIMEOUT 300)

# The same with a body material that keeps per-cell history (memory_svk.cpp): the history is
# committed per accepted solve and travels in checkpoints.
add_test(NAME coupling_material_history
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stateful_coupling.py $<TARGET_FILE:vfsim>
          ${CMAKE_CURRENT_SOURCE_DIR}/memory_material.toml ${VFSIM_COUPLING_TEST_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch_history)
set_tests_properties(coupling_material_history PROPERTIES LABELS "coupling;robustness" TIMEOUT 300)
