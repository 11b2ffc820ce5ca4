#pragma once
/// @file material.hpp
/// Hyperelastic constitutive law of a region (total-Lagrangian).
///
/// The kernel evaluates the law once per cell (P1: F is constant per cell): per tetrahedron of
/// a 3D mesh with the full 3×3 F, per triangle of a 2D mesh with F embedded in 3×3 for plane
/// strain, F = [[F2, 0], [0, 1]] (the kernel then uses the in-plane part of S and C).
/// The law returns the second Piola–Kirchhoff stress S (Pa) and, on request, the material
/// tangent C = ∂S/∂E (Pa) with E = ½(FᵀF − I) the Green strain.
///
/// What the kernel reads of S and C (storage of types.hpp: C(3I+J, 3K+L) = C_IJKL):
///   - 3D: S_IJ with I ≤ J (S is taken as symmetric: S_JI is never read) and the 36 entries
///     C(3I+J, 3K+L) with I ≤ J and K ≤ L, in the Voigt order xx, yy, zz, xy, yz, xz; the
///     element matrix is Bᵀ D B with D(p, q) = C(pair p, pair q) and B carrying the doubled
///     shears (2E_xy, …).
///   - 2D (plane strain): S_xx, S_yy, S_xy for the residual and the geometric stiffness, and
///     the 9 entries C(3I+J, 3K+L) with IJ, KL ∈ {xx, yy, xy}; S_zz and the z entries of C
///     are not used by the solve (S_zz enters σ_zz of the post-processing, StepView).
/// So the kernel assumes the minor symmetries C_IJKL = C_JIKL = C_IJLK (an entry with I > J
/// or K > L is never read, and a law whose tangent lacks them is assembled wrongly without
/// notice). It does not assume the major symmetry C_IJKL = C_KLIJ: the Jacobian is solved
/// by a general sparse LU. A hyperelastic law has all three; `vfsim conform` checks S = Sᵀ,
/// the minor and major symmetries, and dP/dF = δF S + F (C : sym(Fᵀ δF)) against central
/// differences. vfsim/tensor.hpp has the identity tensors, λ and μ from (E, ν), the Green
/// strain and the Saint Venant–Kirchhoff stress.
///
/// `eigen_load` ∈ [0, 1] scales a law's eigenstrain (e.g. a volume change) for the static load stepping of
/// the kernel: 0 = no eigenstrain, 1 = the full value from the deck. Laws without an
/// eigenstrain ignore it.
#include <vfsim/types.hpp>

namespace vfsim {

struct StressPoint {
    Mat3 F = Mat3::Identity();  ///< deformation gradient (1)
    double eigen_load = 1.0;    ///< load-stepping factor of the eigenstrain (1)
    /// The cell's history variables (Material::history_size() values; null for a law without):
    /// `history` the committed values (read only), `history_new` where the law writes their
    /// values at F. The kernel commits the values of the last evaluation of an accepted solve
    /// (the converged state) and discards those of a rejected or redone one.
    const double* history = nullptr;
    double* history_new = nullptr;
};

class Material {
public:
    virtual ~Material();

    /// S (Pa) and optionally C = ∂S/∂E (Pa, with minor symmetries). Must be reentrant.
    /// Returns Status::inadmissible for det F ≤ 0 or non-finite input, never throws.
    virtual Status stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept = 0;

    /// The same for n points on contiguous arrays (S[i], and C[i] when C is non-null): one call
    /// per block of cells, so a law can vectorise across cells. Returns the first status that is
    /// not ok (the outputs of the points after it are unspecified). The default calls stress()
    /// point by point.
    virtual Status stress_block(const StressPoint* p, int n, Mat3* S, Tensor4* C) const noexcept {
        for (int i = 0; i < n; ++i)
            if (const Status s = stress(p[i], S[i], C ? &C[i] : nullptr); s != Status::ok) return s;
        return Status::ok;
    }

    /// Number of history variables per cell (e.g. a damage or a plastic strain), 0 for an
    /// elastic law. The kernel keeps them per cell with the commit/discard rules of StressPoint
    /// and saves the committed values in checkpoints, so a restart stays bitwise.
    virtual int history_size() const { return 0; }
    /// Initial values of one cell's history (history_size() doubles); zeros by default.
    virtual void initial_history(double* h) const {
        for (int i = 0; i < history_size(); ++i) h[i] = 0.0;
    }

    /// Mass density ρ0 of the undeformed material, before any eigenstrain (kg/m³).
    virtual double reference_density() const = 0;
    /// Mass density of the material as the deck describes it, e.g. ρ0 + (v − 1)ρ_v for a
    /// law whose eigenstrain adds mass (kg/m³, per reference volume). Defaults to reference_density().
    virtual double current_density() const { return reference_density(); }
};

}  // namespace vfsim
