# Analyses about a static state (tools/analysis): modal analysis against closed forms.
vfsim_add_test(test_modal SOURCES test_modal.cpp ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp
  LIBS vfsim_kernel_internal vfsim::analysis)

# `vfsim modal` end to end: the CLI on the default deck, and the free vibration of M5 against
# the modal frequencies (a 0.25 s undamped run without flow, a few seconds).
foreach(part cli free_vibration)
  add_test(NAME analysis_modal_${part}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_modal.py
            $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work_${part} --part ${part})
  set_tests_properties(analysis_modal_${part} PROPERTIES LABELS analysis TIMEOUT 300)
endforeach()

# A flow library of plugin ABI 2.0 (no pressure derivative): it loads, and the analyses
# difference it. Built outside the default plugin folder, loaded by path.
vfsim_add_plugin(vfsim_test_abi20_flow SOURCES abi20_flow.cpp
  ${CMAKE_SOURCE_DIR}/flows/bernoulli_separation/bernoulli_separation.cpp
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
vfsim_add_test(test_coupled_static SOURCES test_coupled_static.cpp LIBS vfsim_kernel_internal vfsim::analysis)
target_compile_definitions(test_coupled_static PRIVATE VFSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  VFSIM_PLUGIN_DIR="${VFSIM_PLUGIN_OUTPUT_DIR}" VFSIM_ABI20_FLOW="$<TARGET_FILE:vfsim_test_abi20_flow>")
add_dependencies(test_coupled_static vfsim_test_abi20_flow)

vfsim_add_test(test_onset SOURCES test_onset.cpp ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp LIBS vfsim_kernel_internal vfsim::analysis)
target_compile_definitions(test_onset PRIVATE VFSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  VFSIM_PLUGIN_DIR="${VFSIM_PLUGIN_OUTPUT_DIR}")

# `vfsim onset` end to end: the CLI, and time runs at 0.9x and 1.1x the onset pressure at
# v = 1.0 and 1.3 (four 0.15 s runs, about a minute on 2 cores).
foreach(part cli sweep time_runs)
  add_test(NAME analysis_onset_${part}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_onset.py
            $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work_onset_${part} --part ${part})
  set_tests_properties(analysis_onset_${part} PROPERTIES LABELS analysis TIMEOUT 600)
endforeach()
