#include "incompressible_swelling.hpp"

#include <cmath>

#include <vfsim/error.hpp>

#include "../common/isotropic.hpp"

namespace vfsim::laws {

IncompressibleSwelling::IncompressibleSwelling(const IncompressibleSwellingParameters& p)
    : mu_(p.E / 3.0), k_(p.k_swelling), dilatation_(p.v - 1.0), rho_(p.rho) {
    if (!(std::isfinite(p.E) && p.E > 0)) throw Error("incompressible_swelling: E must be finite and > 0");
    if (!(std::isfinite(p.k_swelling) && p.k_swelling >= 0))
        throw Error("incompressible_swelling: k_swelling must be finite and >= 0");
    if (!(std::isfinite(p.v) && p.v > 0)) throw Error("incompressible_swelling: v must be finite and > 0");
    if (!(std::isfinite(p.rho) && p.rho > 0)) throw Error("incompressible_swelling: rho must be finite and > 0");
}

Status IncompressibleSwelling::stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept {
    if (!p.F.allFinite() || !std::isfinite(p.eigen_load) || !(p.F.determinant() > 0)) return Status::inadmissible;
    // E = ½(H + Hᵀ + HᵀH) with H = F − I: no cancellation for small strains.
    const Mat3 H = p.F - Mat3::Identity();
    const Mat3 E = 0.5 * (H + H.transpose() + H.transpose() * H);
    S = 2 * mu_ * E + k_ * (E.trace() - p.eigen_load * dilatation_) * Mat3::Identity();
    if (C) *C = isotropic_tangent(k_, mu_);
    return Status::ok;
}

double IncompressibleSwelling::free_swelling_strain(int dim) const {
    // S_xx = 2μe + k_s(d·e − (v−1)) = 0 with d = 2 (plane strain, E_zz = 0) or 3.
    return dim == 2 ? k_ * dilatation_ / (2 * (mu_ + k_)) : k_ * dilatation_ / (2 * mu_ + 3 * k_);
}

}  // namespace vfsim::laws
