#pragma once
/// @file swelling_neohookean.hpp
/// Swelling compressible neo-Hookean law: the swelling convention of swelling_svk applied to a
/// compressible neo-Hookean energy (the second swellable material law of vfsim).
///
/// Physics (total-Lagrangian, all tensors 3×3; plane strain embeds F with F_zz = 1). A cell
/// swollen by the volume ratio v is stress free at F = v^(1/3) I₃; its elastic part is
///
///     F_e = v^(−1/3) F,   C_e = F_eᵀF_e = a C,   a = v^(−2/3),   J_e = det F_e = J / v
///
/// The energy per unit swollen volume is m(v) ψ(F_e) with the compressible neo-Hookean
///
///     ψ(C_e) = μ/2 (tr C_e − 3 − 2 ln J_e) + λ/2 (ln J_e)²                (J/m³ = Pa)
///
/// and the stiffness ratio m(v) = m̄′(v − 1) + 1 ("linear", the 2D study) or v^(m̄′) ("power").
/// Per unit reference volume (one swollen volume is v reference volumes)
///
///     W(C) = v m(v) ψ(a C)                                                 (Pa)
///     S    = 2 ∂W/∂C = c_v S_e,       c_v = m(v) v^(1/3)     (the c_v of swelling_svk)
///     S_e  = 2 ∂ψ/∂C_e = μ (I − C_e⁻¹) + λ ln J_e C_e⁻¹                    (Pa)
///     C    = ∂S/∂E = c_v a 𝒞_e,
///     𝒞_e  = 2 ∂S_e/∂C_e = λ C_e⁻¹⊗C_e⁻¹ + 2(μ − λ ln J_e) 𝕀_{C_e⁻¹},
///     (𝕀_A)_IJKL = ½(A_IK A_JL + A_IL A_JK)
///
/// with E = ½(C − I) the Green strain, λ = Eν/((1+ν)(1−2ν)) and μ = E/(2(1+ν)) (Pa) the Lamé
/// parameters of the unswollen tissue. For small strains S_e → λ tr(Ē) I + 2μ Ē with
/// Ē = ½(C_e − I), the swollen Green strain of swelling_svk, so at small strain and v = 1 the two
/// laws coincide (both are then linear elasticity with E and ν); at v ≠ 1 they agree to first
/// order in (v − 1) and in the strain.
///
/// Load stepping: StressPoint::eigen_load ℓ ∈ [0, 1] replaces v by v_eff = 1 + ℓ(v − 1) in a,
/// J_e and c_v (as in swelling_svk); the densities ρ = ρ0 + (v − 1)ρ_v use the full v.
///
/// Symbols and units: v swelling ratio (1), m̄′ stiffness slope (1), E Young's modulus (Pa),
/// ν Poisson ratio (1), ρ0, ρ_v densities (kg/m³). Check: at F = v^(1/3) I₃ (3D) the stress is
/// zero; at F = I₃ it is the uniform S = c_v[μ(1 − v^(2/3)) − λ ln v · v^(2/3)] I₃.
#include <vfsim/material.hpp>

#include "../swelling_svk/swelling_svk.hpp"  // StiffnessLaw, effective_swelling, stiffness_factor

namespace vfsim::laws {

struct SwellingNeoHookeanParameters {
    double E = 0;         ///< Young's modulus E (Pa)
    double nu = 0.4;      ///< Poisson ratio ν (1)
    double rho = 1000;    ///< nominal density ρ0 (kg/m³)
    double rho_v = 1000;  ///< density ρ_v of the swelling fluid (kg/m³)
    double v = 1;         ///< swelling ratio v (1)
    double m_slope = 0;   ///< stiffness slope m̄′ (1)
    StiffnessLaw stiffness_law = StiffnessLaw::linear;
};

/// S_e = μ(I − C_e⁻¹) + λ ln J_e C_e⁻¹ (Pa) and, if wanted, 𝒞_e = 2∂S_e/∂C_e (Pa) of the
/// compressible neo-Hookean energy, from C_e⁻¹ and ln J_e.
void neo_hookean_stress(double lambda, double mu, const Mat3& C_e_inv, double log_J_e, Mat3& S_e, Tensor4* tangent);

class SwellingNeoHookean final : public Material {
public:
    /// Throws vfsim::Error for parameters without a physical meaning (as swelling_svk):
    /// E ≤ 0, ν ∉ (−1, ½), v ≤ 0, c_v ≤ 0 at full swelling, ρ0 + (v − 1)ρ_v ≤ 0.
    explicit SwellingNeoHookean(const SwellingNeoHookeanParameters& p);

    /// S = c_v S_e(v_eff^(−2/3) C) and C = c_v v_eff^(−2/3) 𝒞_e. Status::inadmissible for
    /// det F ≤ 0 or non-finite F or ℓ; Status::failed for ℓ ∉ [0, 1]. Never throws.
    Status stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept override;
    double reference_density() const override { return rho_; }
    double current_density() const override { return rho_ + (v_ - 1) * rho_v_; }

    double lambda() const { return lambda_; }
    double mu() const { return mu_; }

private:
    double lambda_, mu_, rho_, rho_v_, v_, m_slope_;
    StiffnessLaw law_;
};

}  // namespace vfsim::laws
