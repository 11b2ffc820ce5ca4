// Deliberately broken flow for the conformance suite: Bernoulli everywhere.
//
//     A_i = max(2(Y_mid − y_i), A_lb),  A_sep = r_sep min_i A_i,  q = sqrt(2Δp/ρ) A_sep,
//     p_i = p_sub − ½ρq²/A_i²   at EVERY node (the pressure ignores separation)
//
// It reports i_sep (the node nearest A_sep downstream of the minimum) like
// bernoulli_separation, but downstream of it the pressure keeps recovering instead of staying
// at p_sup. `vfsim conform` must fail "p = p_sup from separation on".
#include <algorithm>
#include <cmath>

#include <vfsim/flow.hpp>
#include <vfsim/plugin.hpp>

namespace {

class NoSeparation final : public vfsim::Flow {
public:
    NoSeparation(double p_sub, double p_sup, double rho) : p_sub_(p_sub), p_sup_(p_sup), rho_(rho) {}
    void setup(const vfsim::FlowGeometry& g) override {
        y_mid_ = g.y_mid;
        floor_ = g.area_floor;
    }
    vfsim::Status evaluate(const std::vector<vfsim::Vec2>& x, vfsim::FlowResult& out) const noexcept override {
        for (const auto& xi : x)
            if (!xi.allFinite()) return vfsim::Status::inadmissible;
        try {
            out.area.resize(x.size());
            out.p.resize(x.size());
        } catch (...) {
            return vfsim::Status::failed;
        }
        std::size_t i_min = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            out.area[i] = std::max(2 * (y_mid_ - x[i].y()), floor_);
            if (out.area[i] < out.area[i_min]) i_min = i;
        }
        const double A_sep = 1.2 * out.area[i_min];
        std::size_t i_sep = i_min;
        for (std::size_t i = i_min; i < x.size(); ++i)
            if (std::abs(out.area[i] - A_sep) < std::abs(out.area[i_sep] - A_sep)) i_sep = i;
        const double dp = p_sub_ - p_sup_;
        out.q = (dp > 0 ? 1.0 : dp < 0 ? -1.0 : 0.0) * std::sqrt(2 * std::abs(dp) / rho_) * A_sep;
        for (std::size_t i = 0; i < x.size(); ++i) out.p[i] = p_sub_ - 0.5 * rho_ * out.q * out.q / (out.area[i] * out.area[i]);
        out.i_min = static_cast<int>(i_min);
        out.i_sep = static_cast<int>(i_sep);
        return vfsim::Status::ok;
    }

private:
    double p_sub_, p_sup_, rho_, y_mid_ = 0, floor_ = 0;
};

void register_all(vfsim::Registry& r) {
    vfsim::ParamList p;
    p.real("p_sub", "Pa", "subglottal pressure p_sub").non_negative();
    p.real("p_sup", "Pa", "supraglottal pressure p_sup").fallback(0.0);
    p.real("rho_air", "kg/m^3", "air density ρ").fallback(1.2).positive();
    r.add<vfsim::Flow>(
        "broken_flow_no_separation", "Bernoulli flow whose pressure ignores separation (deliberately broken)", p,
        [](const vfsim::ParamValues& v) {
            return std::make_unique<NoSeparation>(v.real("p_sub"), v.real("p_sup"), v.real("rho_air"));
        },
        {{"p_sub", 300.0}});
}

}  // namespace

VFSIM_PLUGIN("broken_flow_no_separation", "0.0.1", register_all)
