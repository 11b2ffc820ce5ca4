#pragma once
/// @file swelling_svk.hpp
/// Swelling Saint Venant–Kirchhoff law ("NoShape" linear variant), physics-spec §3.2(b).
///
/// Physics (total-Lagrangian, all tensors 3×3; plane strain embeds F with F_zz = 1):
///
///     E  = ½(FᵀF − I₃)                                Green strain (1)
///     Ē  = v^(−2/3) E + ½(v^(−2/3) − 1) I₃            swollen Green strain (1); the identity
///                                                     is the full I₃, so Ē_zz = ½(v^(−2/3)−1)
///     S  = c_v [ λ tr(Ē) I₃ + 2μ Ē ]                  second Piola–Kirchhoff stress (Pa)
///     C  = ∂S/∂E = c_v v^(−2/3) [ λ I⊗I + 2μ 𝕀 ]      material tangent (Pa)
///
///     c_v = (m̄′(v − 1) + 1) · v^(1/3)   stiffness factor, "linear" law (2D study, default)
///     c_v = v^(m̄′) · v^(1/3)            stiffness factor, "power" law (3D study, §8.3)
///     λ = Eν/((1+ν)(1−2ν)),  μ = E/(2(1+ν))   Lamé parameters (Pa) of the unswollen tissue
///
/// Symbols: v = V/V0 swelling ratio (1), m̄′ swelling-induced stiffness slope (1), E Young's
/// modulus (Pa), ν Poisson ratio (1). Mass densities (kg/m³): ρ0 of the unswollen tissue and
/// ρ_v of the swelling fluid; a swollen cell weighs ρ = ρ0 + (v − 1)ρ_v per reference volume.
///
/// Load stepping (§6.2): StressPoint::eigen_load ℓ ∈ [0, 1] replaces v by the effective
/// swelling v_eff = 1 + ℓ(v − 1) everywhere in Ē, c_v and C. The densities use the full v.
///
/// Block evaluation (vfsim/cell_block.hpp, ABI 2.2): a block of cells per call, on the in-plane
/// block of F in 2D (F_zz = 1): E_iz = 0 and Ē_zz = ½(v^(−2/3) − 1), so S and C of the in-plane
/// components need no 3×3 algebra; the values are those of stress() bit for bit (the same
/// operations in the same order; the dropped terms are exact zeros). C is the same for every
/// point of a block (it depends on ℓ only) and is computed once per call. The plane-strain
/// block with S_zz (ABI 2.3, PlaneStrainBlock) is the same loop, writing S_zz as well.
///
/// Checks: at F = I₃ the stress is the uniform pressure S = c_v(3λ + 2μ)·½(v^(−2/3) − 1) I₃
/// (compressive for v > 1); F = v^(1/3) I₃ is stress free (impossible in plane strain).
#include <string>

#include <vfsim/cell_block.hpp>
#include <vfsim/material.hpp>

namespace vfsim::laws {

/// How the stiffness changes with swelling (the factor in front of v^(1/3) in c_v).
enum class StiffnessLaw { linear, power };

/// "linear" or "power"; throws vfsim::Error naming the valid values otherwise.
StiffnessLaw parse_stiffness_law(const std::string& name);
const char* to_string(StiffnessLaw law);

/// v_eff = 1 + ℓ(v − 1) (1): swelling ratio at load-stepping factor ℓ.
double effective_swelling(double v, double eigen_load);
/// c_v (1): (m̄′(v − 1) + 1)·v^(1/3) or v^(m̄′)·v^(1/3).
double stiffness_factor(double v, double m_slope, StiffnessLaw law);
/// Ē = v^(−2/3) E + ½(v^(−2/3) − 1) I₃ (1) from the Green strain E (1).
Mat3 swollen_green_strain(const Mat3& E, double v);

struct SwellingSVKParameters {
    double E = 0;         ///< Young's modulus E (Pa)
    double nu = 0.4;      ///< Poisson ratio ν (1)
    double rho = 1000;    ///< nominal density ρ0 (kg/m³)
    double rho_v = 1000;  ///< density of the swelling fluid ρ_v (kg/m³)
    double v = 1;         ///< swelling ratio v (1)
    double m_slope = 0;   ///< stiffness slope m̄′ (1)
    StiffnessLaw stiffness_law = StiffnessLaw::linear;
};

class SwellingSVK final : public Material, public MaterialBlock, public PlaneStrainBlock {
public:
    /// Throws vfsim::Error for parameters without a physical meaning: E ≤ 0, ν ∉ (−1, ½),
    /// v ≤ 0, c_v ≤ 0 at full swelling (linear law with m̄′(v − 1) ≤ −1) or a current density
    /// ρ0 + (v − 1)ρ_v ≤ 0.
    explicit SwellingSVK(const SwellingSVKParameters& p);

    Status stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept override;
    Status stress_cells(const MaterialCells<2>& in, CellStresses<2>& out) const noexcept override;
    Status stress_cells(const MaterialCells<3>& in, CellStresses<3>& out) const noexcept override;
    /// The plane-strain block and S_zz = c_v [λ tr(Ē) + 2μ Ē_zz] (Pa) per point (ABI 2.3).
    Status stress_cells_zz(const MaterialCells<2>& in, CellStresses<2>& out, double* S_zz) const noexcept override;
    double reference_density() const override { return rho_; }
    double current_density() const override { return rho_ + (v_ - 1) * rho_v_; }

    double lambda() const { return lambda_; }
    double mu() const { return mu_; }

private:
    /// Metric factor a = v_eff^(−2/3) and stiffness factor c_v (1) at eigen_load ℓ.
    void factors(double eigen_load, double& a, double& c_v) const;
    /// The plane-strain block; S_zz per point as well with WithZZ.
    template <bool WithZZ>
    Status plane_strain(const MaterialCells<2>& in, CellStresses<2>& out, double* S_zz) const noexcept;
    double lambda_, mu_, rho_, rho_v_, v_, m_slope_;
    StiffnessLaw law_;
    double metric_full_;     ///< v^(−2/3) at ℓ = 1
    double stiffness_full_;  ///< c_v at ℓ = 1
};

}  // namespace vfsim::laws
