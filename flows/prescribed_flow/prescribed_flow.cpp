// The prescribed glottal flow rate of prescribed_flow.hpp.
#include "prescribed_flow.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <vfsim/error.hpp>

namespace vfsim::laws {

double prescribed_flow_rate(const PrescribedFlowParameters& p, double t) {
    const double pi = std::numbers::pi;
    const double s = t - p.t0;
    if (s < 0) return 0.0;
    if (p.shape == FlowShape::pulse) {
        if (s > p.pulse_width) return 0.0;
        const double v = std::sin(pi * s / p.pulse_width);
        return p.q_peak * v * v;
    }
    const double T = 1 / p.f0;
    const double To = p.open_quotient * T * p.speed_quotient / (1 + p.speed_quotient);
    const double Tc = p.open_quotient * T / (1 + p.speed_quotient);
    const double tau = std::fmod(s, T);
    if (tau < To) return p.q_peak * 0.5 * (1 - std::cos(pi * tau / To));
    if (tau < To + Tc) return p.q_peak * std::cos(pi * (tau - To) / (2 * Tc));
    return 0.0;
}

PrescribedFlow::PrescribedFlow(const PrescribedFlowParameters& p) : par_(p) {
    std::ostringstream why;
    if (!std::isfinite(p.q_peak)) why << "q_peak = " << p.q_peak << " m^2/s must be finite. ";
    if (!(p.pulse_width > 0)) why << "pulse_width = " << p.pulse_width << " s must be > 0. ";
    if (!(p.f0 > 0)) why << "f0 = " << p.f0 << " Hz must be > 0. ";
    if (!(p.open_quotient > 0 && p.open_quotient <= 1)) why << "open_quotient must be in (0, 1]. ";
    if (!(p.speed_quotient > 0)) why << "speed_quotient must be > 0. ";
    if (!why.str().empty()) throw Error("prescribed_flow: " + why.str());
}

Status PrescribedFlow::start(const CouplingStep& in, CouplingOutput& out) noexcept {
    out.signals[0] = prescribed_flow_rate(par_, in.t);
    return Status::ok;
}

Status PrescribedFlow::evaluate(const CouplingStep& in, CouplingOutput& out) noexcept {
    out.signals[0] = prescribed_flow_rate(par_, in.t);
    return Status::ok;
}

}  // namespace vfsim::laws
