#pragma once
/// @file viscous_dissipation.hpp
/// Viscous dissipation rate density, physics-spec §7.6.
///
/// Per cell c and sample n (W/m³):
///
///     w(c, t_n) = σ_v : ε̇        (= η ε̇:ε̇ = η(ε̇_xx² + ε̇_yy² + 2ε̇_xy²) for Kelvin–Voigt)
///
/// with σ_v and ε̇ = sym ∇u̇ from the view (the region's own viscosity law, the stored Newmark
/// velocity). Over the window W_A = {n ≥ ⌊N_t/2⌋} (window.hpp):
///
///     w̄(t_n) = Σ_{c∈region} A_c w(c, t_n) / Σ_{c∈region} A_c
///     visc_diss_<region>_mean_w_m3 = ∫_{W_A} w̄ dt / (t_last − t_first)   (trapezoid rule)
///     viscous_dissipation_mean_w_m3(c) = mean_{n∈W_A} w(c, t_n)       (cell field, arithmetic)
///
/// (The spec's Fig. 8 value is the arithmetic mean of w̄; it differs negligibly.) A window of a
/// single sample (a static run) reports that sample. Memory: one running sum per cell.
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

#include "../common/window.hpp"

namespace vfsim::post {

/// σ_v : ε̇ (W/m³) from the symmetric viscous stress (Pa) and strain rate (1/s); their upper
/// triangles are read.
double dissipation_rate(const Mat3& sigma_v, const Mat3& strain_rate);
/// The same of symmetric tensors in Voigt components (xx, yy, zz, xy, yz, xz): the shears twice.
double dissipation_rate_voigt(const double* sigma_v, const double* strain_rate);

class ViscousDissipation final : public Postprocessor {
public:
    /// `region`: the cells of the area-averaged scalar (e.g. "cover").
    explicit ViscousDissipation(std::string region);
    void observe(const StepView& s, double* row) override;
    /// Scalar visc_diss_<region>_mean_w_m3, cell field viscous_dissipation_mean_w_m3.
    void finish(Results& r) override;
    /// Checkpoint state: every member observe() accumulates, doubles bit for bit (state.hpp).
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    std::string region_;
    RegionCells cells_;
    std::vector<double> w_;          ///< w of the current sample, per cell (W/m³)
    std::vector<double> sv_, rate_;  ///< scratch for a view without bulk tensors (cell_tensors)
    std::vector<double> cell_sum_;   ///< Σ_{n∈W_A} w(c, t_n) (W/m³)
    TrapezoidMean region_mean_;      ///< of w̄(t) over W_A
};

}  // namespace vfsim::post
