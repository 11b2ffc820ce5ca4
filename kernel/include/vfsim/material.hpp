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
/// `eigen_load` ∈ [0, 1] scales a law's eigenstrain (swelling) for the static load stepping of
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

    /// Mass density of the undeformed, unswollen tissue ρ0 (kg/m³).
    virtual double reference_density() const = 0;
    /// Mass density of the material as the deck describes it, e.g. ρ0 + (v − 1)ρ_v for a
    /// swelling law (kg/m³, per reference volume). Defaults to reference_density().
    virtual double current_density() const { return reference_density(); }
};

}  // namespace vfsim
