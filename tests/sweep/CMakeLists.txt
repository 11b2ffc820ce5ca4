# End-to-end tests of `vfsim sweep` (parameter studies): 2 variants × 2×2 grid of 5 ms runs
# on the M5 deck, a rerun, failing cases, an interruption by SIGINT and its resumption, and
# the shipped study files (checked, not run). About 20 s on 2 cores.
#   ctest -L sweep --output-on-failure
add_test(NAME sweep_studies
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_sweep_tests.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(sweep_studies PROPERTIES LABELS "sweep" TIMEOUT 300)
