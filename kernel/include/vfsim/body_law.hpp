#pragma once
/// @file body_law.hpp
/// A body law of a region: a linear force per reference volume that depends on the
/// displacement and the velocity at the point, not on their gradients,
///
///     f_b = −(k u + c u̇)      (N/m³),   k in Pa/m² = N/m⁴,   c in Pa·s/m² = N·s/m⁴,
///
/// with k and c constant over the region and the same for every component. The kernel adds
/// ∫ (k u + c u̇)·δu dX over the region's reference volume, integrated exactly like the
/// consistent mass matrix: R += k M₁ u + c M₁ u̇ and J += k M₁ + c_v c M₁, with M₁ the
/// unit-density P1 mass matrix of the region. Such terms are an elastic foundation, a
/// mass-proportional (Rayleigh α) damping c = αρ, or the 2D slice's restoring tension of a
/// string of slices (a 2.5D model), k = 2T/ℓ².
///
/// The kernel asks for the coefficients once, when the model is built, with the region's mass
/// density ρ (kg/m³, the one of its mass matrix). Added in plugin ABI 2.1.
#include <vfsim/types.hpp>

namespace vfsim {

/// Coefficients of f_b = −(k u + c u̇).
struct BodyCoefficients {
    double stiffness = 0;  ///< k (Pa/m²)
    double damping = 0;    ///< c (Pa·s/m²)
};

class BodyLaw {
public:
    virtual ~BodyLaw();
    /// k and c for a region of mass density `density` (kg/m³). Returns Status::inadmissible for
    /// a density the law cannot use (non-finite, ≤ 0), never throws. The kernel refuses
    /// non-finite coefficients; negative ones are the law's business (`vfsim conform` checks
    /// k ≥ 0 and c ≥ 0, a restoring and dissipating term).
    virtual Status coefficients(double density, BodyCoefficients& out) const noexcept = 0;
};

}  // namespace vfsim
