#pragma once
/// @file epithelium_membrane.hpp
/// Epithelium membrane on the fluid-facing surface, physics-spec §3.2(d).
///
/// Physics. The membrane term ∫_Γp σ_m : ε_m(δu) d dS uses the small strain projected on the
/// surface, ε_m = P ε(u) P with P = I₃ − n⊗n, and the plane-stress membrane law
/// σ_m = 2μ_m ε_m + λ_m,ps tr(ε_m) P. In 2D plane strain ε has no z components, so on a
/// straight facet a→b this is exactly a linear 1D bar (small strain, geometry never updated):
///
///     L    = |X_b − X_a|,   t = (X_b − X_a)/L          reference length (m), unit tangent (1)
///     ε_tt = t·(u_b − u_a)/L                            tangential strain (1)
///     E*   = 2μ_m + λ_m,ps = E/(1 − ν²)                 plane-stress modulus (Pa)
///     N    = E* d ε_tt                                  stress resultant (N/m, per depth)
///     r    = [−N t, +N t]                               internal force [a_x, a_y, b_x, b_y] (N/m)
///     K    = (E* d/L) [[t⊗t, −t⊗t], [−t⊗t, t⊗t]]        tangent (N/m², constant)
///
/// Symbols: E Young's modulus (Pa), ν Poisson ratio (1), d thickness (m) of the epithelium.
/// Check: E = 50 kPa, ν = 0.4, d = 50 µm give E* d = 2.97619 N/m (2976.19 dyn/cm).
///
/// 2D only: the membrane of a 3D surface (triangles) is a later law; handles_dimension(3) is
/// false, so the kernel refuses it on a 3D mesh.
#include <vfsim/surface_law.hpp>

namespace vfsim::laws {

/// E* = E/(1 − ν²) (Pa).
inline double plane_stress_modulus(double E, double nu) { return E / (1 - nu * nu); }

class EpitheliumMembrane final : public SurfaceLaw {
public:
    /// Throws vfsim::Error unless E > 0, ν ∈ (−1, ½) and d > 0 (all finite).
    EpitheliumMembrane(double E, double nu, double thickness);
    /// r = [r_a, r_b] (N/m) and K (N/m²) in the leading 4 entries / 4×4 block; a facet with
    /// dim ≠ 2 gets Status::failed.
    Status facet_force(const Facet& f, const FacetVector& u, FacetVector& r, FacetMatrix* K) const noexcept override;
    bool handles_dimension(int dim) const noexcept override { return dim == 2; }

    /// Membrane stiffness E* d (N/m).
    double axial_stiffness() const { return axial_stiffness_; }

private:
    double axial_stiffness_;  ///< E* d
};

}  // namespace vfsim::laws
