#include "rayleigh_damping.hpp"

#include <cmath>

#include <vfsim/error.hpp>

#include "../common/isotropic.hpp"

namespace vfsim::laws {

RayleighStiffness::RayleighStiffness(double beta, double E, double nu) {
    if (!(std::isfinite(beta) && beta >= 0)) throw Error("rayleigh_stiffness: beta must be finite and >= 0");
    if (!(std::isfinite(E) && E > 0)) throw Error("rayleigh_stiffness: E must be finite and > 0");
    if (!(std::isfinite(nu) && nu > -1 && nu < 0.5)) throw Error("rayleigh_stiffness: nu must lie in (-1, 0.5)");
    beta_lambda_ = beta * lame_lambda(E, nu);
    beta_mu_ = beta * lame_mu(E, nu);
}

Status RayleighStiffness::stress(const Mat3& strain_rate, Mat3& sigma_v, Tensor4* D) const noexcept {
    if (!strain_rate.allFinite()) return Status::inadmissible;
    const Mat3 rate = 0.5 * (strain_rate + strain_rate.transpose());  // σ_v = D : ε̇ for any input
    sigma_v = beta_lambda_ * rate.trace() * Mat3::Identity() + 2 * beta_mu_ * rate;
    if (D) *D = isotropic_tangent(beta_lambda_, beta_mu_);
    return Status::ok;
}

RayleighMass::RayleighMass(double alpha) : alpha_(alpha) {
    if (!(std::isfinite(alpha) && alpha >= 0)) throw Error("rayleigh_mass: alpha must be finite and >= 0");
}

Status RayleighMass::coefficients(double density, BodyCoefficients& out) const noexcept {
    if (!(std::isfinite(density) && density > 0)) return Status::inadmissible;
    out.stiffness = 0.0;
    out.damping = alpha_ * density;
    return Status::ok;
}

}  // namespace vfsim::laws
