# Runtime robustness of `vfsim run` (tests/robustness_runtime/run_runtime.py, stdlib Python):
#   failure: [failure] policy "stop" / "cut_step" (about 5 s)
#   restart: SIGTERM/SIGINT → exit 4, --restart bitwise equal to an uninterrupted run with
#            jacobian = "exact" and "reuse", refused restarts (about 20 s on one core)
#   ctest -L robustness --output-on-failure
foreach(part failure restart)
  add_test(NAME robustness_runtime_${part}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_runtime.py
            $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch --part ${part})
  set_tests_properties(robustness_runtime_${part} PROPERTIES LABELS robustness TIMEOUT 300)
endforeach()
set_tests_properties(robustness_runtime_restart PROPERTIES COST 20)

# The checkpoint file, the resumable timeseries and the KLU snapshot on their own.
vfsim_add_test(test_checkpoint SOURCES test_checkpoint.cpp LIBS vfsim_kernel_internal LABELS "unit;robustness")
