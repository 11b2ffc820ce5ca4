// Quasi-steady Bernoulli flow separating at a smoothed minimum; the physics is written out in
// bernoulli_smooth_min.hpp: Ã = T(wA)/T(w), s̃ = T(ws)/T(w) with softmax weights w,
// q = sign(Δp) sqrt(2|Δp|/ρ) Ã, p_i = p_sup + φ_i ½ρq²(Ã⁻² − A_i⁻²), φ_i logistic in s_i − s̃.
#include "bernoulli_smooth_min.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <sstream>

#include <vfsim/error.hpp>

#include "../bernoulli_separation/bernoulli_separation.hpp"  // flow_rate

namespace vfsim::laws {

SmoothMinimum smooth_minimum(const std::vector<double>& A, const std::vector<double>& s, double zeta_min) {
    const std::size_t k = static_cast<std::size_t>(std::min_element(A.begin(), A.end()) - A.begin());
    const double A_min = A[k], s_min = s[k];
    // Trapezoid sums of w, w(A − min A), w(s − s_min), w_i = exp(−(A_i − min A)/ζ): the
    // softmax's normalisation cancels in the ratios, the shift keeps the largest weight at 1,
    // and writing Ã = min A + T(w(A − min A))/T(w) (likewise s̃) makes the hard limit exact
    // (one weight left: Ã = min A, s̃ = s_min to the bit, so p = p_sup there).
    double Tw = 0, TwA = 0, Tws = 0;
    double w0 = std::exp(-(A[0] - A_min) / zeta_min);
    for (std::size_t i = 0; i + 1 < A.size(); ++i) {
        const double w1 = std::exp(-(A[i + 1] - A_min) / zeta_min);
        const double h = 0.5 * (s[i + 1] - s[i]);
        Tw += h * (w0 + w1);
        TwA += h * (w0 * (A[i] - A_min) + w1 * (A[i + 1] - A_min));
        Tws += h * (w0 * (s[i] - s_min) + w1 * (s[i + 1] - s_min));
        w0 = w1;
    }
    return {A_min + TwA / Tw, s_min + Tws / Tw};
}

BernoulliSmoothMin::BernoulliSmoothMin(const BernoulliSmoothMinParameters& p)
    : BernoulliFlow(p.channel, p.p_sup_from, "bernoulli_smooth_min"), par_(p) {
    std::ostringstream why;
    require_finite(why, "p_sub", p.p_sub, "Pa");
    require_finite(why, "p_sup", p.p_sup, "Pa");
    require_positive(why, "rho_air", p.rho_air, "kg/m^3");
    require_positive(why, "zeta_min", p.zeta_min, "m");
    require_positive(why, "zeta_sep", p.zeta_sep, "m");
    if (!why.str().empty()) throw Error("bernoulli_smooth_min: " + why.str());
    set_constant_p_sup(p.p_sup);
}

void BernoulliSmoothMin::setup_separation(const CouplingSurface& s) {
    s_.assign(s.reference.size(), 0.0);
    for (std::size_t i = 1; i < s.reference.size(); ++i)
        s_[i] = s_[i - 1] + (s.reference[i] - s.reference[i - 1]).norm();
    if (s_.size() < 2 || !(s_.back() > 0))
        throw Error("bernoulli_smooth_min: the flow surface '" + s.group +
                    "' needs at least two distinct nodes (its arc length is the s grid)");
}

Status BernoulliSmoothMin::solve(const std::vector<Vec3>& x, double p_sup, FlowSolution& out) const noexcept {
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
    const SmoothMinimum m = smooth_minimum(out.area, s_, par_.zeta_min);
    if (!(m.area > 0) || !std::isfinite(m.area) || !std::isfinite(m.position)) return Status::failed;

    const double q = flow_rate(par_.p_sub, p_sup, par_.rho_air, m.area);
    const double dynamic = 0.5 * par_.rho_air * q * q;  // ½ρq² (Pa·m²)
    const double inv_jet2 = 1.0 / (m.area * m.area);
    std::size_t i_sep = 0;  // the node nearest to s̃ (first on ties): i_min in the hard limit
    for (std::size_t i = 0; i < n; ++i) {
        const double z = (s_[i] - m.position) / par_.zeta_sep;
        // φ = 1/(1 + e^z), written so that neither branch overflows
        const double phi = z > 0 ? std::exp(-z) / (1.0 + std::exp(-z)) : 1.0 / (1.0 + std::exp(z));
        out.p[i] = p_sup + phi * dynamic * (inv_jet2 - 1.0 / (out.area[i] * out.area[i]));
        if (std::abs(s_[i] - m.position) < std::abs(s_[i_sep] - m.position)) i_sep = i;
    }
    out.q = q;
    out.i_min = static_cast<int>(i_min);
    out.i_sep = static_cast<int>(i_sep);
    return Status::ok;
}

}  // namespace vfsim::laws
