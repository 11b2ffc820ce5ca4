#pragma once
/// @file neo_hookean.hpp
/// A compressible neo-Hookean material: the example law of the out-of-tree plugin template.
///
/// Physics (total-Lagrangian, 3×3; the kernel passes plane-strain F with F_zz = 1):
///
///     C  = FᵀF,   J = det F,   E = ½(C − I)                     right Cauchy–Green, Green strain
///     ψ  = μ/2 (tr C − 3 − 2 ln J) + λ/2 (ln J)²                 energy per reference volume (Pa)
///     S  = 2 ∂ψ/∂C = μ (I − C⁻¹) + λ ln J C⁻¹                    2nd Piola–Kirchhoff stress (Pa)
///     𝒞  = ∂S/∂E = λ C⁻¹⊗C⁻¹ + 2(μ − λ ln J) 𝕀_{C⁻¹}             material tangent (Pa)
///          (𝕀_A)_IJKL = ½(A_IK A_JL + A_IL A_JK)
///     λ  = Eν/((1+ν)(1−2ν)),   μ = E/(2(1+ν))                    Lamé parameters (Pa)
///
/// Symbols: E Young's modulus (Pa), ν Poisson ratio (1), ρ mass density (kg/m³). For small
/// strains S → λ tr(E) I + 2μ E: linear elasticity with E and ν (the conformance suite checks
/// that). det F ≤ 0 and non-finite input are refused with Status::inadmissible.
#include <vfsim/material.hpp>

namespace vfsim_template {

class NeoHookean final : public vfsim::Material {
public:
    /// E (Pa) > 0, ν ∈ (−1, ½), ρ (kg/m³) > 0; throws vfsim::Error otherwise.
    NeoHookean(double E, double nu, double rho);
    vfsim::Status stress(const vfsim::StressPoint& p, vfsim::Mat3& S, vfsim::Tensor4* C) const noexcept override;
    double reference_density() const override { return rho_; }

private:
    double lambda_, mu_, rho_;
};

}  // namespace vfsim_template
