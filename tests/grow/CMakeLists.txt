# End-to-end tests of `vfsim grow` (swelling-growth studies, physics-spec-3d-growth.md C12 and
# the resume rule) on the coarsest 2D M5 mesh with 20 ms / 100 ms voicing runs.
#   ctest -R grow --output-on-failure
set(VFSIM_GROW_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/run_grow_tests.py)
add_test(NAME grow_studies
  COMMAND /usr/bin/python3 ${VFSIM_GROW_TESTS} $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(grow_studies PROPERTIES LABELS "grow" TIMEOUT 600)
