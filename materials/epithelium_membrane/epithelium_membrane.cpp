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

Status EpitheliumMembrane::facet_force(const Facet& f, const FacetVector& u, FacetVector& r,
                                       FacetMatrix* K) const noexcept {
    if (f.dim != 2) return Status::failed;  // a line facet of a plane-strain model only
    const Vec2 Xa = f.X[0].head<2>(), Xb = f.X[1].head<2>();
    const Vec2 ua = u.segment<2>(0), ub = u.segment<2>(2);
    if (!Xa.allFinite() || !Xb.allFinite() || !ua.allFinite() || !ub.allFinite()) return Status::inadmissible;
    const Vec2 edge = Xb - Xa;
    const double L = edge.norm();
    if (!(L > 0)) return Status::failed;  // degenerate facet: no tangent
    const Vec2 t = edge / L;

    const double eps_tt = t.dot(ub - ua) / L;
    const double N = axial_stiffness_ * eps_tt;
    r.segment<2>(0) = -N * t;
    r.segment<2>(2) = N * t;

    if (K) {
        const Mat2 tt = t * t.transpose();  // evaluated first: K is symmetric bit for bit
        const Mat2 ktt = (axial_stiffness_ / L) * tt;
        K->block<2, 2>(0, 0) = ktt;
        K->block<2, 2>(0, 2) = -ktt;
        K->block<2, 2>(2, 0) = -ktt;
        K->block<2, 2>(2, 2) = ktt;
    }
    return Status::ok;
}

}  // namespace vfsim::laws
