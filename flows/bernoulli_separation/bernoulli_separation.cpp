// Quasi-steady Bernoulli flow with separation at r_sep·A_min; the physics is written out in
// bernoulli_separation.hpp:  A_i = max(2(Y_mid − y_i), A_lb),  A_sep = r_sep A_min,
// q = sign(Δp) sqrt(2|Δp|/ρ) A_sep,  p_i = p_sub − ½ρq²/A_i² (i < i_sep), p_sup (i ≥ i_sep).
#include "bernoulli_separation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

#include <new>

namespace vfsim::laws {

double flow_rate(double p_sub, double p_sup, double rho_air, double A_sep) {
    const double dp = p_sub - p_sup;
    const double sign = dp > 0 ? 1.0 : (dp < 0 ? -1.0 : 0.0);
    return sign * std::sqrt(2.0 * std::abs(dp) / rho_air) * A_sep;
}

std::size_t area_ratio_separation(const std::vector<double>& area, std::size_t i_min, double A_sep) {
    std::size_t i_sep = i_min;
    for (std::size_t i = i_min + 1; i < area.size(); ++i)
        if (std::abs(area[i] - A_sep) < std::abs(area[i_sep] - A_sep)) i_sep = i;
    return i_sep;
}

BernoulliSeparation::BernoulliSeparation(const BernoulliSeparationParameters& p)
    : BernoulliFlow(p.channel, p.p_sup_from, "bernoulli_separation", p.p_sup_impedance_from), par_(p) {
    std::ostringstream why;
    require_finite(why, "p_sub", p.p_sub, "Pa");
    require_finite(why, "p_sup", p.p_sup, "Pa");
    require_separation_ratio(why, p.r_sep);
    require_positive(why, "rho_air", p.rho_air, "kg/m^3");
    if (!why.str().empty()) throw Error("bernoulli_separation: " + why.str());
    set_constant_p_sup(p.p_sup);
    set_subglottal_pressure(p.p_sub);
}

Status BernoulliSeparation::solve(const std::vector<Vec3>& x, double p_sup, FlowSolution& out) const noexcept {
    if (!ready()) return Status::failed;
    std::size_t i_min = 0;
    if (const Status s = channel_.areas(x, out.area, i_min); s != Status::ok) return s;
    const std::size_t n = x.size();
    const double A_min = out.area[i_min];
    if (!(A_min > 0)) return Status::failed;  // only possible with A_lb ≤ 0: no division by 0
    if (!std::isfinite(p_sup)) return Status::inadmissible;
    try {
        out.p.resize(n);
    } catch (const std::bad_alloc&) {
        return Status::failed;
    }

    // separation: the first node at or after the minimum whose width is closest to A_sep
    const double A_sep = par_.r_sep * A_min;
    const std::size_t i_sep = area_ratio_separation(out.area, i_min, A_sep);

    const double q = flow_rate(par_.p_sub, p_sup, par_.rho_air, A_sep);
    const double dynamic = 0.5 * par_.rho_air * q * q;  // ½ρq² (Pa·m²)
    for (std::size_t i = 0; i < n; ++i)
        out.p[i] = i < i_sep ? par_.p_sub - dynamic / (out.area[i] * out.area[i]) : p_sup;

    out.q = q;
    out.dynamic = dynamic;
    out.i_jet = static_cast<int>(i_min);
    out.i_min = static_cast<int>(i_min);
    out.i_sep = static_cast<int>(i_sep);
    return Status::ok;
}

}  // namespace vfsim::laws
