// Conformance checks of a Contact law p_c(δ) against a rigid plane (δ > 0: penetration).
//
// Scale: the reference penetration δ_ref = 10 µm (the M5 contact plane lies 30 µm inside the
// symmetry plane) and the law's own p_ref = p_c(δ_ref) (Pa), dp_ref = p_c′(δ_ref) (Pa/m).
// C² continuity at δ = 0: the one-sided values for δ < 0 are zero (checked exactly), so p,
// p′ and p″ must vanish as δ → 0⁺. They are sampled at δ_k = δ_ref·2^(−k), k = 6 … 20, p″ by
// the central difference of the law's p′ with step δ_k/2, and their exponents fitted on a
// log–log line: C² needs exponents > 2, > 1 and > 0; the check asks for a margin of 0.1
// (cubic penalty: 3, 2, 1; a kink p ∝ δ gives 1, 0 and fails).
#include "conform/checks.hpp"

namespace vfsim::conform {

void check_contact(const TypeEntry& e, const ParamValues& v, TypeReport& r) {
    const auto law = make_instance<Contact>(e, v);
    const Contact& m = *law;
    auto& out = r.checks;
    constexpr double d_ref = 1e-5;  // m
    const auto p_of = [&](double d) {
        double p = NAN, dp = NAN;
        m.pressure(d, p, dp);
        return std::make_pair(p, dp);
    };
    const auto [p_ref, dp_ref] = p_of(d_ref);
    if (!(p_ref > 0) || !(dp_ref > 0) || !std::isfinite(p_ref) || !std::isfinite(dp_ref)) {
        out.push_back(row("pressure at delta_ref = 10 um (scale)", "p > 0, dp/d(delta) > 0",
                          sci(p_ref) + ", " + sci(dp_ref), false));
        return;
    }
    r.scale = "delta_ref = 1e-5 m, p_ref = p(delta_ref) = " + sci(p_ref) + " Pa, dp_ref = " + sci(dp_ref) + " Pa/m";

    // --- zero for negative penetration and at contact
    {
        double worst = 0;
        for (double d : {0.0, -1e-300, -1e-12, -1e-9, -1e-7, -d_ref, -10 * d_ref, -1.0}) {
            const auto [p, dp] = p_of(d);
            worst = std::max({worst, std::isfinite(p) ? std::abs(p) / p_ref : INFINITY,
                              std::isfinite(dp) ? std::abs(dp) / dp_ref : INFINITY});
        }
        out.push_back(row("p = p' = 0 for penetration <= 0", "<= 1e-14 (p_ref, dp_ref)", sci(worst), worst <= 1e-14));
    }

    // --- C² continuity at 0: fitted exponents of p, p′, p″ as δ → 0⁺
    {
        std::vector<double> d, p, dp, ddp;
        for (int k = 6; k <= 20; ++k) {
            const double dk = d_ref * std::ldexp(1.0, -k);
            const auto [pk, dpk] = p_of(dk);
            d.push_back(dk);
            p.push_back(pk);
            dp.push_back(dpk);
            ddp.push_back((p_of(1.5 * dk).second - p_of(0.5 * dk).second) / dk);
        }
        const char* names[3] = {"C2 at 0: p -> 0 (fitted exponent)", "C2 at 0: p' -> 0 (fitted exponent)",
                                "C2 at 0: p'' -> 0 (fitted exponent)"};
        const double need[3] = {2.1, 1.1, 0.1};
        const std::vector<double>* ys[3] = {&p, &dp, &ddp};
        for (int j = 0; j < 3; ++j) {
            const double a = fitted_exponent(d, *ys[j]);
            char tol[32], got[32];
            std::snprintf(tol, sizeof tol, ">= %.1f", need[j]);
            if (std::isinf(a) && a > 0)
                std::snprintf(got, sizeof got, "identically 0");
            else
                std::snprintf(got, sizeof got, "%.2f", a);
            out.push_back(row(names[j], tol, got, a >= need[j]));
        }
    }

    // --- tangent consistency
    {
        FdSummary fd;
        for (double d : {0.25 * d_ref, d_ref, 4 * d_ref}) {
            const auto f = [&](double h) -> Eigen::VectorXd { return Eigen::VectorXd::Constant(1, p_of(d + h).first); };
            fd.add(central_study(f, Eigen::VectorXd::Constant(1, p_of(d).second), 1e-2 * d, 1e-6 * d), 1e-3 * dp_ref);
        }
        fd.rows("tangent dp/d(delta)", out);
    }

    // --- monotone and repulsive
    {
        int violations = 0;
        double prev = -INFINITY;
        for (int k = 0; k <= 220; ++k) {
            const double d = -d_ref + k * 0.05 * d_ref;  // −δ_ref … 10 δ_ref
            const auto [p, dp] = p_of(d);
            if (!(p >= prev - 1e-14 * p_ref) || !(dp >= -1e-14 * dp_ref) || !(p >= 0)) ++violations;
            prev = p;
        }
        out.push_back(row("monotone: p >= 0, p' >= 0, p non-decreasing", "0 violations (221 points)",
                          std::to_string(violations) + " violations", violations == 0));
    }

    out.push_back(reentrancy_row([&] {
        std::vector<double> all;
        for (int k = -20; k <= 60; ++k) {
            const auto [p, dp] = p_of(k * 0.1 * d_ref);
            all.push_back(p);
            all.push_back(dp);
        }
        return all;
    }));
}

}  // namespace vfsim::conform
