#pragma once
/// @file kelvin_voigt.hpp
/// Kelvin–Voigt viscous stress, physics-spec §3.2(c).
///
/// Physics. The viscous term of the weak form is ∫_Ω η ε(u̇) : ε(δu) dX over the reference
/// volume, with the small strain rate ε̇ = ε(u̇) = ½(∇u̇ + ∇u̇ᵀ) (1/s, 3×3 with zero z row and
/// column in plane strain). The viscous stress and its tangent are therefore
///
///     σ_v = η ε̇                      (Pa; no factor 2: η plays the role of 2μ, λ = 0)
///     D   = ∂σ_v/∂ε̇ = η 𝕀,  D_ijkl = (η/2)(δ_ik δ_jl + δ_il δ_jk)   (Pa·s)
///
/// with η the viscosity (Pa·s). The dissipation rate density σ_v : ε̇ = η |ε̇|² ≥ 0 (W/m³).
/// The law uses sym(ε̇), so σ_v = D : ε̇ holds even for a non-symmetric input.
///
/// Block evaluation (vfsim/cell_block.hpp, ABI 2.2): the Voigt components of a symmetric ε̇ per
/// point, σ_v = (η/2)(ε̇ + ε̇ᵀ) in the operations of stress() (so the values are the same bit for
/// bit) and D = diag(η, η, η/2) in 2D, (η, η, η, η/2, η/2, η/2) in 3D, once per call.
#include <vfsim/cell_block.hpp>
#include <vfsim/viscosity.hpp>

namespace vfsim::laws {

/// σ_v = η sym(ε̇) (Pa) from the viscosity η (Pa·s) and the strain rate ε̇ (1/s).
Mat3 viscous_stress(double eta, const Mat3& strain_rate);

class KelvinVoigt final : public Viscosity, public ViscosityBlock {
public:
    /// Throws vfsim::Error unless η is finite and ≥ 0.
    explicit KelvinVoigt(double eta);
    Status stress(const Mat3& strain_rate, Mat3& sigma_v, Tensor4* D) const noexcept override;
    Status stress_cells(const RateCells<2>& in, CellStresses<2>& out) const noexcept override;
    Status stress_cells(const RateCells<3>& in, CellStresses<3>& out) const noexcept override;
    double eta() const { return eta_; }

private:
    template <int Dim>
    Status block(const RateCells<Dim>& in, CellStresses<Dim>& out) const noexcept;
    double eta_;
};

}  // namespace vfsim::laws
