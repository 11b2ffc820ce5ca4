// Work transfer from the flow to the fold and its balance against the viscous dissipation
// over whole cycles (definitions in flow_work.hpp; models spec §5).
#include "flow_work.hpp"

#include <cmath>
#include <limits>

#include <vfsim/error.hpp>

namespace vfsim::post {

double body_dissipation_rate(const StepView& s) {
    double d = 0;
    for (int c = 0, nc = s.num_cells(); c < nc; ++c)
        d += s.cell_measure(c) * (s.viscous_stress(c).array() * s.strain_rate(c).array()).sum();
    return d;
}

namespace {

/// ∫_{t_0}^{τ} y dt of the piecewise-linear interpolant of the samples, for τ in [t_0, t_last].
/// `cum` holds the trapezoid integral up to every sample.
double integral_to(const std::vector<double>& t, const std::vector<double>& y, const std::vector<double>& cum, size_t i,
                   double tau) {
    // τ lies in [t_i, t_{i+1}]: add the trapezoid from t_i to τ of the linear interpolant
    if (i + 1 >= t.size()) return cum[i];
    const double h = t[i + 1] - t[i], s = tau - t[i];
    const double y_tau = y[i] + (y[i + 1] - y[i]) * s / h;
    return cum[i] + 0.5 * (y[i] + y_tau) * s;
}

std::vector<double> cumulative(const std::vector<double>& t, const std::vector<double>& y) {
    std::vector<double> c(t.size(), 0.0);
    for (size_t i = 1; i < t.size(); ++i) c[i] = c[i - 1] + 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
    return c;
}

}  // namespace

CycleIntegrals integrate_whole_cycles(const std::vector<double>& t, const std::vector<double>& marker,
                                      const std::vector<double>& a, const std::vector<double>& b) {
    CycleIntegrals out;
    if (t.size() < 3) return out;
    double mean = 0;
    for (const double m : marker) mean += m;
    mean /= static_cast<double>(marker.size());
    struct Crossing {
        size_t i;
        double tau;
    };
    std::vector<Crossing> x;
    for (size_t i = 0; i + 1 < t.size(); ++i)
        if (marker[i] < mean && marker[i + 1] >= mean) {
            const double s = (mean - marker[i]) / (marker[i + 1] - marker[i]);
            x.push_back({i, t[i] + s * (t[i + 1] - t[i])});
        }
    if (x.size() < 2) return out;
    const auto ca = cumulative(t, a), cb = cumulative(t, b);
    const Crossing &first = x.front(), &last = x.back();
    out.cycles = static_cast<int>(x.size()) - 1;
    out.t_first = first.tau, out.t_last = last.tau;
    out.a = integral_to(t, a, ca, last.i, last.tau) - integral_to(t, a, ca, first.i, first.tau);
    out.b = integral_to(t, b, cb, last.i, last.tau) - integral_to(t, b, cb, first.i, first.tau);
    return out;
}

FlowWork::FlowWork(std::string flow_rate) : flow_rate_(std::move(flow_rate)) {
    if (flow_rate_.empty()) throw Error("flow_work: 'flow_rate' must name a signal (e.g. flow_rate_m2_s)");
}

void FlowWork::setup(const RunSetup& s) { slot_ = s.signal(flow_rate_); }

void FlowWork::observe(const StepView& s, double* row) {
    if (s.step() == 0) {
        power_mean_ = TrapezoidMean();
        t_.clear(), q_.clear(), power_.clear(), dissipation_.clear();
    }
    const double p = s.pressure_power(), d = body_dissipation_rate(s);
    row[0] = p;
    row[1] = d;
    if (!in_window(s)) return;
    power_mean_.add(s.time(), p);
    t_.push_back(s.time());
    q_.push_back(s.signal(slot_));
    power_.push_back(p);
    dissipation_.push_back(d);
}

void FlowWork::finish(Results& r) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.scalar("flow_power_mean_w_m", power_mean_.mean());
    const CycleIntegrals c = integrate_whole_cycles(t_, q_, power_, dissipation_);
    const double k = c.cycles > 0 ? static_cast<double>(c.cycles) : nan;
    r.scalar("flow_work_per_cycle_j_m", c.a / k);
    r.scalar("viscous_dissipation_per_cycle_j_m", c.b / k);
    r.scalar("flow_work_dissipated_fraction", c.cycles > 0 && c.a != 0 ? c.b / c.a : nan);
    r.scalar("flow_work_cycles", c.cycles);
}

std::string FlowWork::save_state() const {
    StateWriter w("flow_work/1");
    power_mean_.save(w);
    w.vec(t_), w.vec(q_), w.vec(power_), w.vec(dissipation_);
    return w.bytes();
}

void FlowWork::load_state(const std::string& state) {
    StateReader r(state, "flow_work/1", "flow_work");
    power_mean_.load(r);
    t_ = r.vec<double>(), q_ = r.vec<double>(), power_ = r.vec<double>(), dissipation_ = r.vec<double>();
    r.done();
    if (q_.size() != t_.size() || power_.size() != t_.size() || dissipation_.size() != t_.size())
        throw Error("flow_work: cannot restart: inconsistent sample counts in the checkpoint");
}

}  // namespace vfsim::post
