// Quasi-steady Bernoulli flow separating at a fixed named mesh point, or at the narrowest
// section upstream of it when the channel diverges before the point; the physics is written
// out in bernoulli_fixed_separation.hpp:  A_i = max(2(Y_mid − y_i), A_lb),
// i_eff = first argmin_{i ≤ i_sep} A_i if A_{i_eff} < A_{i_sep}, else i_sep,
// q = sign(Δp) sqrt(2|Δp|/ρ) A_{i_eff},  p_i = p_sub − ½ρq²/A_i² (i < i_eff), p_sup (i ≥ i_eff).
#include "bernoulli_fixed_separation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

#include <new>

namespace vfsim::laws {

BernoulliFixedSeparation::BernoulliFixedSeparation(const BernoulliFixedSeparationParameters& p)
    : BernoulliFlow(p.channel, p.p_sup_from, "bernoulli_fixed_separation", p.p_sup_impedance_from), par_(p) {
    std::ostringstream why;
    require_finite(why, "p_sub", p.p_sub, "Pa");
    require_finite(why, "p_sup", p.p_sup, "Pa");
    require_positive(why, "rho_air", p.rho_air, "kg/m^3");
    if (p.separation_point.empty()) why << "separation_point must name a point group of the mesh. ";
    if (!why.str().empty()) throw Error("bernoulli_fixed_separation: " + why.str());
    set_constant_p_sup(p.p_sup);
    set_subglottal_pressure(p.p_sub);
}

void BernoulliFixedSeparation::setup_separation(const CouplingSurface& s) {
    int index = -1;
    std::string names;
    for (const auto& [name, i] : s.named_points) {
        names += (names.empty() ? "" : ", ") + name;
        if (name == par_.separation_point) index = i;
    }
    if (index < 0)
        throw Error("bernoulli_fixed_separation: separation_point '" + par_.separation_point +
                    "' is not a named mesh point on the flow surface; named points on it: " +
                    (names.empty() ? "(none)" : names));
    if (static_cast<std::size_t>(index) >= s.nodes.size())
        throw Error("bernoulli_fixed_separation: separation point index " + std::to_string(index) +
                    " lies outside the surface of " + std::to_string(s.nodes.size()) + " nodes");
    i_sep_ = static_cast<std::size_t>(index);
}

Status BernoulliFixedSeparation::solve(const std::vector<Vec3>& x, double p_sup, FlowSolution& out) const noexcept {
    if (!ready()) return Status::failed;
    std::size_t i_min = 0;
    if (const Status s = channel_.areas(x, out.area, i_min); s != Status::ok) return s;
    const std::size_t n = x.size();
    if (!std::isfinite(p_sup)) return Status::inadmissible;
    try {
        out.p.resize(n);
    } catch (const std::bad_alloc&) {
        return Status::failed;
    }
    // Effective separation: the jet cannot re-expand after the narrowest section of a channel
    // that diverges before the named point, so it separates at the first minimum over i ≤ i_sep
    // when that is strictly narrower than the point, else at the point.
    std::size_t i_up = 0;  // first index of the minimum of A over i ≤ i_sep
    for (std::size_t i = 1; i <= i_sep_; ++i)
        if (out.area[i] < out.area[i_up]) i_up = i;
    const std::size_t i_eff = out.area[i_up] < out.area[i_sep_] ? i_up : i_sep_;
    const double A_sep = out.area[i_eff];
    if (!(A_sep > 0) || !(out.area[i_min] > 0)) return Status::failed;  // only with A_lb ≤ 0

    const double dp = par_.p_sub - p_sup;
    const double sign = dp > 0 ? 1.0 : (dp < 0 ? -1.0 : 0.0);
    const double q = sign * std::sqrt(2.0 * std::abs(dp) / par_.rho_air) * A_sep;
    const double dynamic = 0.5 * par_.rho_air * q * q;  // ½ρq² (Pa·m²)
    for (std::size_t i = 0; i < n; ++i)
        out.p[i] = i < i_eff ? par_.p_sub - dynamic / (out.area[i] * out.area[i]) : p_sup;

    out.q = q;
    out.dynamic = dynamic;
    out.i_jet = static_cast<int>(i_eff);
    out.i_min = static_cast<int>(i_min);
    out.i_sep = static_cast<int>(i_eff);
    return Status::ok;
}

}  // namespace vfsim::laws
