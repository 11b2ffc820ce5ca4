#pragma once
// A material parameter given per cell of a region (the `cell_parameter*` keys of [[region]]):
// a parameter distributed in proportion to a cell field of an earlier run (the application's
// use: physics-spec-3d-growth.md A11), or taken as it is from a cell field of an earlier run.
//
//   rule "distribute": x_c = base + κ D_c,  κ = (x̄ − base) Σ_c V_c / Σ_c V_c D_c
//       with x̄ the deck's value of the parameter (the target mean over the region's reference
//       measure), D_c ≥ 0 the cell field of the earlier run (e.g. its time-averaged viscous
//       dissipation), V_c the reference cell areas (2D) or volumes (3D). Hence
//       Σ V_c x_c = x̄ Σ V_c exactly and x_c − base ∝ D_c. x̄ = base needs no earlier run: the
//       field is uniform.
//   rule "values": x_c = the earlier run's cell field as it is (e.g. a field another study
//       step computed, on every cell of the region).
//   rule "file": x_c = the value of cell c in a text file of one number per mesh cell (a field
//       a driver computed, e.g. one step of a study); read exactly, so a field
//       written with 17 significant digits enters the run bit for bit.
//
// The earlier run is a vfsim run folder: its summary.json says "completed", its averages.vtu
// holds the field, its deck.resolved.toml names the same mesh file and (rule "distribute")
// gives the region's parameter the value `base` (the run the distribution is relative to).
#include <filesystem>
#include <string>
#include <vector>

namespace vfsim {

/// x_c = base + κ D_c with Σ V_c x_c = mean · Σ V_c (see above), for the cells of one region:
/// `measure` and `damage` hold one entry per cell of the region. Throws vfsim::Error when a D_c
/// is negative or not finite, or Σ V_c D_c = 0 while mean ≠ base.
std::vector<double> distribute_by_field(const std::vector<double>& measure, const std::vector<double>& damage,
                                        double mean, double base);

/// What an earlier run must be for its field to be read, and where that field is.
struct EarlierRun {
    std::filesystem::path folder;  ///< the run folder as resolved (absolute)
    std::string field;             ///< cell array of its averages.vtu
};

/// Whether a deck check may go on when an earlier run's folder does not exist yet (false by
/// default): `vfsim sweep` checks a case whose earlier run is another case of the study before
/// that case has run; the model then takes the base value in every cell, and the run itself
/// reads the field (or refuses) when it starts.
bool& allow_pending_earlier_runs();

/// The cell field `run.field` of the earlier run, one value per cell of the whole mesh. Checks
/// that the run completed, that its mesh file is `mesh_file` and has `num_cells` cells, and,
/// when `region_param` is non-empty, that its deck.resolved.toml sets that dotted material key
/// (e.g. "region.0.material.v") to `expected` (within 1e-12). Throws vfsim::Error saying what
/// is missing or different and what to run first.
std::vector<double> read_earlier_run_field(const EarlierRun& run, const std::filesystem::path& mesh_file,
                                           long num_cells, const std::string& region_param, double expected);

/// The values of a cell-values file: one number per line for every cell of the mesh, in the
/// mesh's cell order; blank lines and lines starting with '#' are skipped. Parsed with
/// std::from_chars (correctly rounded: a value written with 17 significant digits reads back
/// as the same double). Throws vfsim::Error naming the file and the line of a bad value, or
/// the counts when the file holds other than `num_cells` values.
std::vector<double> read_cell_values_file(const std::filesystem::path& file, long num_cells);

}  // namespace vfsim
