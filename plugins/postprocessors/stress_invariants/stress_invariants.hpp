#pragma once
/// @file stress_invariants.hpp
/// Invariants of the total Cauchy stress and the hydrostatic pressure, models spec §5
/// (StressI1Field, StressI2Field, StressI3Field, StressHydrostaticField).
///
/// Per cell c and sample n, with σ = σ_el + σ_v (3×3 incl. σ_zz, common/stress.hpp):
///
///     I₁ = tr σ                         (Pa)
///     I₂ = ½[(tr σ)² − tr(σ²)]          (Pa²)
///     I₃ = det σ                        (Pa³)
///     p_h = −tr σ / 3                   (Pa, positive in compression)
///
/// Over the window W_A = {n ≥ ⌊N_t/2⌋} (window.hpp), arithmetic means of the samples:
///
///     cell fields (whole mesh): stress_i1_mean_pa, stress_i2_mean_pa2, stress_i3_mean_pa3,
///                               hydrostatic_pressure_mean_pa
///     scalars: stress_i1_<region>_mean_pa, stress_i2_<region>_mean_pa2,
///              stress_i3_<region>_mean_pa3, hydrostatic_<region>_mean_pa (the reference-area
///              averages of the cell fields over the region), and
///              hydrostatic_<region>_max_pa = max over W_A of the largest cell p_h in the region.
///
/// The spec's fields are DG0 L2 projections of the quadrature values; with P1 elements every
/// quantity is constant per cell, so the projection is the cell value. Memory: four running
/// sums per cell.
#include <array>
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

#include "../common/window.hpp"

namespace vfsim::post {

class StressInvariantsMeasure final : public Postprocessor {
public:
    /// `region`: the cells of the area-averaged scalars (e.g. "cover").
    explicit StressInvariantsMeasure(std::string region);
    void observe(const StepView& s, double* row) override;
    void finish(Results& r) override;
    /// Checkpoint state: every member observe() accumulates, doubles bit for bit (state.hpp).
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    std::string region_;
    RegionCells cells_;
    std::array<std::vector<double>, 4> sum_;  ///< Σ_{n∈W_A} of I₁, I₂, I₃, p_h per cell
    double max_ph_ = 0;                       ///< max over W_A and the region's cells of p_h (Pa)
    long samples_ = 0;                        ///< #W_A observed
    std::vector<double> el_, v_;              ///< scratch for a view without bulk stresses (cell_tensors)
    std::vector<double> ph_;                  ///< p_h of the current sample, per cell (Pa)
};

}  // namespace vfsim::post
