# Non-physical values and broken meshes are refused with the reason (exit status 1, no
# result files): one case per class, run by a stdlib-only Python script.
add_test(NAME robustness_bad_values
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_values.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch)
# "bad-input" selects it into the sanitized pass (scripts/test-sanitize.sh, CMakePresets.json).
set_tests_properties(robustness_bad_values PROPERTIES LABELS "robustness;bad-input" TIMEOUT 600)
