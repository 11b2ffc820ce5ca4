#pragma once
/// @file fd.hpp
/// Finite-difference studies of tangents for the laws' Catch2 tests (header-only, no Catch).
///
/// A law's tangent T at a state x, applied to a direction d, is compared with the central
/// difference of g(s) = f(x + s·d):
///
///     D_h = (g(+h) − g(−h)) / (2h),     D_h − T·d = (h²/6) g'''(0) + O(h⁴),
///
/// on a ladder of step sizes h_k = h_max·2^(−k), k = 0, 1, …, down to h_min (default
/// 1e-2 … 1e-6 times a scale of the state that the caller passes). For a smooth f the error is
/// second order — it falls 4× per halving of h — until round-off, ≈ ε_mach·|g|/h, takes over
/// and the error grows again. When g is a polynomial of degree ≤ 2 in s (a linear law, or a
/// quadratic Green strain in F), D_h is exact and every error is round-off.
///
/// The helpers only measure and return the error per h; the tests assert, with the criteria
/// below stated once here:
///   1. the best error is small relative to |T·d|: `best_relative_error() <= kTolerance`;
///      a central difference reaches ≈ ε_mach^(2/3) ≈ 4e-11 relative at its optimal h, so
///      1e-6 leaves five orders for badly scaled third derivatives, while a tangent with a
///      wrong term (a missing factor, a wrong sign, a dropped entry) is off by O(1);
///   2. second order: every "truncation-dominated" halving pair (see truncation_ratios())
///      has an error ratio within [kRatioLow, kRatioHigh] around the theoretical 4.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vfsim::fd {

inline constexpr double kTolerance = 1e-6;  ///< criterion 1 (relative)
inline constexpr double kRatioLow = 3.0;    ///< criterion 2: error ratio per halving ≈ 4
inline constexpr double kRatioHigh = 5.0;
/// A pair counts as truncation-dominated when its smaller-h error exceeds this many times
/// both the best error of the ladder and the round-off estimate ε_mach·|g|/h at that h.
inline constexpr double kAboveRoundoff = 100.0;

struct Step {
    double h = 0;         ///< step size (units of the direction's parameter s)
    double error = 0;     ///< |D_h − T·d| (Euclidean norm)
    double roundoff = 0;  ///< round-off estimate ε_mach·max(|g(+h)|, |g(−h)|)/h
};

struct Study {
    std::vector<Step> steps;  ///< h decreasing, halving each step
    double exact_norm = 0;    ///< |T·d|

    std::size_t best_index() const {
        std::size_t b = 0;
        for (std::size_t k = 1; k < steps.size(); ++k)
            if (steps[k].error < steps[b].error) b = k;
        return b;
    }
    double best_error() const { return steps.empty() ? INFINITY : steps[best_index()].error; }
    /// Best error relative to |T·d| (absolute when T·d = 0).
    double best_relative_error() const { return exact_norm > 0 ? best_error() / exact_norm : best_error(); }

    /// Ratios e_k / e_{k+1} of the halving pairs above round-off: pairs at h larger than the
    /// best h whose smaller-h error exceeds kAboveRoundoff × max(best error, round-off
    /// estimate). Second order gives ≈ 4 for each; an inconsistent tangent gives ≈ 1 (the
    /// error stalls at the tangent's own error). Empty when the difference is exact to
    /// round-off everywhere (a linear law), which the caller can tell apart with
    /// best_relative_error().
    std::vector<double> truncation_ratios() const {
        std::vector<double> r;
        const std::size_t b = best_index();
        const double best = best_error();
        for (std::size_t k = 0; k + 1 <= b && k + 1 < steps.size(); ++k) {
            const Step& s = steps[k + 1];
            if (s.error >= kAboveRoundoff * std::max(best, s.roundoff) && s.error > 0)
                r.push_back(steps[k].error / s.error);
        }
        return r;
    }
    /// True when every truncation-dominated ratio is within [kRatioLow, kRatioHigh].
    bool second_order() const {
        for (double q : truncation_ratios())
            if (!(q >= kRatioLow && q <= kRatioHigh)) return false;
        return true;
    }

    /// A readable table for Catch's INFO/CAPTURE.
    std::string table() const {
        std::string t = "       h          error    roundoff   ratio   (|T.d| = ";
        char buf[128];
        std::snprintf(buf, sizeof buf, "%.3e)\n", exact_norm);
        t += buf;
        for (std::size_t k = 0; k < steps.size(); ++k) {
            const double ratio = k ? steps[k - 1].error / steps[k].error : NAN;
            std::snprintf(buf, sizeof buf, "  %.3e  %.3e  %.3e  %6.3f\n", steps[k].h, steps[k].error, steps[k].roundoff,
                          ratio);
            t += buf;
        }
        return t;
    }
};

namespace detail {
inline Eigen::VectorXd as_vector(double x) { return Eigen::VectorXd::Constant(1, x); }
template <class Derived>
Eigen::VectorXd as_vector(const Eigen::MatrixBase<Derived>& x) {
    return Eigen::VectorXd(x.derived().reshaped());  // column-major order
}
}  // namespace detail

/// The h ladder h_max·2^(−k) ≥ h_min (both already scaled by the caller's state scale).
inline std::vector<double> step_ladder(double h_max, double h_min) {
    std::vector<double> h;
    for (double s = h_max; s >= h_min * (1 - 1e-12); s *= 0.5) h.push_back(s);
    return h;
}

/// Central-difference study of g(s) = f(x + s·d) against the analytic T·d.
/// `g` maps a double s to a double or an Eigen vector/matrix (compared entry by entry, so
/// T·d must be laid out in the same order); `scale` is the size of the state along d, so
/// the ladder runs from h_max_rel·scale down to h_min_rel·scale.
template <class G, class Exact>
Study central_difference(G&& g, const Exact& exact_directional_derivative, double scale, double h_max_rel = 1e-2,
                         double h_min_rel = 1e-6) {
    const Eigen::VectorXd exact = detail::as_vector(exact_directional_derivative);
    Study st;
    st.exact_norm = exact.norm();
    constexpr double eps = std::numeric_limits<double>::epsilon();
    for (double h : step_ladder(h_max_rel * scale, h_min_rel * scale)) {
        const Eigen::VectorXd gp = detail::as_vector(g(+h));
        const Eigen::VectorXd gm = detail::as_vector(g(-h));
        Step s;
        s.h = h;
        s.error = ((gp - gm) / (2 * h) - exact).norm();
        s.roundoff = eps * std::max(gp.norm(), gm.norm()) / h;
        st.steps.push_back(s);
    }
    return st;
}

/// Least-squares slope of log|y| against log x: the exponent α of y ≈ c·x^α.
inline double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = std::min(x.size(), y.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += std::log(x[i]);
        my += std::log(std::abs(y[i]));
    }
    mx /= double(n);
    my /= double(n);
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = std::log(x[i]) - mx;
        sxy += dx * (std::log(std::abs(y[i])) - my);
        sxx += dx * dx;
    }
    return sxy / sxx;
}

}  // namespace vfsim::fd
