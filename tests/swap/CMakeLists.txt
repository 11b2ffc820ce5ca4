# Swapping laws without rebuilding (label "swap", about 10 s): the default deck with
# swelling_svk replaced by swelling_neohookean and/or bernoulli_separation replaced by
# bernoulli_fixed_separation, through --set only, with the same vfsim binary.
add_test(NAME swap_laws_m5_short
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_swap.py $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/scratch --t-end 0.02)
set_tests_properties(swap_laws_m5_short PROPERTIES LABELS swap TIMEOUT 300)
