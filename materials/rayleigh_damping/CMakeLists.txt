vfsim_add_plugin(vfsim_rayleigh_damping SOURCES plugin.cpp rayleigh_damping.cpp)
vfsim_add_test(test_rayleigh_damping SOURCES test_rayleigh_damping.cpp rayleigh_damping.cpp
  ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp LIBS vfsim_kernel_internal)
# The example deck through the deck reader: `body = {...}` and the viscosity in a [[region]],
# checked and run for 10 steps (the kernel's body-law path end to end).
add_test(NAME rayleigh_damping_deck_check
  COMMAND $<TARGET_FILE:vfsim> check ${CMAKE_SOURCE_DIR}/inputs/examples/laws/rayleigh_cantilever.toml)
add_test(NAME rayleigh_damping_deck_run
  COMMAND $<TARGET_FILE:vfsim> run ${CMAKE_SOURCE_DIR}/inputs/examples/laws/rayleigh_cantilever.toml
          -o ${CMAKE_CURRENT_BINARY_DIR}/rayleigh_run --quiet --set time.t_end=2e-5)
set_tests_properties(rayleigh_damping_deck_check rayleigh_damping_deck_run PROPERTIES LABELS unit TIMEOUT 120)
