#pragma once
// What `vfsim modal` writes besides summary.json: modes.csv (one row per mode: eigenvalue,
// frequency, the share of the motion per component) and the mode shapes for ParaView,
// modes/mode_NNN.vtu with the collection modes.pvd whose "time" is the mode number (the time
// slider steps through the modes; Warp By Vector on "mode_shape" animates one).
#include <filesystem>

#include "analysis/linearised_solid.hpp"
#include "analysis/modal_solver.hpp"

namespace vfsim::analysis {

/// Remove an earlier modal analysis' files from out_dir (only those).
void remove_previous_modal_results(const std::filesystem::path& out_dir);

/// modes.csv: mode, eigenvalue_rad2_s2, frequency_hz, share_x, share_y(, share_z): the share of
/// the mode's mass-weighted motion φᵀM_iφ in each component (they sum to 1).
void write_modes_csv(const std::filesystem::path& file, const System& sys, const ReducedSolid& s, const ModalResult& r);

/// modes/mode_NNN.vtu (mode_shape scaled to max |φ| = 1, static_displacement_m u0) and modes.pvd.
void write_mode_shapes(const std::filesystem::path& out_dir, const System& sys, const ReducedSolid& s,
                       const ModalResult& r, const Vector& u0);

/// Share of φᵀMφ carried by each component of the reduced mode `shape` (dim entries).
std::vector<double> component_shares(const System& sys, const ReducedSolid& s, const Eigen::VectorXd& shape);

}  // namespace vfsim::analysis
