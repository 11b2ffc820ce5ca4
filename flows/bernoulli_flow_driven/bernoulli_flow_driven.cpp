// Quasi-steady Bernoulli flow at a prescribed flow rate; the physics is written out in
// bernoulli_flow_driven.hpp: A_sep = r_sep A_min, Δp = sign(q)½ρq²/A_sep², p_sub = p_sup + Δp,
// p_i = p_sub − ½ρq²/A_i² (i < i_sep), p_sup (i ≥ i_sep).
#include "bernoulli_flow_driven.hpp"

#include <cmath>
#include <new>
#include <sstream>

#include <vfsim/error.hpp>

#include "../bernoulli_separation/bernoulli_separation.hpp"  // area_ratio_separation

namespace vfsim::laws {

BernoulliFlowDriven::BernoulliFlowDriven(const BernoulliFlowDrivenParameters& p)
    : BernoulliFlow(p.channel, p.p_sup_from, "bernoulli_flow_driven"), par_(p) {
    std::ostringstream why;
    require_finite(why, "q_sub", p.q_sub, "m^2/s");
    require_finite(why, "p_sup", p.p_sup, "Pa");
    require_separation_ratio(why, p.r_sep);
    require_positive(why, "rho_air", p.rho_air, "kg/m^3");
    if (!why.str().empty()) throw Error("bernoulli_flow_driven: " + why.str());
    set_constant_p_sup(p.p_sup);
}

SignalList BernoulliFlowDriven::signals() const {
    SignalList s = BernoulliFlow::signals();
    s.push_back({"subglottal_pressure_pa", "Pa", "subglottal pressure p_sub that drives the prescribed flow"});
    return s;
}

Status BernoulliFlowDriven::start(const CouplingStep& in, CouplingOutput& out) noexcept {
    const Status st = BernoulliFlow::start(in, out);
    out.signals[2] = input_signals().empty() ? par_.p_sup : in.inputs[0];
    return st;
}

Status BernoulliFlowDriven::evaluate(const CouplingStep& in, CouplingOutput& out) noexcept {
    const double p_sup = input_signals().empty() ? par_.p_sup : in.inputs[0];
    const Status st = solve(*in.x, p_sup, work_);
    if (st != Status::ok) return st;
    for (std::size_t i = 0; i < work_.p.size() && i < out.pressure.size(); ++i) out.pressure[i] = work_.p[i];
    out.signals[0] = channel_.width(*in.x);
    out.signals[1] = work_.q;
    out.signals[2] = subglottal_pressure(work_, p_sup);
    return Status::ok;
}

double BernoulliFlowDriven::subglottal_pressure(const FlowSolution& s, double p_sup) const noexcept {
    const double A_sep = par_.r_sep * s.area[static_cast<std::size_t>(s.i_min)];
    const double sign = s.q > 0 ? 1.0 : (s.q < 0 ? -1.0 : 0.0);
    return p_sup + sign * 0.5 * par_.rho_air * s.q * s.q / (A_sep * A_sep);
}

Status BernoulliFlowDriven::solve(const std::vector<Vec3>& x, double p_sup, FlowSolution& out) const noexcept {
    if (!ready()) return Status::failed;
    std::size_t i_min = 0;
    if (const Status s = channel_.areas(x, out.area, i_min); s != Status::ok) return s;
    const std::size_t n = x.size();
    const double A_min = out.area[i_min];
    if (!(A_min > 0)) return Status::failed;  // only possible with A_lb ≤ 0
    if (!std::isfinite(p_sup)) return Status::inadmissible;
    try {
        out.p.resize(n);
    } catch (const std::bad_alloc&) {
        return Status::failed;
    }
    const double A_sep = par_.r_sep * A_min;
    const std::size_t i_sep = area_ratio_separation(out.area, i_min, A_sep);
    const double q = par_.q_sub;
    out.q = q;
    out.i_min = static_cast<int>(i_min);
    out.i_sep = static_cast<int>(i_sep);
    const double p_sub = subglottal_pressure(out, p_sup);
    const double dynamic = 0.5 * par_.rho_air * q * q;  // ½ρq² (Pa·m²)
    for (std::size_t i = 0; i < n; ++i) out.p[i] = i < i_sep ? p_sub - dynamic / (out.area[i] * out.area[i]) : p_sup;
    return Status::ok;
}

}  // namespace vfsim::laws
