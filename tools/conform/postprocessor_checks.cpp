// Conformance checks of a Postprocessor, on a synthetic run built here.
//
// The run: a 2D plane-strain strip 6 mm × 2 mm of 6 × 2 squares, each cut into two
// triangles (24 cells, 21 nodes); the lower row is the region "body", the upper row the
// region the postprocessor names in a string parameter 'region' (else "cover"). The
// displacement is smooth and periodic at f = 125 Hz,
//
//     u(X, t) = e(t) a [ sin ωt · y + 0.3 cos ωt · x y / L ,  0.5 sin 2ωt · x + 0.2 cos ωt · y² / L ]
//
// with a = 0.05, L = 6 mm, ω = 2πf, sampled at dt = 2e-4 s for 200 steps (T = 0.04 s, five
// periods), and the envelope e(t) = 1 + ½ exp(−((t − 0.2T)/0.1T)²): a bump early in the run,
// so that it is not periodic and what a postprocessor accumulates before a restart point
// matters after it. F and ε̇ are the P1 cell values of u and u̇; the elastic stress is that of a
// Saint Venant–Kirchhoff law (E = 2.5 kPa, ν = 0.4), σ_el = J⁻¹ F S Fᵀ, the viscous one
// σ_v = 2η ε̇ with η = 0.5 Pa·s, ρ = 1000 kg/m³. Every signal the postprocessor asks for
// exists (slot k: 1e-4 e(t) (1.2 + sin(ωt + 0.7k) + 0.3 sin 2ωt), positive, in its SI unit);
// every contact block it names exists, on the 6 top facets, with nodal pressures
// 1 kPa · e(t) · max(0, −sin(ωt + 0.3 i)); the couplings' pressure power is that of a pressure
// 1 kPa · e(t) (1 + ½ sin(ωt + 0.3 i)) on the same facets.
//
// Checks: setup on the run; column names non-empty and unique; scalar keys and field names
// unique; the columns finite at every step, scalars finite or NaN (undefined), one value per
// cell per field; observe() writes nothing beyond its columns; determinism (two fresh
// instances on the same run give the same bits, also on two threads at once); restart
// equivalence (save_state() after step k, load_state() into a fresh instance, continue:
// the same bits for every later column and every result, for k before and inside the
// second half of the run).
#include <cstring>
#include <map>
#include <set>
#include <thread>

#include <vfsim/error.hpp>

#include "conform/checks.hpp"

namespace vfsim::conform {

namespace {

constexpr int nx = 6, ny = 2, n_steps = 200;
constexpr double width = 6e-3, height = 2e-3, step_dt = 2e-4, f_hz = 125.0, amplitude = 0.05;
constexpr double young = 2.5e3, poisson = 0.4, eta = 0.5, rho = 1000.0, p_contact = 1e3;

/// The synthetic model: nodes, cells, region names, top facets.
struct Strip {
    std::vector<Vec3> X;
    std::vector<CellNodes> cells;
    std::vector<std::string> region;
    std::vector<std::array<int, 3>> top;  ///< facet nodes a, b and the cell below
    std::string measured_region;
};

Strip make_strip(const std::string& region) {
    Strip s;
    s.measured_region = region;
    const double hx = width / nx, hy = height / ny;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) s.X.emplace_back(i * hx, j * hy, 0.0);
    const auto id = [](int i, int j) { return j * (nx + 1) + i; };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const std::string name = j == 0 ? "body" : region;
            CellNodes lower, upper;
            lower.n = upper.n = 3;
            const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            lower.node[0] = a, lower.node[1] = b, lower.node[2] = c;
            upper.node[0] = a, upper.node[1] = c, upper.node[2] = d;
            s.cells.push_back(lower);
            s.region.push_back(name);
            s.cells.push_back(upper);
            s.region.push_back(name);
            if (j == ny - 1) s.top.push_back({d, c, static_cast<int>(s.cells.size()) - 1});
        }
    return s;
}

/// Envelope of the motion: a bump early in the run (t = 0.2 T, width 0.1 T, T = the run's
/// end), so the run is not stationary: a running maximum or sum taken before a restart point
/// differs from one taken after it.
double envelope(double t) {
    const double T = n_steps * step_dt, z = (t - 0.2 * T) / (0.1 * T);
    return 1.0 + 0.5 * std::exp(-z * z);
}

double envelope_rate(double t) {
    const double T = n_steps * step_dt, z = (t - 0.2 * T) / (0.1 * T);
    return 0.5 * std::exp(-z * z) * (-2 * z / (0.1 * T));
}

/// The periodic part U(X, t) of u = envelope(t) U(X, t), and its time derivative.
Vec3 periodic_displacement(const Vec3& X, double t) {
    const double w = 2 * M_PI * f_hz, x = X.x(), y = X.y();
    return amplitude * Vec3(std::sin(w * t) * y + 0.3 * std::cos(w * t) * x * y / width,
                            0.5 * std::sin(2 * w * t) * x + 0.2 * std::cos(w * t) * y * y / width, 0.0);
}

Vec3 periodic_velocity(const Vec3& X, double t) {
    const double w = 2 * M_PI * f_hz, x = X.x(), y = X.y();
    return amplitude * w *
           Vec3(std::cos(w * t) * y - 0.3 * std::sin(w * t) * x * y / width,
                std::cos(2 * w * t) * x - 0.2 * std::sin(w * t) * y * y / width, 0.0);
}

Vec3 displacement_at(const Vec3& X, double t) { return envelope(t) * periodic_displacement(X, t); }

Vec3 velocity_at(const Vec3& X, double t) {
    return envelope_rate(t) * periodic_displacement(X, t) + envelope(t) * periodic_velocity(X, t);
}

/// The P1 gradient ∂f/∂X of a nodal field over a triangle (3×3, plane: zero z row/column).
Mat3 cell_gradient(const Strip& s, int c, const std::vector<Vec3>& f) {
    const CellNodes& n = s.cells[static_cast<std::size_t>(c)];
    const Vec3 &X0 = s.X[n.node[0]], &X1 = s.X[n.node[1]], &X2 = s.X[n.node[2]];
    Eigen::Matrix2d D;
    D << X1.x() - X0.x(), X2.x() - X0.x(), X1.y() - X0.y(), X2.y() - X0.y();
    Eigen::Matrix2d V;
    const Vec3 d1 = f[n.node[1]] - f[n.node[0]], d2 = f[n.node[2]] - f[n.node[0]];
    V << d1.x(), d2.x(), d1.y(), d2.y();
    Mat3 G = Mat3::Zero();
    G.topLeftCorner<2, 2>() = V * D.inverse();
    return G;
}

class SyntheticStep final : public StepView {
public:
    /// `bulk`: also hand out every cell's tensors at once (StepView bulk calls, ABI 2.4), the
    /// Voigt components of the per-cell values; otherwise null, as a view without a store.
    SyntheticStep(const Strip& s, int step, int signals, bool bulk) : s_(s), step_(step), signals_(signals) {
        const double t = time();
        for (const Vec3& X : s.X) {
            u_.push_back(displacement_at(X, t));
            v_.push_back(velocity_at(X, t));
        }
        if (!bulk) return;
        const std::size_t n = s.cells.size();
        el_.resize(6 * n), sv_.resize(6 * n), rate_.resize(6 * n);
        for (int c = 0; c < num_cells(); ++c) {
            to_voigt(elastic_cauchy_stress(c), &el_[6 * static_cast<std::size_t>(c)]);
            to_voigt(viscous_stress(c), &sv_[6 * static_cast<std::size_t>(c)]);
            to_voigt(strain_rate(c), &rate_[6 * static_cast<std::size_t>(c)]);
        }
    }
    int step() const override { return step_; }
    int total_steps() const override { return n_steps; }
    double time() const override { return step_ * step_dt; }
    double dt() const override { return step_dt; }
    int dim() const override { return 2; }
    int num_nodes() const override { return static_cast<int>(s_.X.size()); }
    int num_cells() const override { return static_cast<int>(s_.cells.size()); }
    Vec3 reference_position(int node) const override { return s_.X.at(static_cast<std::size_t>(node)); }
    Vec3 displacement(int node) const override { return u_.at(static_cast<std::size_t>(node)); }
    Vec3 velocity(int node) const override { return v_.at(static_cast<std::size_t>(node)); }
    CellNodes cell_nodes(int cell) const override { return s_.cells.at(static_cast<std::size_t>(cell)); }
    double cell_measure(int) const override { return 0.5 * (width / nx) * (height / ny); }
    const std::string& cell_region(int cell) const override { return s_.region.at(static_cast<std::size_t>(cell)); }
    Mat3 deformation_gradient(int cell) const override { return Mat3::Identity() + cell_gradient(s_, cell, u_); }
    Mat3 elastic_cauchy_stress(int cell) const override {
        const Mat3 F = deformation_gradient(cell);
        const Mat3 E = 0.5 * (F.transpose() * F - Mat3::Identity());
        const double lambda = young * poisson / ((1 + poisson) * (1 - 2 * poisson)), mu = young / (2 * (1 + poisson));
        const Mat3 S = lambda * E.trace() * Mat3::Identity() + 2 * mu * E;
        const Mat3 sigma = F * S * F.transpose() / F.determinant();
        return 0.5 * (sigma + sigma.transpose());  // symmetric to the bit, as a view's store is
    }
    Mat3 viscous_stress(int cell) const override { return 2 * eta * strain_rate(cell); }
    Mat3 strain_rate(int cell) const override {
        const Mat3 L = cell_gradient(s_, cell, v_);
        return 0.5 * (L + L.transpose());
    }
    double density(int) const override { return rho; }
    double signal(int slot) const override {
        if (slot < 0 || slot >= signals_) return NAN;
        const double w = 2 * M_PI * f_hz, t = time();
        return 1e-4 * envelope(t) * (1.2 + std::sin(w * t + 0.7 * slot) + 0.3 * std::sin(2 * w * t));
    }
    int num_contact_facets(int contact) const override { return contact >= 0 ? static_cast<int>(s_.top.size()) : 0; }
    ContactFacet contact_facet(int, int i) const override {
        const auto& f = s_.top.at(static_cast<std::size_t>(i));
        ContactFacet c;
        c.a = f[0], c.b = f[1], c.cell = f[2];
        c.length = width / nx;
        const double w = 2 * M_PI * f_hz, t = time();
        c.pressure_a = p_contact * envelope(t) * std::max(0.0, -std::sin(w * t + 0.3 * i));
        c.pressure_b = p_contact * envelope(t) * std::max(0.0, -std::sin(w * t + 0.3 * (i + 1)));
        return c;
    }
    /// A flow-like pressure 1 kPa · e(t) (1 + ½ sin(ωt + 0.3 i)) at the top nodes i, P1 on the
    /// current top facets, its power −∫ p n·u̇ ds (n the outward normal, +y in the reference).
    double pressure_power() const override {
        const double w = 2 * M_PI * f_hz, t = time();
        const auto p = [&](int i) { return p_contact * envelope(t) * (1 + 0.5 * std::sin(w * t + 0.3 * i)); };
        double power = 0;
        for (std::size_t i = 0; i < s_.top.size(); ++i) {
            const int a = s_.top[i][0], b = s_.top[i][1];
            const Vec3 d = (s_.X[b] + u_[b]) - (s_.X[a] + u_[a]);
            const Vec3 ell(-d.y(), d.x(), 0.0);  // outward normal times the current length
            const double pa = p(static_cast<int>(i)), pb = p(static_cast<int>(i) + 1);
            power -= (2 * pa + pb) / 6.0 * ell.dot(v_[a]) + (pa + 2 * pb) / 6.0 * ell.dot(v_[b]);
        }
        return power;
    }

    const double* elastic_cauchy_stresses() const override { return el_.empty() ? nullptr : el_.data(); }
    const double* viscous_stresses() const override { return sv_.empty() ? nullptr : sv_.data(); }
    const double* strain_rates() const override { return rate_.empty() ? nullptr : rate_.data(); }

private:
    const Strip& s_;
    int step_, signals_;
    std::vector<Vec3> u_, v_;
    std::vector<double> el_, sv_, rate_;  ///< bulk store (6 per cell), empty without
};

/// Every signal and contact block asked for exists; the names are remembered.
class SyntheticSetup final : public RunSetup {
public:
    int signal(const std::string& name) const override {
        for (std::size_t k = 0; k < signals.size(); ++k)
            if (signals[k] == name) return static_cast<int>(k);
        signals.push_back(name);
        return static_cast<int>(signals.size()) - 1;
    }
    int contact(const std::string& name) const override {
        for (std::size_t k = 0; k < contacts.size(); ++k)
            if (contacts[k] == name) return static_cast<int>(k);
        contacts.push_back(name);
        return static_cast<int>(contacts.size()) - 1;
    }
    mutable std::vector<std::string> signals, contacts;
};

/// What finish() reports, in call order.
struct Captured final : Results {
    std::vector<std::pair<std::string, double>> scalars;
    std::vector<std::pair<std::string, std::vector<double>>> fields;
    void scalar(const std::string& key, double value) override { scalars.emplace_back(key, value); }
    void cell_field(const std::string& name, const std::vector<double>& values) override {
        fields.emplace_back(name, values);
    }
};

constexpr int guard_cells = 4;
constexpr std::uint64_t guard_bits = 0x7ff4c0ffee5eed01ULL;  // a NaN payload no law writes

double guard_value() {
    double g;
    std::memcpy(&g, &guard_bits, sizeof g);
    return g;
}

bool is_guard(double x) { return std::memcmp(&x, &guard_bits, sizeof x) == 0; }

/// One pass over steps [from, to] of a postprocessor (rows per step, finish at the end).
struct Pass {
    std::vector<std::vector<double>> rows;  ///< per observed step: columns
    int guard_overwritten = 0;              ///< steps where observe() wrote past its columns
    Captured results;
    std::string error;  ///< what observe()/finish() threw
};

void observe_steps(Postprocessor& p, const Strip& s, int signals, int from, int to, std::size_t ncols, Pass& out,
                   bool bulk = false) {
    std::vector<double> buffer(ncols + guard_cells);
    for (int k = from; k <= to; ++k) {
        const SyntheticStep view(s, k, signals, bulk);
        std::fill(buffer.begin(), buffer.end(), guard_value());
        p.observe(view, buffer.data());
        bool overwritten = false;
        for (std::size_t i = ncols; i < buffer.size(); ++i) overwritten = overwritten || !is_guard(buffer[i]);
        out.guard_overwritten += overwritten;
        out.rows.emplace_back(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(ncols));
    }
}

/// A fresh instance, set up on the run.
struct Fresh {
    std::shared_ptr<Postprocessor> p;
    SyntheticSetup setup;
    std::size_t ncols = 0;
    std::string error;
};

void make_fresh(const TypeEntry& e, const ParamValues& v, Fresh& f) {
    try {
        f.p = make_instance<Postprocessor>(e, v);
        f.p->setup(f.setup);
        f.ncols = f.p->columns().size();
    } catch (const std::exception& err) {
        f.error = err.what();
    }
}

/// Steps 0 … total_steps and finish() on a fresh instance; `bulk`: on views with the bulk store.
Pass full_run(const TypeEntry& e, const ParamValues& v, const Strip& s, bool bulk = false) {
    Pass out;
    Fresh f;
    make_fresh(e, v, f);
    if (!f.error.empty()) {
        out.error = "setup: " + f.error;
        return out;
    }
    try {
        observe_steps(*f.p, s, static_cast<int>(f.setup.signals.size()), 0, n_steps, f.ncols, out, bulk);
        f.p->finish(out.results);
    } catch (const std::exception& err) {
        out.error = err.what();
    }
    return out;
}

/// Steps 0 … k on one instance, save_state(), load_state() into a fresh one, steps k+1 … end
/// and finish() there. rows holds only the continued steps.
Pass restarted_run(const TypeEntry& e, const ParamValues& v, const Strip& s, int k, std::size_t& state_bytes) {
    Pass out, before;
    Fresh a, b;
    make_fresh(e, v, a);
    make_fresh(e, v, b);
    if (!a.error.empty() || !b.error.empty()) {
        out.error = "setup: " + a.error + b.error;
        return out;
    }
    try {
        observe_steps(*a.p, s, static_cast<int>(a.setup.signals.size()), 0, k, a.ncols, before);
        const std::string state = a.p->save_state();
        state_bytes = state.size();
        a.p.reset();  // the first process ends at the checkpoint
        b.p->load_state(state);
        observe_steps(*b.p, s, static_cast<int>(b.setup.signals.size()), k + 1, n_steps, b.ncols, out);
        b.p->finish(out.results);
    } catch (const std::exception& err) {
        out.error = err.what();
    }
    return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

/// "" when the passes agree bit for bit (rows from `first_row` of `a` on), else what differs.
std::string difference(const Pass& a, const Pass& b, std::size_t first_row, const std::vector<std::string>& cols) {
    if (a.rows.size() != first_row + b.rows.size()) return "a different number of steps";
    for (std::size_t k = 0; k < b.rows.size(); ++k)
        for (std::size_t c = 0; c < b.rows[k].size() && c < a.rows[first_row + k].size(); ++c)
            if (!same_bits(a.rows[first_row + k][c], b.rows[k][c])) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "column '%s' at step %zu: %.17g vs %.17g",
                              c < cols.size() ? cols[c].c_str() : "?", first_row + k, a.rows[first_row + k][c],
                              b.rows[k][c]);
                return buf;
            }
    if (a.results.scalars.size() != b.results.scalars.size()) return "a different number of scalars";
    for (std::size_t i = 0; i < a.results.scalars.size(); ++i) {
        const auto &x = a.results.scalars[i], &y = b.results.scalars[i];
        if (x.first != y.first || !same_bits(x.second, y.second)) {
            char buf[200];
            std::snprintf(buf, sizeof buf, "scalar '%s': %.17g vs '%s': %.17g", x.first.c_str(), x.second,
                          y.first.c_str(), y.second);
            return buf;
        }
    }
    if (a.results.fields.size() != b.results.fields.size()) return "a different number of cell fields";
    for (std::size_t i = 0; i < a.results.fields.size(); ++i)
        if (a.results.fields[i].first != b.results.fields[i].first ||
            !same_bits(a.results.fields[i].second, b.results.fields[i].second))
            return "cell field '" + a.results.fields[i].first + "'";
    return {};
}

std::string region_of(const TypeEntry& e, const ParamValues& v) {
    const ParamSpec* s = e.params.find("region");
    if (s && s->type == ParamType::string && v.has("region") && !v.string("region").empty()) return v.string("region");
    return "cover";
}

}  // namespace

void check_postprocessor(const TypeEntry& e, const ParamValues& v, TypeReport& r) {
    auto& out = r.checks;
    const Strip strip = make_strip(region_of(e, v));
    r.scale =
        "synthetic 2D run: 24 cells (regions body, " + strip.measured_region + "), 201 levels, dt = 2e-4 s, 125 Hz";

    Fresh probe;
    make_fresh(e, v, probe);
    if (!probe.error.empty()) {
        out.push_back(row("set up on a synthetic run", "setup() succeeds", "threw: " + probe.error, false));
        return;
    }
    const std::vector<std::string> cols = probe.p->columns();
    {
        std::set<std::string> seen;
        std::string bad;
        for (const std::string& c : cols)
            if (c.empty() || !seen.insert(c).second) bad += (bad.empty() ? "" : ", ") + ("'" + c + "'");
        out.push_back(row("column names non-empty and unique", "all",
                          bad.empty() ? std::to_string(cols.size()) + " columns" : "repeated or empty: " + bad,
                          bad.empty()));
    }

    const Pass a = full_run(e, v, strip);
    if (!a.error.empty()) {
        out.push_back(row("runs on a synthetic run", "observe(), finish() succeed", "threw: " + a.error, false));
        return;
    }
    out.push_back(row("runs on a synthetic run", "observe(), finish() succeed",
                      std::to_string(a.rows.size()) + " levels, " + std::to_string(a.results.scalars.size()) +
                          " scalars, " + std::to_string(a.results.fields.size()) + " fields",
                      true));
    {
        std::set<std::string> seen;
        std::string bad;
        for (const auto& [k, x] : a.results.scalars)
            if (k.empty() || !seen.insert(k).second) bad += (bad.empty() ? "" : ", ") + ("'" + k + "'");
        std::set<std::string> fields;
        for (const auto& [k, x] : a.results.fields)
            if (k.empty() || !fields.insert(k).second) bad += (bad.empty() ? "" : ", ") + ("field '" + k + "'");
        out.push_back(row("result keys unique (scalars, cell fields)", "all",
                          bad.empty() ? "ok" : "repeated or empty: " + bad, bad.empty()));
    }
    {
        int bad = 0;
        std::string first;
        for (std::size_t k = 0; k < a.rows.size(); ++k)
            for (std::size_t c = 0; c < a.rows[k].size(); ++c)
                if (!std::isfinite(a.rows[k][c])) {
                    if (!bad++)
                        first = "'" + cols[c] + "' at step " + std::to_string(k) +
                                (is_guard(a.rows[k][c]) ? " (not written)" : " = " + sci(a.rows[k][c]));
                }
        out.push_back(row("columns written and finite at every step", "all",
                          bad ? std::to_string(bad) + " values, first " + first
                              : std::to_string(a.rows.size() * cols.size()) + " values",
                          bad == 0));
    }
    {
        int inf = 0, undefined = 0;
        std::string bad;
        for (const auto& [k, x] : a.results.scalars) {
            undefined += std::isnan(x);
            if (std::isinf(x) && !inf++) bad = k;
        }
        std::size_t wrong_size = 0;
        for (const auto& [k, f] : a.results.fields) {
            if (f.size() != strip.cells.size() && !wrong_size++) bad += (bad.empty() ? "" : ", ") + ("field " + k);
            for (double x : f)
                if (std::isinf(x) && !inf++) bad += (bad.empty() ? "" : ", ") + ("field " + k);
        }
        const bool ok = inf == 0 && wrong_size == 0;
        out.push_back(row("results finite or NaN, fields one value per cell", "no inf, 24 values per field",
                          ok ? std::to_string(undefined) + " undefined (NaN) scalars"
                             : std::to_string(inf) + " inf, " + std::to_string(wrong_size) + " wrong sizes: " + bad,
                          ok));
    }
    out.push_back(row("observe() writes only its columns", "guard values after the row kept",
                      a.guard_overwritten ? "overwritten at " + std::to_string(a.guard_overwritten) + " steps" : "kept",
                      a.guard_overwritten == 0));

    // --- determinism: fresh instances, serial and on two threads at once
    {
        const Pass b = full_run(e, v, strip);
        std::string diff = b.error.empty() ? difference(a, b, 0, cols) : "threw: " + b.error;
        std::string where = "second run";
        if (diff.empty()) {
            Pass t1, t2;
            std::thread th([&] { t1 = full_run(e, v, strip); });
            t2 = full_run(e, v, strip);
            th.join();
            diff = difference(a, t1, 0, cols);
            if (diff.empty()) diff = difference(a, t2, 0, cols);
            where = "two runs on two threads";
        }
        out.push_back(row("deterministic (same run twice -> same bits)", "identical columns and results",
                          diff.empty() ? "same bits (serial and 2 threads)" : where + " differs: " + diff,
                          diff.empty()));
    }

    // --- the bulk calls of ABI 2.4: the kernel's view hands out every cell's tensors at once,
    // a view of one's own may not; both must give the same run (a wrong stride or Voigt order
    // in a postprocessor that reads the bulk arrays shows here)
    {
        const Pass b = full_run(e, v, strip, true);
        const std::string diff = b.error.empty() ? difference(a, b, 0, cols) : "threw: " + b.error;
        out.push_back(row("bulk tensors = per-cell calls (StepView ABI 2.4)",
                          "same bits with and without the view's bulk store",
                          diff.empty() ? "same bits" : "with the bulk store: " + diff, diff.empty()));
    }

    // --- restart equivalence: save after step k, continue in a fresh instance
    {
        std::string diff;
        std::size_t bytes = 0;
        for (int k : {n_steps / 3, n_steps / 2 + 7}) {
            const Pass c = restarted_run(e, v, strip, k, bytes);
            diff = c.error.empty() ? difference(a, c, static_cast<std::size_t>(k) + 1, cols) : "threw: " + c.error;
            if (!diff.empty()) {
                diff = "restart after step " + std::to_string(k) + ": " + diff;
                break;
            }
        }
        out.push_back(row("restart: save_state/load_state continue bitwise", "same bits after a restart at 66, 107",
                          diff.empty() ? "same bits (" + std::to_string(bytes) + " state bytes)" : diff, diff.empty()));
    }
}

}  // namespace vfsim::conform
