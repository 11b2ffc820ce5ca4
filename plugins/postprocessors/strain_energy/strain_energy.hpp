#pragma once
/// @file strain_energy.hpp
/// Strain-energy damage measures per cell (physics-spec-3d-growth.md A10, A11).
///
/// Per cell c and sample n, from the region's own law through the step view:
///
///     E = ½(FᵀF − I),  S = J F⁻¹ σ_el F⁻ᵀ          (Green strain, 2nd Piola–Kirchhoff stress, Pa)
///     w = S : E                                     (J/m³; = 2W for SVK at v = 1, no ½, as A10)
///     L = ∇_X u̇,  Ĕ = ½(L + Lᵀ + LᵀL)               (the Green–Lagrange formula applied to u̇, 1/s)
///     ẇ = 2 S : Ĕ                                   (W/m³)
///
/// The reference's positive strain-energy rate is ẇ = S(E):Ĕ + S(Ĕ):E; for a law whose S is
/// linear in E (swelling SVK at v = 1, the only state the unswollen run R0 has) S(Ĕ):E = S(E):Ĕ
/// by the major symmetry of ℂ, so ẇ = 2 S:Ĕ is that formula there (and a reading of it elsewhere).
/// Over the window W_A = {n ≥ ⌊N_t/2⌋} (window.hpp), cell fields (whole mesh):
///
///     strain_energy_mean_j_m3(c)          = mean_{n∈W_A} w(c, t_n)
///     strain_energy_max_j_m3(c)           = max_{n∈W_A} w(c, t_n)
///     pos_strain_energy_rate_mean_w_m3(c) = mean_{n∈W_A} max(ẇ(c, t_n), 0)
///
/// and the scalar strain_energy_<region>_mean_j_m3, the measure-weighted region average of the
/// first. Any of the three can distribute the swelling ([[region]] cell_parameter_field).
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

#include "../common/window.hpp"

namespace vfsim::post {

/// S : E of a cell with deformation gradient F and elastic Cauchy stress σ_el (J/m³).
double strain_energy_density(const Mat3& F, const Mat3& sigma_el);
/// 2 S : Ĕ with Ĕ = ½(L + Lᵀ + LᵀL), L = ∇_X u̇ (W/m³).
double strain_energy_rate(const Mat3& F, const Mat3& sigma_el, const Mat3& L);
/// ∇_X u̇ (1/s, 3×3; zero z row and column in 2D) of a P1 cell from its nodes' velocities.
Mat3 velocity_gradient(const StepView& s, int cell);

class StrainEnergy final : public Postprocessor {
public:
    /// `region`: the cells of the averaged scalar (e.g. "cover").
    explicit StrainEnergy(std::string region);
    void observe(const StepView& s, double* row) override;
    void finish(Results& r) override;
    /// Checkpoint state: every member observe() accumulates, doubles bit for bit (state.hpp).
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    std::string region_;
    RegionCells cells_;
    std::vector<double> w_;         ///< w of the current sample, per cell (J/m³)
    std::vector<double> sum_w_;     ///< Σ_{n∈W_A} w, per cell (J/m³)
    std::vector<double> max_w_;     ///< max_{n∈W_A} w, per cell (J/m³)
    std::vector<double> sum_rate_;  ///< Σ_{n∈W_A} max(ẇ, 0), per cell (W/m³)
    long samples_ = 0;              ///< #W_A observed
};

}  // namespace vfsim::post
