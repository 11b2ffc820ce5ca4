#pragma once
/// @file linear_elastic.hpp
/// Isotropic linear elasticity in the total-Lagrangian kernel.
///
///     S = λ tr(E) I + 2μ E,   E = ½(FᵀF − I),   C = ∂S/∂E = λ I⊗I + 2μ 𝕀
///     λ = Eν/((1+ν)(1−2ν)),   μ = E/(2(1+ν))
///
/// S is linear in the Green strain, so for small displacement gradients this is classic
/// small-strain linear elasticity (σ = λ tr(ε) I + 2μ ε + O(|∇u|²)); under large rotations it
/// stays objective (it is the Saint Venant–Kirchhoff law). Units: E, S, C in Pa; ρ in kg/m³.
#include <vfsim/material.hpp>

#include "../common/isotropic.hpp"  // lame_lambda, lame_mu, isotropic_tangent

namespace vfsim::laws {

class LinearElastic final : public Material {
public:
    LinearElastic(double E, double nu, double rho);
    Status stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept override;
    double reference_density() const override { return rho_; }

private:
    double lambda_, mu_, rho_;
};

}  // namespace vfsim::laws
