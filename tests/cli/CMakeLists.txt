# End-to-end tests of the vfsim command line (bad input → message + exit status), run by a
# stdlib-only Python script. The broken plugins it loads are built by tests/abi (part of `all`).
add_test(NAME cli_bad_input
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_tests.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tests/abi
          ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(cli_bad_input PROPERTIES LABELS "cli" TIMEOUT 600)

# Output integrity, bounded readers, messages, the trust model, the run's record (issue 11).
# Label "robustness", not "cli": it limits the address space (RLIMIT_AS), which an ASan build
# cannot run under, and its runs are too slow for the sanitized Debug pass; the one-command
# cases of the same classes are rows of cli_bad_input, which that pass runs.
add_test(NAME cli_trust
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_trust_tests.py
          $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch_trust)
set_tests_properties(cli_trust PROPERTIES LABELS "robustness;cli-trust" TIMEOUT 600)
