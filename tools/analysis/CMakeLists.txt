# analysis/: analyses about a static state beyond time stepping (issue 14). Spectra
# (header-only, Debian libspectra-dev) provides the Krylov eigensolvers; the linear solves are
# the kernel's KLU.
find_package(Spectra 1.0 REQUIRED)
vfsim_add_tool(analysis analysis_args.cpp analysis_record.cpp static_state.cpp linearised_solid.cpp klu_shift_invert.cpp
  modal_solver.cpp modal_outputs.cpp modal_command.cpp coupled_static.cpp coupled_linearisation.cpp
  stability_solver.cpp hopf_newton.cpp onset_scan.cpp onset_command.cpp)
target_link_libraries(vfsim_analysis PUBLIC Spectra::Spectra)
# GCC 12 reports a false use-after-free inside Eigen's aligned_free as instantiated by
# Spectra's GenEigsSolver (complex Ritz vectors); a GCC-only warning.
set_source_files_properties(stability_solver.cpp hopf_newton.cpp PROPERTIES
  COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-use-after-free>)
