#pragma once
/// @file rayleigh_damping.hpp
/// Rayleigh damping C = α M + β K_lin (models spec §1.2, femvf `Rayleigh`), split over the
/// two places the kernel assembles such terms:
///
///   - RayleighStiffness (a Viscosity): σ_v = β (λ tr(ε̇) I + 2μ ε̇), D = β (λ I⊗I + 2μ 𝕀),
///     so ∫ σ_v : ε(δu) dX = β K_lin u̇, with K_lin the small-strain stiffness of (E, ν);
///   - RayleighMass (a BodyLaw): f_b = −α ρ u̇, i.e. c = α ρ, so the kernel adds α M u̇ with the
///     region's own consistent mass matrix M.
///
/// Units: α in 1/s, β in s, E and σ_v in Pa, ε̇ in 1/s, D in Pa·s, ρ in kg/m³, c in Pa·s/m².
/// C is constant (never updated with the deformation or the swelling). When K_lin is the
/// elastic stiffness (a linear_elastic material with the same E, ν, linearised about u = 0),
/// the undamped modes (ω_i, φ_i) diagonalise C and ζ_i = α/(2ω_i) + βω_i/2.
#include <vfsim/body_law.hpp>
#include <vfsim/viscosity.hpp>

namespace vfsim::laws {

class RayleighStiffness final : public Viscosity {
public:
    /// Throws vfsim::Error unless β ≥ 0, E > 0 and −1 < ν < ½ (all finite).
    RayleighStiffness(double beta, double E, double nu);
    Status stress(const Mat3& strain_rate, Mat3& sigma_v, Tensor4* D) const noexcept override;

private:
    double beta_lambda_, beta_mu_;  ///< βλ, βμ (Pa·s)
};

class RayleighMass final : public BodyLaw {
public:
    /// Throws vfsim::Error unless α is finite and ≥ 0.
    explicit RayleighMass(double alpha);
    /// k = 0, c = α ρ; inadmissible for a density that is not finite and > 0.
    Status coefficients(double density, BodyCoefficients& out) const noexcept override;

private:
    double alpha_;  ///< 1/s
};

}  // namespace vfsim::laws
