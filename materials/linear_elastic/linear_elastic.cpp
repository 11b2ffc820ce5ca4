#include "linear_elastic.hpp"

namespace vfsim::laws {

LinearElastic::LinearElastic(double E, double nu, double rho)
    : lambda_(lame_lambda(E, nu)), mu_(lame_mu(E, nu)), rho_(rho) {}

Status LinearElastic::stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept {
    if (!p.F.allFinite() || !(p.F.determinant() > 0)) return Status::inadmissible;
    // E = ½(H + Hᵀ + HᵀH) with H = F − I: no cancellation for small strains.
    const Mat3 H = p.F - Mat3::Identity();
    const Mat3 E = 0.5 * (H + H.transpose() + H.transpose() * H);
    S = lambda_ * E.trace() * Mat3::Identity() + 2 * mu_ * E;
    if (C) *C = isotropic_tangent(lambda_, mu_);
    return Status::ok;
}

}  // namespace vfsim::laws
