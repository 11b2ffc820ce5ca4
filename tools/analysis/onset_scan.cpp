#include "analysis/onset_scan.hpp"

#include <cmath>

#include <vfsim/error.hpp>

#include "analysis/coupled_linearisation.hpp"
#include "analysis/coupled_static.hpp"
#include "analysis/hopf_newton.hpp"

namespace vfsim::analysis {

StabilityPoint stability_at(Model& m, const Vector& u_static, Vector& u, const StabilitySettings& s) {
    StabilityPoint pt;
    const CoupledResult eq = solve_coupled_static_or_picard(m, u_static, u);
    pt.newton_iterations = static_cast<int>(eq.residuals.size()) - 1;
    if (!eq.converged) {
        pt.failure = "the flow-loaded equilibrium was not found: " + eq.failure;
        return pt;
    }
    u = eq.u;
    try {
        const CoupledLinearisation L = linearise_coupled(m, u);
        const StabilityResult r = solve_stability(L, s);
        if (!r.converged) {
            pt.failure = r.failure;
            return pt;
        }
        pt.growth_rate = r.growth_rate;
        pt.frequency_hz = r.frequency_hz;
        pt.ok = true;
    } catch (const Error& e) {
        pt.failure = e.what();
    }
    return pt;
}

OnsetResult find_onset(const ModelAtPressure& model_at, const Vector& u_static, const OnsetSettings& s) {
    OnsetResult res;
    Vector u = u_static;
    auto at = [&](double p, Vector& start) {
        StabilityPoint pt = stability_at(model_at(p), u_static, start, s.stability);
        pt.p_sub = p;
        return pt;
    };
    const int n = static_cast<int>(std::floor((s.p_max - s.p_min) / s.p_step + 1e-9)) + 1;
    Vector u_lo;
    for (int k = 0; k < n; ++k) {
        const double p = s.p_min + k * s.p_step;
        StabilityPoint pt = at(p, u);
        res.scan.push_back(pt);
        if (!pt.ok) {
            res.failure = "at p_sub = " + std::to_string(p) + " Pa: " + pt.failure;
            return res;
        }
        if (pt.growth_rate < 0) {
            u_lo = u;
            continue;
        }
        if (k == 0) {
            res.failure = "the equilibrium is already unstable at p_min = " + std::to_string(p) + " Pa";
            return res;
        }
        StabilityPoint lo = res.scan[k - 1], hi = pt;
        res.refined_by = "regula_falsi";
        if (s.refinement == OnsetRefinement::newton) {
            // Newton on the Hopf conditions from the secant root of the scan's bracket; its root
            // is accepted when the growth rate changes sign across p* ± tol/2.
            HopfSettings hs = s.hopf;
            hs.stability = s.stability;
            const double w0 = lo.growth_rate / (lo.growth_rate - hi.growth_rate);
            const HopfResult h =
                hopf_newton(model_at, u_static, u_lo, lo.p_sub + w0 * (hi.p_sub - lo.p_sub), lo.p_sub, hi.p_sub, hs);
            res.newton = h.iterates;
            std::string why = h.failure;
            if (h.converged) {
                const double a = h.p_onset - 0.5 * s.tolerance, b = h.p_onset + 0.5 * s.tolerance;
                Vector ua = h.u_onset, ub = h.u_onset;
                StabilityPoint pa = at(a, ua), pb = at(b, ub);
                res.refinement.push_back(pa);
                res.refinement.push_back(pb);
                if (pa.ok && pb.ok && pa.growth_rate < 0 && pb.growth_rate >= 0 && a > lo.p_sub && b < hi.p_sub) {
                    res.refined_by = "newton";
                    res.bracket_lo = a, res.bracket_hi = b;
                    res.p_onset = h.p_onset;
                    res.f_onset_hz = h.f_onset_hz;
                    res.u_onset = h.u_onset;
                    res.found = true;
                    return res;
                }
                why = "the growth rate does not change sign across the Newton root ± " +
                      std::to_string(0.5 * s.tolerance) + " Pa";
            }
            res.refined_by = "regula_falsi (Newton: " + why + ")";
        }
        // Bracket [lo, hi]: Illinois regula falsi on the growth rate.
        int side = 0;
        double g_lo = lo.growth_rate, g_hi = hi.growth_rate;
        while (hi.p_sub - lo.p_sub > s.tolerance && res.refinement.size() < 60) {
            double p_new = (lo.p_sub * g_hi - hi.p_sub * g_lo) / (g_hi - g_lo);
            if (!(p_new > lo.p_sub && p_new < hi.p_sub)) p_new = 0.5 * (lo.p_sub + hi.p_sub);
            Vector un = u_lo;
            StabilityPoint mid = at(p_new, un);
            res.refinement.push_back(mid);
            if (!mid.ok) {
                res.failure = "at p_sub = " + std::to_string(p_new) + " Pa: " + mid.failure;
                return res;
            }
            if (mid.growth_rate < 0) {
                lo = mid, g_lo = mid.growth_rate, u_lo = un;
                if (side == -1) g_hi *= 0.5;
                side = -1;
            } else {
                hi = mid, g_hi = mid.growth_rate;
                if (side == 1) g_lo *= 0.5;
                side = 1;
            }
            if (mid.growth_rate == 0) break;
        }
        res.bracket_lo = lo.p_sub, res.bracket_hi = hi.p_sub;
        // The root by linear interpolation in the final bracket, its frequency likewise.
        const double w = lo.growth_rate / (lo.growth_rate - hi.growth_rate);
        res.p_onset = lo.p_sub + w * (hi.p_sub - lo.p_sub);
        res.f_onset_hz = lo.frequency_hz + w * (hi.frequency_hz - lo.frequency_hz);
        res.u_onset = u_lo;
        res.found = true;
        return res;
    }
    res.failure = "the growth rate stays negative up to p_max = " + std::to_string(s.p_max) + " Pa";
    return res;
}

}  // namespace vfsim::analysis
