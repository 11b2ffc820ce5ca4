# The SDK end to end (label "sdk", about 1 min): install this build into a temporary prefix,
# build plugins/template out of tree against it, run `vfsim conform` and a deck on it.
add_test(NAME sdk_template_out_of_tree
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_template.py
          --cmake ${CMAKE_COMMAND} --ctest ${CMAKE_CTEST_COMMAND}
          --build-dir ${CMAKE_BINARY_DIR} --template ${CMAKE_SOURCE_DIR}/plugins/template
          --source-dir ${CMAKE_SOURCE_DIR} --build-type "${CMAKE_BUILD_TYPE}")
set_tests_properties(sdk_template_out_of_tree PROPERTIES LABELS sdk TIMEOUT 900)
