# `vfsim plot` on a synthetic sweep written by make_synthetic_sweep.py (3 v × 2 m_slope grid, an
# isolation study, a mesh × Δt independence study): every figure must be a valid PNG with content,
# trends.md must be written, missing data must be noted rather than crash.
#   ctest -L plot --output-on-failure      (a few seconds)
# Skipped (exit 77) when /usr/bin/python3 has no matplotlib, unless CI=true.
add_test(NAME plot_synthetic_sweep
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_plot.py
          $<TARGET_FILE:vfsim> ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(plot_synthetic_sweep PROPERTIES LABELS plot TIMEOUT 300 SKIP_RETURN_CODE 77)
