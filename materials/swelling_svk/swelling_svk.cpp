// Swelling Saint Venant–Kirchhoff law; the physics is written out in swelling_svk.hpp:
//   Ē = v^(−2/3) E + ½(v^(−2/3) − 1) I₃,   S = c_v [λ tr(Ē) I₃ + 2μ Ē],
//   C = c_v v^(−2/3) [λ I⊗I + 2μ 𝕀],       c_v = (m̄′(v−1)+1)·v^(1/3) or v^(m̄′)·v^(1/3),
//   v → v_eff = 1 + ℓ(v − 1) under load stepping.
#include "swelling_svk.hpp"

#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

#include "../common/isotropic.hpp"

namespace vfsim::laws {

namespace {

/// v^(−2/3) (1), the metric factor between the swollen and the reference configuration.
double swelling_metric(double v) {
    const double c = std::cbrt(v);
    return 1.0 / (c * c);
}

/// Ē = a E + ½(a − 1) I₃ with the metric factor a = v^(−2/3).
Mat3 swollen_green_strain_from_metric(const Mat3& E, double a) { return a * E + 0.5 * (a - 1.0) * Mat3::Identity(); }

}  // namespace

StiffnessLaw parse_stiffness_law(const std::string& name) {
    if (name == "linear") return StiffnessLaw::linear;
    if (name == "power") return StiffnessLaw::power;
    throw Error("swelling_svk: unknown stiffness_law '" + name +
                "'; valid values: linear (c_v = (m̄′(v−1)+1)·v^(1/3)), power (c_v = v^(m̄′)·v^(1/3))");
}

const char* to_string(StiffnessLaw law) { return law == StiffnessLaw::power ? "power" : "linear"; }

double effective_swelling(double v, double eigen_load) { return eigen_load == 1.0 ? v : 1.0 + eigen_load * (v - 1.0); }

double stiffness_factor(double v, double m_slope, StiffnessLaw law) {
    const double modulus_ratio = law == StiffnessLaw::power ? std::pow(v, m_slope) : m_slope * (v - 1.0) + 1.0;
    return modulus_ratio * std::cbrt(v);
}

Mat3 swollen_green_strain(const Mat3& E, double v) { return swollen_green_strain_from_metric(E, swelling_metric(v)); }

SwellingSVK::SwellingSVK(const SwellingSVKParameters& p)
    : lambda_(lame_lambda(p.E, p.nu)),
      mu_(lame_mu(p.E, p.nu)),
      rho_(p.rho),
      rho_v_(p.rho_v),
      v_(p.v),
      m_slope_(p.m_slope),
      law_(p.stiffness_law),
      metric_full_(swelling_metric(p.v)),
      stiffness_full_(stiffness_factor(p.v, p.m_slope, p.stiffness_law)) {
    std::ostringstream why;
    if (!(p.E > 0) || !std::isfinite(p.E)) why << "E = " << p.E << " Pa must be finite and > 0. ";
    if (!(p.nu > -1 && p.nu < 0.5)) why << "nu = " << p.nu << " must lie in (-1, 0.5). ";
    if (!(p.v > 0) || !std::isfinite(p.v)) why << "v = " << p.v << " must be finite and > 0. ";
    if (!std::isfinite(p.m_slope)) why << "m_slope = " << p.m_slope << " must be finite. ";
    // c_v(v_eff) is linear (or a power) in v_eff between 1 and v, so c_v > 0 at full swelling
    // implies c_v > 0 at every load step.
    if (!(stiffness_full_ > 0))
        why << "the stiffness factor c_v = " << stiffness_full_ << " at v = " << p.v << ", m_slope = " << p.m_slope
            << " (" << to_string(p.stiffness_law) << " law) must be > 0 (for the linear law m_slope*(v-1) > -1). ";
    if (!(current_density() > 0))
        why << "the swollen density rho + (v-1)*rho_v = " << current_density() << " kg/m^3 must be > 0. ";
    if (!why.str().empty()) throw Error("swelling_svk: " + why.str());
}

Status SwellingSVK::stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept {
    if (!p.F.allFinite() || !std::isfinite(p.eigen_load)) return Status::inadmissible;
    if (!(p.F.determinant() > 0)) return Status::inadmissible;
    if (p.eigen_load < 0.0 || p.eigen_load > 1.0) return Status::failed;  // caller's contract

    const bool full = p.eigen_load == 1.0;
    const double v = effective_swelling(v_, p.eigen_load);
    const double a = full ? metric_full_ : swelling_metric(v);
    const double c_v = full ? stiffness_full_ : stiffness_factor(v, m_slope_, law_);

    const Mat3 E = tensor::green_lagrange(p.F);
    const Mat3 E_bar = swollen_green_strain_from_metric(E, a);
    S = c_v * tensor::svk_stress(E_bar, lambda_, mu_);
    if (C) *C = (c_v * a) * isotropic_tangent(lambda_, mu_);
    return Status::ok;
}

}  // namespace vfsim::laws
