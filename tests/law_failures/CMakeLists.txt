# A law that fails during a run is named in the failure message: kind, type, block, and the
# cell, facet or node (issue 11). Test laws of failing_laws.cpp, built outside the default
# plugin folder and found through VFSIM_PLUGIN_PATH.   ctest -R law_failures (a few seconds)
set(VFSIM_LAW_FAILURES_DIR ${CMAKE_BINARY_DIR}/tests/law_failures/plugins)
vfsim_add_plugin(vfsim_test_failing_laws SOURCES failing_laws.cpp OUTPUT_DIRECTORY ${VFSIM_LAW_FAILURES_DIR})
add_test(NAME law_failures_named
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_law_failures.py $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR}
          ${VFSIM_LAW_FAILURES_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(law_failures_named PROPERTIES LABELS "cli;robustness" TIMEOUT 300)
