#pragma once
/// @file incompressible_swelling.hpp
/// Incompressible swelling by a volumetric penalty, models spec §1.4 (femvf
/// `IsotropicIncompressibleElasticSwellingForm`), written on the kernel's Green strain:
///
///     S = 2μ E + k_s (tr E − ℓ (v − 1)) I,     C = ∂S/∂E = k_s I⊗I + 2μ 𝕀
///     μ = E_Y/3 (ν fixed at ½),   E = ½(FᵀF − I),   ℓ = eigen_load ∈ [0, 1]
///
/// v − 1 is a prescribed linearised volumetric strain (tr E ≈ J − 1), so the law is meant for
/// small swelling; k_s (Pa) is a penalty, not a Lagrange multiplier (no mixed pressure field),
/// and nothing counters P1 volumetric locking as k_s/μ grows. The density does not change
/// with v. For small displacement gradients E → ε and S → σ, the spec's small-strain form.
/// Free swelling (S = 0), plane strain: E_xx = E_yy = k_s(v−1)/(2(μ+k_s)); 3D:
/// E = e I with e = k_s(v−1)/(2μ+3k_s). Units: E_Y, k_s, S, C in Pa; ρ in kg/m³.
#include <vfsim/material.hpp>

namespace vfsim::laws {

struct IncompressibleSwellingParameters {
    double E = 0;           ///< Young's modulus E_Y (Pa); μ = E_Y/3
    double k_swelling = 0;  ///< volumetric penalty k_s (Pa), ≥ 0
    double v = 1;           ///< swelling ratio v (1): prescribed volumetric strain v − 1
    double rho = 1000;      ///< mass density ρ (kg/m³), independent of v
};

class IncompressibleSwelling final : public Material {
public:
    /// Throws vfsim::Error unless E > 0, k_s ≥ 0, v > 0, ρ > 0 (all finite).
    explicit IncompressibleSwelling(const IncompressibleSwellingParameters& p);
    Status stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept override;
    double reference_density() const override { return rho_; }

    /// The free-swelling Green strain of the closed form (1): plane strain (dim 2) or 3D.
    double free_swelling_strain(int dim) const;

private:
    double mu_, k_, dilatation_, rho_;
};

}  // namespace vfsim::laws
