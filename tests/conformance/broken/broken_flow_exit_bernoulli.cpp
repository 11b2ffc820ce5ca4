// Deliberately broken flow for the conformance suite: Bernoulli all the way to the exit.
//
//     A_i = max(2(Y_mid − y_i), A_lb),  q = sqrt(2Δp/ρ) A_exit,  p_i = p_sub − ½ρq²/A_i²  (every node)
//
// The pressure recovers to p_sup exactly at the last node, so "p = p_sup from separation on"
// holds for the one node it sees, the Bernoulli invariant holds everywhere and the pressure is
// continuous; and it publishes a separation point at the narrowest section (the signal
// separation_x_m) as if it separated there. But a jet does not re-attach in a channel that
// widens 15-fold: the closed form of physics-spec §4 (Bernoulli up to the separation point,
// p_sup downstream) puts p_sup over the whole diverging part. `vfsim conform` must fail
// "separation in the diverging channel".
#include <algorithm>
#include <cmath>
#include <vector>

#include <vfsim/coupling.hpp>
#include <vfsim/plugin.hpp>

namespace {

class ExitBernoulli final : public vfsim::Coupling {
public:
    ExitBernoulli(double p_sub, double p_sup, double rho) : p_sub_(p_sub), p_sup_(p_sup), rho_(rho) {}
    vfsim::SignalList signals() const override {
        return {{"flow_rate_m2_s", "m^2/s", "q"}, {"separation_x_m", "m", "claimed separation point"}};
    }
    vfsim::SignalList constants() const override {
        return {{"y_mid_m", "m", "Y_mid"}, {"area_lower_bound_m", "m", "A_lb"}};
    }
    void setup(const vfsim::CouplingSurface& s, vfsim::Results& r) override {
        y_mid_ = s.body_max_reference.y() + 3e-4;
        floor_ = 6e-5;
        r.scalar("y_mid_m", y_mid_);
        r.scalar("area_lower_bound_m", floor_);
    }
    vfsim::Status start(const vfsim::CouplingStep&, vfsim::CouplingOutput& out) noexcept override {
        out.signals[0] = out.signals[1] = 0;
        return vfsim::Status::ok;
    }
    vfsim::Status evaluate(const vfsim::CouplingStep& in, vfsim::CouplingOutput& out) noexcept override {
        const auto& x = *in.x;
        if (x.empty()) return vfsim::Status::failed;
        for (const auto& xi : x)
            if (!xi.allFinite()) return vfsim::Status::inadmissible;
        try {
            area_.resize(x.size());
        } catch (...) {
            return vfsim::Status::failed;
        }
        std::size_t i_min = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            area_[i] = std::max(2 * (y_mid_ - x[i].y()), floor_);
            if (area_[i] < area_[i_min]) i_min = i;
        }
        const double dp = p_sub_ - p_sup_;
        const double q = (dp > 0 ? 1.0 : dp < 0 ? -1.0 : 0.0) * std::sqrt(2 * std::abs(dp) / rho_) * area_.back();
        for (std::size_t i = 0; i < x.size() && i < out.pressure.size(); ++i)
            out.pressure[i] = p_sub_ - 0.5 * rho_ * q * q / (area_[i] * area_[i]);
        if (!out.pressure.empty()) out.pressure.back() = p_sup_;  // the exit condition, exactly
        out.signals[0] = q;
        out.signals[1] = x[i_min].x();
        return vfsim::Status::ok;
    }

private:
    double p_sub_, p_sup_, rho_, y_mid_ = 0, floor_ = 0;
    std::vector<double> area_;
};

void register_all(vfsim::Registry& r) {
    vfsim::ParamList p;
    p.real("p_sub", "Pa", "subglottal pressure p_sub").non_negative();
    p.real("p_sup", "Pa", "supraglottal pressure p_sup").fallback(0.0);
    p.real("rho_air", "kg/m^3", "air density ρ").fallback(1.2).positive();
    r.add<vfsim::Coupling>(
        "broken_flow_exit_bernoulli", "Bernoulli flow to the exit, never separating (deliberately broken)", p,
        [](const vfsim::ParamValues& v) {
            return std::make_unique<ExitBernoulli>(v.real("p_sub"), v.real("p_sup"), v.real("rho_air"));
        },
        {{"p_sub", 300.0}});
}

}  // namespace

VFSIM_PLUGIN("broken_flow_exit_bernoulli", "0.0.1", register_all)
