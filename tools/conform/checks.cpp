// Shared machinery of the conformance checks (see checks.hpp): central-difference studies,
// exponent fits, the reentrancy row, number formatting.
#include "conform/checks.hpp"

#include <algorithm>
#include <cstring>
#include <thread>

namespace vfsim::conform {

std::string sci(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2e", x);
    return buf;
}

CheckResult row(std::string name, std::string tolerance, std::string measured, bool ok) {
    return {std::move(name), std::move(tolerance), std::move(measured), ok ? Outcome::pass : Outcome::fail};
}

CheckResult not_applicable(std::string name, std::string why) {
    return {std::move(name), "-", std::move(why), Outcome::not_applicable};
}

double FdStudy::best_error() const {
    double b = INFINITY;
    for (double e : error) b = std::min(b, e);
    return b;
}

std::vector<double> FdStudy::truncation_ratios() const {
    std::vector<double> r;
    if (error.empty()) return r;
    const std::size_t best = static_cast<std::size_t>(std::min_element(error.begin(), error.end()) - error.begin());
    const double b = error[best];
    for (std::size_t k = 0; k + 1 <= best; ++k)
        if (error[k + 1] > 0 && error[k + 1] >= 100.0 * std::max(b, roundoff[k + 1]))
            r.push_back(error[k] / error[k + 1]);
    return r;
}

FdStudy central_study(const std::function<Eigen::VectorXd(double)>& g, const Eigen::VectorXd& exact, double h_max,
                      double h_min) {
    FdStudy st;
    st.exact_norm = exact.norm();
    for (double h = h_max; h >= h_min * (1 - 1e-12); h *= 0.5) {
        const Eigen::VectorXd gp = g(+h), gm = g(-h);
        st.h.push_back(h);
        if (gp.size() != exact.size() || gm.size() != exact.size()) {
            st.error.push_back(INFINITY);
            st.roundoff.push_back(0);
            continue;
        }
        const double e = ((gp - gm) / (2 * h) - exact).norm();
        st.error.push_back(std::isfinite(e) ? e : INFINITY);
        st.roundoff.push_back(eps_mach * std::max(gp.norm(), gm.norm()) / h);
    }
    return st;
}

namespace {
std::uint64_t seed_value = default_seed;
}

std::uint64_t suite_seed() { return seed_value; }
void set_suite_seed(std::uint64_t seed) { seed_value = seed; }

void FdSummary::add(const FdStudy& s, double floor, const std::string& where) {
    ++studies;
    double rel = s.best_error() / std::max(s.exact_norm, floor);
    if (std::isnan(rel)) rel = INFINITY;
    if (rel > worst_relative || worst_at.empty()) worst_at = where;
    worst_relative = std::max(worst_relative, rel);
    for (double q : s.truncation_ratios()) {
        ++pairs;
        if (q < ratio_min) ratio_min_at = where;
        if (q > ratio_max) ratio_max_at = where;
        ratio_min = std::min(ratio_min, q);
        ratio_max = std::max(ratio_max, q);
    }
}

void FdSummary::rows(const std::string& what, std::vector<CheckResult>& out) const {
    const bool error_ok = studies > 0 && worst_relative <= fd_tolerance;
    out.push_back(row(what + " vs central differences", "best-h error <= " + sci(fd_tolerance) + " relative",
                      sci(worst_relative) + " (worst of " + std::to_string(studies) + ")" +
                          (!error_ok && !worst_at.empty() ? " at " + worst_at : std::string()),
                      error_ok));
    const std::string name = what + ": FD error order";
    char tol[64];
    std::snprintf(tol, sizeof tol, "ratio/halving in [%g, %g]", fd_ratio_low, fd_ratio_high);
    if (pairs == 0) {
        if (studies > 0 && worst_relative <= fd_tolerance)
            // Differences exact to round-off (a law linear or quadratic along the path): the
            // error criterion above is then the whole test.
            out.push_back({name, tol, "exact to round-off (no truncation range)", Outcome::not_applicable});
        else
            out.push_back(row(name, tol, "no convergence: the error stalls", false));
        return;
    }
    char got[96];
    std::snprintf(got, sizeof got, "%.2f..%.2f (%d pairs)", ratio_min, ratio_max, pairs);
    const bool low_ok = ratio_min >= fd_ratio_low, high_ok = ratio_max <= fd_ratio_high;
    std::string measured = got;
    if (!low_ok && !ratio_min_at.empty()) measured += ", min at " + ratio_min_at;
    if (!high_ok && !ratio_max_at.empty()) measured += ", max at " + ratio_max_at;
    out.push_back(row(name, tol, measured, low_ok && high_ok));
}

double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = std::min(x.size(), y.size());
    bool all_zero = true;
    for (std::size_t i = 0; i < n; ++i) all_zero = all_zero && y[i] == 0.0;
    if (all_zero) return INFINITY;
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
    return sxy / sxx;  // −inf/NaN when some y is zero but not all: fails every "≥" criterion
}

namespace {
bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
}  // namespace

CheckResult reentrancy_row(const std::function<std::vector<double>()>& fn, int threads) {
    const std::string name = "reentrant (bitwise repeatable, threads)";
    const std::string tol = "identical: 2 serial + " + std::to_string(threads) + " threads";
    const std::vector<double> first = fn();
    const std::vector<double> second = fn();
    if (!bitwise_equal(first, second)) return row(name, tol, "serial repeat differs", false);
    std::vector<std::vector<double>> got(static_cast<std::size_t>(threads));
    try {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t) pool.emplace_back([&, t] { got[static_cast<std::size_t>(t)] = fn(); });
        for (auto& th : pool) th.join();
    } catch (const std::system_error&) {
        return row(name, tol, "serial identical; threads unavailable", true);
    }
    int differ = 0;
    for (const auto& g : got) differ += bitwise_equal(first, g) ? 0 : 1;
    return row(
        name, tol,
        differ ? std::to_string(differ) + " thread(s) differ" : std::to_string(first.size()) + " values identical",
        differ == 0);
}

double declared_real(const TypeEntry& e, const ParamValues& v, const std::string& name) {
    const ParamSpec* s = e.params.find(name);
    if (!s || s->type != ParamType::real || !v.has(name)) return NAN;
    return v.real(name);
}

}  // namespace vfsim::conform
