// Epithelium membrane as a linear bar per facet; the physics is written out in
// epithelium_membrane.hpp:  ε_tt = t·(u_b − u_a)/L,  N = E* d ε_tt,  r = [−N t, N t],
// K = (E* d/L)[[t⊗t, −t⊗t], [−t⊗t, t⊗t]],  E* = E/(1 − ν²).
#include "epithelium_membrane.hpp"

#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

namespace vfsim::laws {

EpitheliumMembrane::EpitheliumMembrane(double E, double nu, double thickness)
    : axial_stiffness_(plane_stress_modulus(E, nu) * thickness) {
    std::ostringstream why;
    if (!(E > 0) || !std::isfinite(E)) why << "E = " << E << " Pa must be finite and > 0. ";
    if (!(nu > -1 && nu < 0.5)) why << "nu = " << nu << " must lie in (-1, 0.5). ";
    if (!(thickness > 0) || !std::isfinite(thickness))
        why << "thickness = " << thickness << " m must be finite and > 0. ";
    if (!why.str().empty()) throw Error("epithelium_membrane: " + why.str());
}

Status EpitheliumMembrane::facet_force(const Facet& f, const Vec2& ua, const Vec2& ub, Vec4& r,
                                       Mat4* K) const noexcept {
    if (!f.Xa.allFinite() || !f.Xb.allFinite() || !ua.allFinite() || !ub.allFinite())
        return Status::inadmissible;
    const Vec2 edge = f.Xb - f.Xa;
    const double L = edge.norm();
    if (!(L > 0)) return Status::failed;  // degenerate facet: no tangent
    const Vec2 t = edge / L;

    const double eps_tt = t.dot(ub - ua) / L;
    const double N = axial_stiffness_ * eps_tt;
    r.head<2>() = -N * t;
    r.tail<2>() = N * t;

    if (K) {
        const Mat2 tt = t * t.transpose();  // evaluated first: K is symmetric bit for bit
        const Mat2 ktt = (axial_stiffness_ / L) * tt;
        K->topLeftCorner<2, 2>() = ktt;
        K->topRightCorner<2, 2>() = -ktt;
        K->bottomLeftCorner<2, 2>() = -ktt;
        K->bottomRightCorner<2, 2>() = ktt;
    }
    return Status::ok;
}

}  // namespace vfsim::laws
