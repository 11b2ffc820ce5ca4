#include "ap_tension.hpp"

#include <cmath>

#include <vfsim/error.hpp>

#include "../common/isotropic.hpp"

namespace vfsim::laws {

APTension::APTension(const APTensionParameters& p) {
    if (!(std::isfinite(p.E) && p.E > 0)) throw Error("ap_tension: E must be finite and > 0");
    if (!(std::isfinite(p.nu) && p.nu > -1 && p.nu < 0.5)) throw Error("ap_tension: nu must lie in (-1, 0.5)");
    if (!(std::isfinite(p.length) && p.length > 0))
        throw Error("ap_tension: length must be finite and > 0 (the reference's default 0 divides by zero)");
    if (!(std::isfinite(p.eta) && p.eta >= 0)) throw Error("ap_tension: eta must be finite and >= 0");
    const double mu = lame_mu(p.E, p.nu);
    if (!(std::isfinite(p.muscle_stress) && p.muscle_stress > -mu))
        throw Error("ap_tension: muscle_stress must be finite and > -mu = -E/(2(1+nu)) (a net tension)");
    const double sign = p.reference_sign ? -1.0 : 1.0;
    c_.stiffness = sign * 2 * (mu + p.muscle_stress) / (p.length * p.length);
    c_.damping = sign * p.eta / (p.length * p.length);
}

Status APTension::coefficients(double density, BodyCoefficients& out) const noexcept {
    if (!(std::isfinite(density) && density > 0)) return Status::inadmissible;
    out = c_;
    return Status::ok;
}

}  // namespace vfsim::laws
