#pragma once
/// @file ap_tension.hpp
/// The "2.5D" anterior–posterior tension of a coronal slice (models spec §1.5, femvf
/// `Approximate3DKelvinVoigt`), as a BodyLaw. The slice is one node of a string along z with
/// clamped neighbour slices at distance ℓ (u_a = u_p = 0), and feels, per volume, in both
/// in-plane components,
///
///     f_AP = (μ + σ_m)(u_a − 2u + u_p)/ℓ² + ½η(u̇_a − 2u̇ + u̇_p)/ℓ²  =  −(k u + c u̇),
///     k = 2(μ + σ_m)/ℓ²   (Pa/m²),     c = η/ℓ²   (Pa·s/m²),     μ = E/(2(1 + ν)),
///
/// with σ_m the fibre prestress (Pa), ℓ the slice spacing (m) and η the Kelvin–Voigt viscosity
/// (Pa·s) in vfsim's convention σ_v = η ε̇ (the ½ comes from it). The kernel adds k M₁ u + c M₁ u̇
/// (M₁ the unit-density consistent mass matrix): a restoring stiffness and a damping, the
/// physically intended sign. A free body's rigid translation is then an exact mode with
/// ω² = 2(μ + σ_m)/(ρℓ²) and ζ = η/(2ρℓ²ω).
///
/// `reference_sign` reproduces the reference code's sign (spec §1.5 defect 1, at its tag and
/// HEAD): the term enters with the opposite sign, k, c → −k, −c, a negative stiffness and
/// damping that destabilise (only for regression comparisons; `vfsim conform` refuses it).
/// Not built: non-zero neighbour displacements u_a, u_p (a neighbour-slice coupling).
#include <vfsim/body_law.hpp>

namespace vfsim::laws {

struct APTensionParameters {
    double E = 0;                 ///< Young's modulus E (Pa) of μ = E/(2(1+ν))
    double nu = 0.45;             ///< Poisson ratio ν (1)
    double muscle_stress = 0;     ///< AP fibre prestress σ_m (Pa)
    double length = 0.01;         ///< slice spacing ℓ (m)
    double eta = 0;               ///< Kelvin–Voigt viscosity η (Pa·s), σ_v = η ε̇
    bool reference_sign = false;  ///< the reference's (destabilising) sign
};

class APTension final : public BodyLaw {
public:
    /// Throws vfsim::Error unless E > 0, −1 < ν < ½, ℓ > 0, η ≥ 0, σ_m > −μ (all finite).
    explicit APTension(const APTensionParameters& p);
    /// k = 2(μ + σ_m)/ℓ², c = η/ℓ² (negated with reference_sign); the density is not used but
    /// must be finite and > 0 (else inadmissible).
    Status coefficients(double density, BodyCoefficients& out) const noexcept override;

private:
    BodyCoefficients c_;
};

}  // namespace vfsim::laws
