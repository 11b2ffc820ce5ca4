// Conformance checks of a Coupling that loads a surface (a flow), on analytic converging–
// diverging channels built here.
//
// Channel: length L = 10 mm along x, n nodes at x_i = c + L ξ_i, ξ_i = i/(n − 1), below the
// symmetry plane Y_mid at y_i = Y_mid − A(ξ_i)/2 with the width (m)
//
//     A(ξ) = A_min + (A_in − A_min) ((ξ − ξ_c)/ξ_c)²              for ξ ≤ ξ_c
//     A(ξ) = A_min + (A_out − A_min) ((ξ − ξ_c)/(1 − ξ_c))²       for ξ > ξ_c
//
// with A_min = 0.2 mm, A_in = 4 mm, A_out = 3 mm, ξ_c = 0.55. The coupling is set up on a
// surface whose body reaches y = 4.7 mm; a flow with a channel publishes the constants
// y_mid_m and area_lower_bound_m (the M5 deck's 5 mm and 0.06 mm with the default half gap and
// contact offset), and the nodes are placed below that Y_mid. Named points on the surface
// (CouplingSurface::named_points): "separation-inf" at ξ = 0.45 (converging part), "minimum"
// at ξ_c and "separation-sup" at ξ = 0.70 (diverging part). The plugin's p_sub, p_sup and
// rho_air (when it declares them) give the pressure scale P = max(|p_sub|, |p_sup|,
// |p_sub − p_sup|) (Pa) of every pressure tolerance. The first signal the coupling publishes
// whose name begins with "flow_rate" is q.
#include <algorithm>
#include <cstring>
#include <random>

#include <vfsim/error.hpp>

#include "conform/checks.hpp"

namespace vfsim::conform {

namespace {

constexpr double channel_length = 1e-2, body_top = 4.7e-3;
constexpr double A_min = 2e-4, A_in = 4e-3, A_out = 3e-3, xi_c = 0.55;

/// Captures the scalars a coupling writes at setup.
struct SetupScalars final : Results {
    std::vector<std::pair<std::string, double>> values;
    void scalar(const std::string& key, double value) override { values.emplace_back(key, value); }
    void cell_field(const std::string&, const std::vector<double>&) override {}
    double get(const std::string& key) const {
        for (const auto& [k, x] : values)
            if (k == key) return x;
        return NAN;
    }
};

/// One evaluation's result in the terms of the checks below.
struct FlowResult {
    double q = NAN;
    std::vector<double> p, area;
    int i_sep = -1;
};

struct Channel {
    int n = 0;
    double shift = 0, narrow = 0;
};

CouplingSurface surface_of(int n, double y_mid_guess) {
    CouplingSurface s;
    s.group = "conformance-channel";
    s.dim = 2;
    for (int i = 0; i < n; ++i) {
        const double xi = double(i) / double(n - 1);
        s.nodes.push_back(i);
        s.reference.emplace_back(channel_length * xi, y_mid_guess - 0.5 * A_in, 0.0);
    }
    s.static_position = s.reference;
    s.body_max_reference = s.body_max_static = Vec3(channel_length, body_top, 0.0);
    s.dt = 1e-3;  // the Δt evaluate() steps with below (ABI 2.1: a duct's sections follow from it)
    const int m = (n - 1) / 20;
    s.named_points = {{"separation-inf", 9 * m}, {"minimum", 11 * m}, {"separation-sup", 14 * m}};
    return s;
}

/// Node positions of channel c below the symmetry plane y_mid (a narrowing beyond A_min
/// closes it).
std::vector<Vec3> positions(const Channel& c, double y_mid) {
    std::vector<Vec3> x;
    for (int i = 0; i < c.n; ++i) {
        const double xi = double(i) / double(c.n - 1);
        const double t = xi <= xi_c ? (xi - xi_c) / xi_c : (xi - xi_c) / (1 - xi_c);
        const double A = A_min + (xi <= xi_c ? A_in - A_min : A_out - A_min) * t * t - c.narrow;
        x.emplace_back(c.shift + channel_length * xi, y_mid - 0.5 * A, 0.0);
    }
    return x;
}

/// A set-up coupling and what evaluating it needs.
struct Instance {
    std::shared_ptr<Coupling> law;
    std::string error;  ///< set when setup() threw
    double y_mid = NAN, area_floor = NAN;
    int q_slot = -1;
    std::vector<double> inputs, signals;
};

Instance instance(const TypeEntry& e, const ParamValues& v, int n) {
    Instance it;
    it.law = make_instance<Coupling>(e, v);
    SetupScalars sc;
    try {
        it.law->setup(surface_of(n, body_top + 3e-4), sc);
    } catch (const std::exception& err) {
        it.error = err.what();
        return it;
    }
    it.y_mid = sc.get("y_mid_m");
    it.area_floor = sc.get("area_lower_bound_m");
    const SignalList sig = it.law->signals();
    for (size_t k = 0; k < sig.size(); ++k)
        if (it.q_slot < 0 && sig[k].name.rfind("flow_rate", 0) == 0) it.q_slot = static_cast<int>(k);
    it.inputs.assign(it.law->input_signals().size(), 1e-3);  // non-zero: a lag or a tract moves
    it.signals.assign(sig.size(), NAN);
    return it;
}

Status evaluate(Instance& it, const std::vector<Vec3>& x, FlowResult& r, int step = 1) {
    CouplingStep in;
    in.step = step, in.t = 1e-3 * step, in.dt = 1e-3, in.x = &x, in.inputs = it.inputs.data();
    CouplingOutput out;
    out.pressure.assign(x.size(), NAN);
    out.signals = it.signals.data();
    const Status st = it.law->evaluate(in, out);
    r.p = out.pressure;
    r.q = it.q_slot >= 0 ? it.signals[it.q_slot] : NAN;
    r.area.clear();
    for (const Vec3& xi : x) r.area.push_back(std::max(2.0 * (it.y_mid - xi.y()), it.area_floor));
    // The separation node: the first node from which on the pressure stays at its last value.
    r.i_sep = -1;
    if (!r.p.empty()) {
        int i = static_cast<int>(r.p.size()) - 1;
        while (i > 0 && r.p[i - 1] == r.p.back()) --i;
        r.i_sep = i;
    }
    return st;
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
    Instance it = instance(e, v, c.n);
    if (!it.error.empty()) {
        out.error = it.error;
        return out;
    }
    if (!std::isfinite(it.y_mid) || !std::isfinite(it.area_floor)) {
        out.error = "the coupling publishes no y_mid_m and area_lower_bound_m at setup (no channel)";
        return out;
    }
    out.status = evaluate(it, positions(c, it.y_mid), out.r);
    return out;
}

/// Outputs (signals, then pressures) of one evaluation at level `step` on channel c.
std::vector<double> outputs(Instance& it, const Channel& c, int step, Status& st) {
    FlowResult res;
    const double y_mid = std::isfinite(it.y_mid) ? it.y_mid : body_top + 3e-4;
    st = evaluate(it, positions(c, y_mid), res, step);
    std::vector<double> all = it.signals;
    all.insert(all.end(), res.p.begin(), res.p.end());
    return all;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                              [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; });
}

bool valid_index(int i, std::size_t n) { return i >= 0 && static_cast<std::size_t>(i) < n; }

/// The optional pressure derivative (vfsim::PressureDerivative, coupling.hpp) against central
/// differences of evaluate(): along random directions of all surface coordinates, on the open
/// channel and on a narrowed one, p(x + s·d) differenced over s ∈ [1e-12, 1e-9] m (far below
/// the channel's node-to-node width changes, ~1e-6 m, so the separation and minimum nodes stay
/// where they are). The floor of the relative error is P / A_min.
void check_pressure_derivative(const TypeEntry& e, const ParamValues& v, double P, TypeReport& r) {
    auto& out = r.checks;
    const std::string what = "pressure derivative dp/dx";
    const int n = 101;
    Instance it = instance(e, v, n);
    auto* d = dynamic_cast<PressureDerivative*>(it.law.get());
    if (!d) {
        out.push_back(
            not_applicable(what, "the coupling has no vfsim::PressureDerivative (the analyses difference it)"));
        return;
    }
    if (!it.error.empty() || !std::isfinite(it.y_mid)) {
        out.push_back(row(what, "setup() succeeds, publishes y_mid_m", "setup failed: " + it.error, false));
        return;
    }
    FdSummary fd;
    auto g = sample_generator();
    g.discard(12000);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::string defect;
    for (const Channel& c : {Channel{n}, Channel{n, 0.0, 1e-4}}) {
        const std::vector<Vec3> x = positions(c, it.y_mid);
        CouplingStep in;
        in.step = 1, in.t = 1e-3, in.dt = 1e-3, in.x = &x, in.inputs = it.inputs.data();
        std::vector<PressureSensitivity> entries;
        const Status st = d->pressure_derivative(in, entries);
        if (st != Status::ok) {
            defect = std::string("pressure_derivative() returned ") + status_name(st);
            break;
        }
        Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n, 3 * n);
        for (const PressureSensitivity& s : entries) {
            if (!valid_index(s.node, n) || !valid_index(s.wrt, n) || s.component < 0 || s.component > 2) {
                defect = "an entry (node " + std::to_string(s.node) + ", wrt " + std::to_string(s.wrt) +
                         ", component " + std::to_string(s.component) + ") lies outside the surface";
                break;
            }
            T(s.node, 3 * s.wrt + s.component) += s.value;
        }
        if (!defect.empty()) break;
        for (int k = 0; k < 4; ++k) {
            Eigen::VectorXd dir(3 * n);
            for (int i = 0; i < 3 * n; ++i) dir[i] = (i % 3 == 2) ? 0.0 : unit(g);       // a 2D channel: no z
            if (k == 0) dir = Eigen::VectorXd::Zero(3 * n), dir[3 * (n / 2) + 1] = 1.0;  // one node, in y
            const auto f = [&](double h) -> Eigen::VectorXd {
                std::vector<Vec3> xh = x;
                for (int i = 0; i < n; ++i) xh[i] += h * Vec3(dir[3 * i], dir[3 * i + 1], dir[3 * i + 2]);
                FlowResult res;
                if (evaluate(it, xh, res) != Status::ok) return Eigen::VectorXd::Constant(n, NAN);
                return Eigen::Map<const Eigen::VectorXd>(res.p.data(), n);
            };
            fd.add(central_study(f, T * dir, 1e-9, 1e-12), 1e-6 * P / A_min,
                   std::string(c.narrow > 0 ? "narrowed" : "open") + " channel, direction " + std::to_string(k));
        }
    }
    if (!defect.empty()) {
        out.push_back(row(what + " vs central differences", "Status::ok, entries on the surface", defect, false));
        return;
    }
    fd.rows(what, out);
}

}  // namespace

/// The state contract of every coupling (coupling.hpp): a trial leaves the committed state
/// alone, discard() forgets it, and save_state()/load_state() continue bitwise.
void check_coupling_state(const TypeEntry& e, const ParamValues& v, TypeReport& r) {
    auto& out = r.checks;
    const int n = 41;
    const Channel c1{n, 0.0, 0.0}, c2{n, 0.0, 5e-5}, c3{n, 0.0, 1e-4};
    Instance a = instance(e, v, n);
    if (!a.error.empty()) {
        out.push_back(row("state: set up on a channel surface", "setup() succeeds", "setup threw: " + a.error, false));
        return;
    }
    Status s1, s2, s3;
    const std::vector<double> first = outputs(a, c1, 1, s1);
    const std::vector<double> again = outputs(a, c1, 1, s2);
    a.law->discard();
    const std::vector<double> after_discard = outputs(a, c1, 1, s3);
    const bool ok_trial = s1 == Status::ok && s2 == Status::ok && s3 == Status::ok && same_bits(first, again) &&
                          same_bits(first, after_discard);
    out.push_back(row("state: a trial leaves the committed state alone",
                      "the same evaluation twice, and after "
                      "discard(), gives the same bits",
                      ok_trial ? "same bits" : "outputs differ or failed", ok_trial));

    a.law->commit();
    outputs(a, c2, 2, s1);
    a.law->commit();
    const std::string saved = a.law->save_state();
    Instance b = instance(e, v, n);
    std::string load_error;
    try {
        b.law->load_state(saved);
    } catch (const std::exception& err) {
        load_error = err.what();
    }
    const std::vector<double> next_a = outputs(a, c3, 3, s2);
    const std::vector<double> next_b = outputs(b, c3, 3, s3);
    const bool ok_ck = load_error.empty() && s2 == Status::ok && s3 == Status::ok && same_bits(next_a, next_b);
    out.push_back(row("state: save_state/load_state continue bitwise",
                      "a restored copy evaluates the next level "
                      "to the same bits",
                      !load_error.empty() ? "load_state threw: " + load_error
                      : ok_ck             ? "same bits (" + std::to_string(saved.size()) + " state bytes)"
                                          : std::string("outputs differ or failed"),
                      ok_ck));
}

void check_coupling(const TypeEntry& e, const ParamValues& v, TypeReport& r) {
    auto& out = r.checks;
    const int n0 = 101;
    if (!make_instance<Coupling>(e, v)->loads_surface()) {
        out.push_back(not_applicable("flow checks", "the coupling loads no surface"));
        check_coupling_state(e, v, r);
        return;
    }
    const Channel base{n0};
    const Run open = run(e, v, base);
    if (!open.error.empty() || !open.complete() || !open.finite()) {
        out.push_back(row("evaluates on a converging-diverging channel", "Status::ok, finite, n values",
                          !open.error.empty()         ? "setup threw: " + open.error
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
    const std::size_t n = static_cast<std::size_t>(n0);
    const int i_sep = open.r.i_sep;
    const std::size_t i_up = valid_index(i_sep, n) ? static_cast<std::size_t>(i_sep) : n;

    // --- Bernoulli invariant upstream of separation
    const std::string bern = "Bernoulli p + rho/2 (q/A)^2 = p_sub upstream";
    if (!have_bernoulli || !scaled) {
        out.push_back(not_applicable(bern, "needs declared 'p_sub' and 'rho_air' (and a pressure drop)"));
    } else {
        double worst = 0;
        for (std::size_t i = 0; i < i_up; ++i) {
            const double u = open.r.q / open.r.area[i];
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
            const double dp = open.r.p[i + 1] - open.r.p[i], dA = open.r.area[i + 1] - open.r.area[i];
            if (dp * dA < 0 && std::abs(dp) > 1e-12 * P) ++violations;
        }
        out.push_back(row("pressure monotone in A up to separation", "0 violations",
                          std::to_string(violations) + " violations", violations == 0));
    }

    // --- p = p_sup from the separation node on
    const std::string sup = "p = p_sup from separation on";
    if (!valid_index(i_sep, n)) {
        out.push_back(
            not_applicable(sup, "the flow reports no separation node (i_sep = " + std::to_string(i_sep) + ")"));
    } else if (!have_sup || !scaled) {
        out.push_back(not_applicable(sup, "needs a declared 'p_sup'"));
    } else {
        double worst = 0;
        for (std::size_t i = i_up; i < n; ++i) worst = std::max(worst, std::abs(open.r.p[i] - p_sup) / P);
        out.push_back(
            row(sup, "<= 1e-12 P", sci(worst) + " P (i_sep = " + std::to_string(i_sep) + ")", worst <= 1e-12));
    }

    // --- separation in the diverging channel, against the closed form of physics-spec §4:
    // a jet leaving the narrowest section cannot re-attach in a channel that widens 15-fold,
    // so the flow separates where the channel is as wide as its jet, A_jet = |q|/sqrt(2|Δp|/ρ)
    // (A_jet = r_sep A_min for bernoulli_separation, the width at the point or the minimum for
    // bernoulli_fixed_separation), and the pressure is Bernoulli with A_jet upstream,
    //     p_i = p_sub − Δp (A_jet/A_i)²  (i < i_sep),   p_i = p_sup  (i ≥ i_sep),
    // with i_sep where the pressure reaches p_sup, whatever separation point the flow reports.
    {
        const std::string where = "separation in the diverging channel (A_sep <= A_exit/2)";
        const std::string shape = "closed-form p: Bernoulli(A_jet) up to separation, p_sup after";
        const std::string width = "jet area = channel width at separation (+-1 node)";
        const double dp = have_bernoulli && have_sup ? p_sub - p_sup : NAN;
        if (!have_bernoulli || !have_sup || !scaled || !(std::abs(dp) > 0)) {
            for (const std::string& name : {where, shape, width})
                out.push_back(not_applicable(name, "needs declared 'p_sub', 'p_sup', 'rho_air' and p_sub != p_sup"));
        } else {
            const std::size_t i_min = static_cast<std::size_t>(
                std::min_element(open.r.area.begin(), open.r.area.end()) - open.r.area.begin());
            const double A_exit = open.r.area.back();
            const bool separates = valid_index(i_sep, n) && i_up >= i_min && i_up + 1 < n &&
                                   std::abs(open.r.p[i_up] - p_sup) <= 1e-12 * P && open.r.area[i_up] <= 0.5 * A_exit;
            char got[160];
            std::snprintf(got, sizeof got, "p = p_sup from node %d of %zu, A there = %.3g A_exit", i_sep, n,
                          valid_index(i_sep, n) ? open.r.area[i_up] / A_exit : NAN);
            out.push_back(row(where, "p reaches p_sup where A <= A_exit/2", got, separates));

            const double A_jet = std::abs(open.r.q) / std::sqrt(2 * std::abs(dp) / rho);
            double worst = 0;
            std::size_t worst_i = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const double ratio = A_jet / open.r.area[i];
                const double expected = i < i_up ? p_sub - dp * ratio * ratio : p_sup;
                const double e = std::abs(open.r.p[i] - expected) / P;
                if (!(e <= worst)) worst = e, worst_i = i;
            }
            const char* no_sep = separates ? "" : "; no separation inside the channel";
            std::snprintf(got, sizeof got, "%s P (worst at node %zu)%s", sci(worst).c_str(), worst_i, no_sep);
            out.push_back(row(shape, "<= 1e-10 P at every node", got, separates && worst <= 1e-10));

            bool brackets = false;
            if (separates) {
                const double lo = i_up > 0 ? std::min(open.r.area[i_up - 1], open.r.area[i_up]) : open.r.area[i_up];
                const double hi = open.r.area[std::min(i_up + 1, n - 1)];
                brackets = A_jet >= lo * (1 - 1e-12) && A_jet <= hi * (1 + 1e-12);
            }
            std::snprintf(got, sizeof got, "A_jet = %.4g m, A(i_sep) = %.4g m%s", A_jet,
                          valid_index(i_sep, n) ? open.r.area[i_up] : NAN, no_sep);
            out.push_back(row(width, "A(i_sep-1) <= A_jet <= A(i_sep+1)", got, brackets));
        }
    }

    // --- pressure continuity at separation: the jump vanishes under refinement
    const std::string cont = "pressure jump at separation -> 0 (refining)";
    if (!valid_index(i_sep, n) || i_sep == 0 || !scaled) {
        out.push_back(not_applicable(cont, "no separation node inside the chain or no pressure scale"));
    } else {
        std::vector<double> h, jump;
        bool ok = true;
        for (int nn : {101, 201, 401, 801, 1601}) {
            const Run rr = run(e, v, Channel{nn});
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
        const Run shifted = run(e, v, Channel{n0, 0.37 * channel_length});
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
        const Run closed = run(e, v, Channel{n0, 0.0, A_min + 2e-4});
        const bool ok = closed.complete() && closed.finite();
        out.push_back(row("closure (A < 0 over the minimum): finite", "Status::ok, finite q and p",
                          closed.status != Status::ok ? std::string(status_name(closed.status))
                          : ok                        ? "finite, q = " + sci(closed.r.q) + " m^2/s"
                                                      : std::string("NaN/inf"),
                          ok));
    }

    // --- NaN coordinates
    {
        Instance it = instance(e, v, n0);
        std::vector<Vec3> bad = positions(base, it.y_mid);
        bad[n / 2].y() = NAN;
        FlowResult res;
        const Status st = evaluate(it, bad, res);
        out.push_back(
            row("NaN coordinate -> Status::inadmissible", "inadmissible", status_name(st), st == Status::inadmissible));
    }

    if (scaled)
        check_pressure_derivative(e, v, P, r);
    else
        out.push_back(not_applicable("pressure derivative dp/dx", "no pressure scale"));

    check_coupling_state(e, v, r);
}

}  // namespace vfsim::conform
