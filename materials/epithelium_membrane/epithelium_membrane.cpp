// Epithelium membrane: a linear bar per line facet (2D), a constant-strain plane-stress triangle
// per triangle facet (3D); the physics is written out in epithelium_membrane.hpp. 2D:
// ε_tt = t·(u_b − u_a)/L,  N = E* d ε_tt,  r = [−N t, N t],  K = (E* d/L)[[t⊗t, −t⊗t], [−t⊗t, t⊗t]],
// E* = E/(1 − ν²). 3D: r = A Bᵀ D B u with the in-surface strain operator B.
#include "epithelium_membrane.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include <vfsim/error.hpp>

namespace vfsim::laws {

EpitheliumMembrane::EpitheliumMembrane(double E, double nu, double thickness)
    : axial_stiffness_(plane_stress_modulus(E, nu) * thickness), nu_(nu) {
    std::ostringstream why;
    if (!(E > 0) || !std::isfinite(E)) why << "E = " << E << " Pa must be finite and > 0. ";
    if (!(nu > -1 && nu < 0.5)) why << "nu = " << nu << " must lie in (-1, 0.5). ";
    if (!(thickness > 0) || !std::isfinite(thickness))
        why << "thickness = " << thickness << " m must be finite and > 0. ";
    if (!why.str().empty()) throw Error("epithelium_membrane: " + why.str());
}

Status EpitheliumMembrane::facet_force(const Facet& f, const FacetVector& u, FacetVector& r,
                                       FacetMatrix* K) const noexcept {
    if (f.dim == 2) return bar(f, u, r, K);
    if (f.dim == 3) return triangle(f, u, r, K);
    return Status::failed;
}

Status EpitheliumMembrane::triangle(const Facet& f, const FacetVector& u, FacetVector& r,
                                    FacetMatrix* K) const noexcept {
    for (int k = 0; k < 3; ++k)
        if (!f.X[k].allFinite()) return Status::inadmissible;
    if (!u.head<9>().allFinite()) return Status::inadmissible;
    const Vec3 e1 = f.X[1] - f.X[0], e2 = f.X[2] - f.X[0];
    const Vec3 area_vector = 0.5 * e1.cross(e2);
    const double A = area_vector.norm();
    if (!(A > 0)) return Status::failed;  // degenerate facet: no surface basis
    const Vec3 t1 = e1.normalized();
    const Vec3 t2 = (area_vector / A).cross(t1);  // in-surface, ⟂ t1 (its sign is immaterial)
    double xi[3], eta[3];
    for (int k = 0; k < 3; ++k) xi[k] = t1.dot(f.X[k] - f.X[0]), eta[k] = t2.dot(f.X[k] - f.X[0]);
    // B: rows ε11, ε22, 2ε12; columns node-major [k_x, k_y, k_z].
    Eigen::Matrix<double, 3, 9> B;
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        const double gx = (eta[a] - eta[b]) / (2 * A), gy = (xi[b] - xi[a]) / (2 * A);
        B.block<1, 3>(0, 3 * k) = gx * t1.transpose();
        B.block<1, 3>(1, 3 * k) = gy * t2.transpose();
        B.block<1, 3>(2, 3 * k) = gy * t1.transpose() + gx * t2.transpose();
    }
    Mat3 D;
    D << 1, nu_, 0, nu_, 1, 0, 0, 0, 0.5 * (1 - nu_);
    D *= axial_stiffness_;  // d E/(1 − ν²)
    const Eigen::Matrix<double, 9, 9> Kt = A * B.transpose() * D * B;
    r.head<9>() = Kt * u.head<9>();
    if (K) K->block<9, 9>(0, 0) = Kt;
    return Status::ok;
}

Status EpitheliumMembrane::bar_values(const Facet& f, const double* u, double* r, double* K) const noexcept {
    const Vec2 Xa = f.X[0].head<2>(), Xb = f.X[1].head<2>();
    const Vec2 ua = Eigen::Map<const Vec2>(u), ub = Eigen::Map<const Vec2>(u + 2);
    if (!Xa.allFinite() || !Xb.allFinite() || !ua.allFinite() || !ub.allFinite()) return Status::inadmissible;
    const Vec2 edge = Xb - Xa;
    const double L = edge.norm();
    if (!(L > 0)) return Status::failed;  // degenerate facet: no tangent
    const Vec2 t = edge / L;

    const double eps_tt = t.dot(ub - ua) / L;
    const double N = axial_stiffness_ * eps_tt;
    const Vec2 ra = -N * t, rb = N * t;
    r[0] = ra.x(), r[1] = ra.y(), r[2] = rb.x(), r[3] = rb.y();

    if (K) {
        const Mat2 tt = t * t.transpose();  // evaluated first: K is symmetric bit for bit
        const Mat2 ktt = (axial_stiffness_ / L) * tt;
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                K[4 * i + j] = K[4 * (i + 2) + j + 2] = ktt(i, j);
                K[4 * i + j + 2] = K[4 * (i + 2) + j] = -ktt(i, j);
            }
    }
    return Status::ok;
}

Status EpitheliumMembrane::bar(const Facet& f, const FacetVector& u, FacetVector& r, FacetMatrix* K) const noexcept {
    double ru[4], k[16];
    const Status st = bar_values(f, u.data(), ru, K ? k : nullptr);
    if (st != Status::ok) return st;
    for (int p = 0; p < 4; ++p) r[p] = ru[p];
    if (K)
        for (int p = 0; p < 4; ++p)
            for (int q = 0; q < 4; ++q) (*K)(p, q) = k[4 * p + q];
    return Status::ok;
}

Status EpitheliumMembrane::facet_forces(int n, const Facet* f, const double* u, double* r, double* K) const noexcept {
    for (int k = 0; k < n; ++k) {
        if (f[k].dim == 2) {
            const Status st = bar_values(f[k], u + 4 * k, r + 4 * k, K ? K + 16 * k : nullptr);
            if (st != Status::ok) return st;
            continue;
        }
        if (f[k].dim != 3) return Status::failed;
        FacetVector uf = Eigen::Map<const FacetVector>(u + 9 * k), rf;
        FacetMatrix Kf;
        const Status st = triangle(f[k], uf, rf, K ? &Kf : nullptr);
        if (st != Status::ok) return st;
        for (int p = 0; p < 9; ++p) r[9 * k + p] = rf[p];
        if (K)
            for (int p = 0; p < 9; ++p)
                for (int q = 0; q < 9; ++q) K[81 * k + 9 * p + q] = Kf(p, q);
    }
    return Status::ok;
}

}  // namespace vfsim::laws
