// Conformance checks of a Flow, on analytic converging–diverging channels built here.
//
// Channel: length L = 10 mm along x, n nodes at x_i = c + L ξ_i, ξ_i = i/(n − 1), below the
// symmetry plane Y_mid = 5 mm at y_i = Y_mid − A(ξ_i)/2 with the width (m)
//
//     A(ξ) = A_min + (A_in − A_min) ((ξ − ξ_c)/ξ_c)²              for ξ ≤ ξ_c
//     A(ξ) = A_min + (A_out − A_min) ((ξ − ξ_c)/(1 − ξ_c))²       for ξ > ξ_c
//
// with A_min = 0.2 mm, A_in = 4 mm, A_out = 3 mm, ξ_c = 0.55 and the area floor A_lb = 0.06 mm
// (the M5 deck's). Named points on the chain (FlowGeometry::named_points): "separation-inf"
// at ξ = 0.45 (converging part), "minimum" at ξ_c and "separation-sup" at ξ = 0.70 (diverging
// part). The plugin's p_sub, p_sup and rho_air (when it declares them) give the pressure
// scale P = max(|p_sub|, |p_sup|, |p_sub − p_sup|) (Pa) of every pressure tolerance.
#include <algorithm>

#include <vfsim/error.hpp>

#include "conform/checks.hpp"

namespace vfsim::conform {

namespace {

constexpr double channel_length = 1e-2, y_mid = 5e-3, area_floor = 6e-5;
constexpr double A_min = 2e-4, A_in = 4e-3, A_out = 3e-3, xi_c = 0.55;

struct Channel {
    std::vector<Vec2> x;
    FlowGeometry g;
    std::vector<double> area;  ///< max(2(Y_mid − y_i), A_lb), as a flow computes it
};

/// The channel with n nodes (n − 1 a multiple of 20), shifted by `shift` along x and narrowed by
/// `narrow` (m) everywhere (a narrowing beyond A_min closes it: y above Y_mid − A_lb/2).
Channel channel(int n, double shift = 0.0, double narrow = 0.0) {
    Channel c;
    for (int i = 0; i < n; ++i) {
        const double xi = double(i) / double(n - 1);
        const double t = xi <= xi_c ? (xi - xi_c) / xi_c : (xi - xi_c) / (1 - xi_c);
        const double A = A_min + (xi <= xi_c ? A_in - A_min : A_out - A_min) * t * t - narrow;
        c.x.emplace_back(shift + channel_length * xi, y_mid - 0.5 * A);
        c.area.push_back(std::max(2.0 * (y_mid - c.x.back().y()), area_floor));
    }
    c.g.reference = c.x;
    c.g.y_mid = y_mid;
    c.g.area_floor = area_floor;
    const int m = (n - 1) / 20;
    c.g.named_points = {{"separation-inf", 9 * m}, {"minimum", 11 * m}, {"separation-sup", 14 * m}};
    return c;
}

struct Run {
    Status status = Status::failed;
    FlowResult r;
    std::string error;  ///< set when setup() threw
    bool complete() const { return status == Status::ok && r.p.size() == r.area.size() && !r.p.empty(); }
    bool finite() const {
        if (!std::isfinite(r.q)) return false;
        for (double p : r.p)
            if (!std::isfinite(p)) return false;
        return true;
    }
};

Run run(const TypeEntry& e, const ParamValues& v, const Channel& c) {
    Run out;
    const auto flow = make_instance<Flow>(e, v);
    try {
        flow->setup(c.g);
    } catch (const std::exception& err) {
        out.error = err.what();
        return out;
    }
    out.status = flow->evaluate(c.x, out.r);
    if (out.status == Status::ok && out.r.p.size() != c.x.size()) out.status = Status::failed;
    return out;
}

bool valid_index(int i, std::size_t n) { return i >= 0 && static_cast<std::size_t>(i) < n; }

}  // namespace

void check_flow(const TypeEntry& e, const ParamValues& v, TypeReport& r) {
    auto& out = r.checks;
    const int n0 = 101;
    const Channel base = channel(n0);
    const Run open = run(e, v, base);
    if (!open.error.empty() || !open.complete() || !open.finite()) {
        out.push_back(row("evaluates on a converging-diverging channel", "Status::ok, finite, n values",
                          !open.error.empty() ? "setup threw: " + open.error
                          : open.status != Status::ok ? std::string(status_name(open.status))
                                                      : std::string("incomplete or non-finite result"),
                          false));
        return;
    }
    out.push_back(row("evaluates on a converging-diverging channel", "Status::ok, finite, n values",
                      "ok (" + std::to_string(n0) + " nodes)", true));

    const double p_sub = declared_real(e, v, "p_sub"), p_sup = declared_real(e, v, "p_sup"),
                 rho = declared_real(e, v, "rho_air");
    const bool have_bernoulli = std::isfinite(p_sub) && std::isfinite(rho);
    const bool have_sup = std::isfinite(p_sup);
    const double P = std::max({std::abs(have_bernoulli ? p_sub : 0.0), std::abs(have_sup ? p_sup : 0.0),
                               std::abs((have_bernoulli ? p_sub : 0.0) - (have_sup ? p_sup : 0.0))});
    const bool scaled = P > 0;
    if (scaled) r.scale = "P = " + sci(P) + " Pa (p_sub, p_sup), channel A_min = 0.2 mm, L = 10 mm";
    const std::size_t n = base.x.size();
    const int i_sep = open.r.i_sep;
    const std::size_t i_up = valid_index(i_sep, n) ? static_cast<std::size_t>(i_sep) : n;

    // --- Bernoulli invariant upstream of separation
    const std::string bern = "Bernoulli p + rho/2 (q/A)^2 = p_sub upstream";
    if (!have_bernoulli || !scaled) {
        out.push_back(not_applicable(bern, "needs declared 'p_sub' and 'rho_air' (and a pressure drop)"));
    } else {
        double worst = 0;
        for (std::size_t i = 0; i < i_up; ++i) {
            const double u = open.r.q / base.area[i];
            worst = std::max(worst, std::abs(open.r.p[i] + 0.5 * rho * u * u - p_sub) / P);
        }
        out.push_back(row(bern, "<= 1e-10 P", sci(worst) + " P (" + std::to_string(i_up) + " nodes)", worst <= 1e-10));
    }

    // --- monotone pressure up to separation: p rises and falls with the width
    if (!scaled) {
        out.push_back(not_applicable("pressure monotone in A up to separation", "no pressure scale"));
    } else {
        int violations = 0;
        for (std::size_t i = 0; i + 1 < i_up; ++i) {
            const double dp = open.r.p[i + 1] - open.r.p[i], dA = base.area[i + 1] - base.area[i];
            if (dp * dA < 0 && std::abs(dp) > 1e-12 * P) ++violations;
        }
        out.push_back(row("pressure monotone in A up to separation", "0 violations",
                          std::to_string(violations) + " violations", violations == 0));
    }

    // --- p = p_sup from the separation node on
    const std::string sup = "p = p_sup from separation on";
    if (!valid_index(i_sep, n)) {
        out.push_back(not_applicable(sup, "the flow reports no separation node (i_sep = " + std::to_string(i_sep) + ")"));
    } else if (!have_sup || !scaled) {
        out.push_back(not_applicable(sup, "needs a declared 'p_sup'"));
    } else {
        double worst = 0;
        for (std::size_t i = i_up; i < n; ++i) worst = std::max(worst, std::abs(open.r.p[i] - p_sup) / P);
        out.push_back(row(sup, "<= 1e-12 P", sci(worst) + " P (i_sep = " + std::to_string(i_sep) + ")", worst <= 1e-12));
    }

    // --- pressure continuity at separation: the jump vanishes under refinement
    const std::string cont = "pressure jump at separation -> 0 (refining)";
    if (!valid_index(i_sep, n) || i_sep == 0 || !scaled) {
        out.push_back(not_applicable(cont, "no separation node inside the chain or no pressure scale"));
    } else {
        std::vector<double> h, jump;
        bool ok = true;
        for (int nn : {101, 201, 401, 801, 1601}) {
            const Run rr = run(e, v, channel(nn));
            const int is = rr.r.i_sep;
            if (!rr.complete() || !valid_index(is, rr.r.p.size()) || is == 0) {
                ok = false;
                break;
            }
            h.push_back(1.0 / (nn - 1));
            jump.push_back(std::abs(rr.r.p[is - 1] - rr.r.p[is]) / P);
        }
        if (!ok) {
            out.push_back(row(cont, "order >= 0.5", "evaluation failed on a refined channel", false));
        } else if (*std::max_element(jump.begin(), jump.end()) <= 1e-12) {
            out.push_back(row(cont, "order >= 0.5", "continuous (jump <= 1e-12 P)", true));
        } else {
            const double order = fitted_exponent(h, jump);
            char got[96];
            std::snprintf(got, sizeof got, "%.1e -> %.1e P, order %.2f", jump.front(), jump.back(), order);
            out.push_back(row(cont, "order >= 0.5 (5 meshes)", got, order >= 0.5));
        }
    }

    // --- invariance under a shift along the flow
    {
        const Run shifted = run(e, v, channel(n0, 0.37 * channel_length));
        double worst = INFINITY;
        if (shifted.complete()) {
            worst = std::abs(shifted.r.q - open.r.q) / std::max(std::abs(open.r.q), 1e-300);
            if (scaled)
                for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(shifted.r.p[i] - open.r.p[i]) / P);
        }
        out.push_back(row("invariant under a shift x + c", "rel. change <= 1e-12", sci(worst), worst <= 1e-12));
    }

    // --- no flow without a pressure drop
    const std::string still = "no flow without a pressure drop";
    if (!have_bernoulli || !have_sup || !scaled) {
        out.push_back(not_applicable(still, "needs declared 'p_sub', 'p_sup' and 'rho_air'"));
    } else {
        ParamValues same = v;
        same.set("p_sup", v.all().at("p_sub"));
        const Run rr = run(e, same, base);
        const double q_scale = std::sqrt(2 * P / rho) * A_in;
        double worst = INFINITY;
        if (rr.complete()) {
            worst = std::abs(rr.r.q) / q_scale;
            for (double p : rr.r.p) worst = std::max(worst, std::abs(p - p_sub) / P);
        }
        out.push_back(row(still, "|q|, |p - p_sub| <= 1e-12 (scaled)", sci(worst), worst <= 1e-12));
    }

    // --- closure: no NaN or inf when the channel closes (and overlaps)
    {
        const Run closed = run(e, v, channel(n0, 0.0, A_min + 2e-4));
        const bool ok = closed.complete() && closed.finite();
        out.push_back(row("closure (A < 0 over the minimum): finite", "Status::ok, finite q and p",
                          closed.status != Status::ok ? std::string(status_name(closed.status))
                          : ok                         ? "finite, q = " + sci(closed.r.q) + " m^2/s"
                                                       : std::string("NaN/inf"),
                          ok));
    }

    // --- NaN coordinates
    {
        Channel bad = base;
        bad.x[n / 2].y() = NAN;
        const auto flow = make_instance<Flow>(e, v);
        flow->setup(base.g);
        FlowResult res;
        const Status st = flow->evaluate(bad.x, res);
        out.push_back(row("NaN coordinate -> Status::inadmissible", "inadmissible", status_name(st), st == Status::inadmissible));
    }

    // --- reentrancy (one instance, concurrent evaluations)
    const auto flow = make_instance<Flow>(e, v);
    flow->setup(base.g);
    const Channel narrow = channel(n0, 0.0, 1e-4);
    out.push_back(reentrancy_row([&] {
        std::vector<double> all;
        for (const Channel* c : {&base, &narrow}) {
            FlowResult res;
            all.push_back(static_cast<double>(flow->evaluate(c->x, res)));
            all.push_back(res.q);
            all.insert(all.end(), res.p.begin(), res.p.end());
            all.push_back(res.i_sep);
        }
        return all;
    }));
}

}  // namespace vfsim::conform
