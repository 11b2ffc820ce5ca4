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
/// 3D (physics-spec-3d-growth.md A5): on a triangle the same projected law is a constant-strain
/// plane-stress membrane triangle on its 3 nodes (reference geometry, linear, no bending):
///
///     t1 = (X_1 − X_0)/|X_1 − X_0|,  n = reference unit normal,  t2 = n × t1    in-surface basis
///     (ξ_k, η_k) = (t1·(X_k − X_0), t2·(X_k − X_0)),  A the area (m²)           local coordinates
///     g_k = (∂N_k/∂ξ, ∂N_k/∂η) = (η_{k+1} − η_{k+2}, ξ_{k+2} − ξ_{k+1})/(2A)      P1 gradients (1/m)
///     [ε11, ε22, 2ε12] = Σ_k [g_kξ t1·u_k, g_kη t2·u_k, g_kη t1·u_k + g_kξ t2·u_k] = B u
///     [N11, N22, N12]  = d E/(1 − ν²) [[1, ν, 0], [ν, 1, 0], [0, 0, (1 − ν)/2]] [ε11, ε22, 2ε12]
///     r = A Bᵀ [N11, N22, N12] (N),   K = A Bᵀ D B (N/m, constant and symmetric)
///
/// The normal displacement does not enter (a pure normal field gives r = 0). Unlike the 2D bar
/// the triangle also resists stretching along z and in-surface shear. On a z-invariant
/// extrusion of a 2D mesh its in-plane forces summed over a node's two layers equal h times
/// the 2D bar's (the ε_zz terms cancel).
#include <vfsim/surface_law.hpp>

namespace vfsim::laws {

/// E* = E/(1 − ν²) (Pa).
inline double plane_stress_modulus(double E, double nu) { return E / (1 - nu * nu); }

class EpitheliumMembrane final : public SurfaceLaw, public SurfaceBlock {
public:
    /// Throws vfsim::Error unless E > 0, ν ∈ (−1, ½) and d > 0 (all finite).
    EpitheliumMembrane(double E, double nu, double thickness);
    /// 2D: r = [r_a, r_b] (N/m) and K (N/m²) in the leading 4 entries / 4×4 block. 3D: the
    /// triangle's r (N) and K (N/m) in 9 entries / 9×9. A degenerate facet gets Status::failed.
    Status facet_force(const Facet& f, const FacetVector& u, FacetVector& r, FacetMatrix* K) const noexcept override;
    bool handles_dimension(int dim) const noexcept override { return dim == 2 || dim == 3; }
    /// The same for n facets of one dim in one call (vfsim::SurfaceBlock), bit for bit.
    Status facet_forces(int n, const Facet* f, const double* u, double* r, double* K) const noexcept override;

    /// Membrane stiffness E* d (N/m).
    double axial_stiffness() const { return axial_stiffness_; }

private:
    Status bar(const Facet& f, const FacetVector& u, FacetVector& r, FacetMatrix* K) const noexcept;
    /// The bar on raw arrays: u, r of 4 entries, K (if non-null) 4×4 row-major. Both interfaces
    /// call it, so they give the same bits.
    Status bar_values(const Facet& f, const double* u, double* r, double* K) const noexcept;
    Status triangle(const Facet& f, const FacetVector& u, FacetVector& r, FacetMatrix* K) const noexcept;

    double axial_stiffness_;  ///< E* d
    double nu_;               ///< Poisson ratio ν (1) of the plane-stress triangle
};

}  // namespace vfsim::laws
