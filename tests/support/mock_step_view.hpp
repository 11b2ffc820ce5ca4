#pragma once
// A StepView that tests fill with synthetic per-step data, a Results that collects what a
// postprocessor reports, and a driver that plays a whole run (step 0 = the static state, then
// steps 1 … N) through a postprocessor, as kernel/src/run/simulation.cpp does.
//
// Units as in vfsim/postprocessor.hpp: SI (m, s, Pa, kg/m³); 2D quantities per unit depth.
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <vfsim/error.hpp>
#include <vfsim/postprocessor.hpp>

namespace vfsim::testing {

/// One cell of the mock: every quantity a StepView reports per cell, set directly.
struct MockCell {
    std::array<int, 3> nodes{0, 0, 0};  ///< a triangle of a 2D model
    double area = 0;                    ///< reference area A_c (m²)
    std::string region = "cover";
    Mat3 F = Mat3::Identity();     ///< deformation gradient (1)
    Mat3 sigma_el = Mat3::Zero();  ///< elastic Cauchy stress (Pa)
    Mat3 sigma_v = Mat3::Zero();   ///< viscous stress (Pa)
    Mat3 rate = Mat3::Zero();      ///< strain rate ε̇ (1/s)
    double density = 1000;         ///< ρ (kg/m³)
};

/// Public data in, StepView out. Tests change the members between observe() calls.
class MockStepView final : public StepView {
public:
    int step_ = 0;
    int total_ = 0;                    ///< total_steps(): N_t = total_ + 1 samples
    double t_ = 0;                     ///< s
    double dt_ = 1e-3;                 ///< s
    std::vector<Vec3> ref, disp, vel;  ///< per node (m, m, m/s); z = 0 (a 2D model)
    std::vector<MockCell> cells;
    int dimension = 2;  ///< what dim() reports (3: cells are tetrahedra, measures volumes)
    bool glottis = true;
    double width = 0;  ///< glottal width (m)
    double q = 0;      ///< flow rate (m²/s)
    std::vector<ContactFacet> facets;
    double power = 0;  ///< pressure_power(): the couplings' pressure power on the body (W/m)

    int step() const override { return step_; }
    int total_steps() const override { return total_; }
    double time() const override { return t_; }
    double dt() const override { return dt_; }
    int num_nodes() const override { return static_cast<int>(ref.size()); }
    int num_cells() const override { return static_cast<int>(cells.size()); }
    int dim() const override { return dimension; }
    Vec3 reference_position(int n) const override { return ref.at(n); }
    Vec3 displacement(int n) const override { return disp.empty() ? Vec3::Zero().eval() : disp.at(n); }
    Vec3 velocity(int n) const override { return vel.empty() ? Vec3::Zero().eval() : vel.at(n); }
    CellNodes cell_nodes(int c) const override {
        CellNodes cn;
        cn.n = 3;
        for (int k = 0; k < 3; ++k) cn.node[k] = cells.at(c).nodes[k];
        return cn;
    }
    double cell_measure(int c) const override { return cells.at(c).area; }
    const std::string& cell_region(int c) const override { return cells.at(c).region; }
    Mat3 deformation_gradient(int c) const override { return cells.at(c).F; }
    Mat3 elastic_cauchy_stress(int c) const override { return cells.at(c).sigma_el; }
    Mat3 viscous_stress(int c) const override { return cells.at(c).sigma_v; }
    Mat3 strain_rate(int c) const override { return cells.at(c).rate; }
    double density(int c) const override { return cells.at(c).density; }
    /// Slot 0: the glottal width (NaN without a glottis), slot 1: the flow rate (MockSetup).
    double signal(int slot) const override { return slot == 0 ? (glottis ? width : NAN) : q; }
    int num_contact_facets(int) const override { return static_cast<int>(facets.size()); }
    ContactFacet contact_facet(int, int i) const override { return facets.at(i); }
    double pressure_power() const override { return power; }

    /// true: the view also hands out every cell's tensors at once (StepView bulk calls, ABI
    /// 2.4), the Voigt components (xx, yy, zz, xy, yz, xz) of the cells' members as they stand;
    /// false (default): null, so a postprocessor takes the per-cell calls.
    bool bulk = false;
    const double* elastic_cauchy_stresses() const override { return voigt(&MockCell::sigma_el, el_); }
    const double* viscous_stresses() const override { return voigt(&MockCell::sigma_v, sv_); }
    const double* strain_rates() const override { return voigt(&MockCell::rate, rate_); }

private:
    const double* voigt(Mat3 MockCell::*member, std::vector<double>& out) const {
        if (!bulk) return nullptr;
        out.resize(6 * cells.size());
        for (size_t c = 0; c < cells.size(); ++c) to_voigt(cells[c].*member, &out[6 * c]);
        return out.data();
    }
    mutable std::vector<double> el_, sv_, rate_;
};

/// The run a mock view belongs to: it publishes glottal_width_m (slot 0) and flow_rate_m2_s
/// (slot 1) and has one contact block, "contact" (index 0), unless `glottis` is false.
class MockSetup final : public RunSetup {
public:
    bool glottis = true;
    int signal(const std::string& name) const override {
        if (glottis && name == "glottal_width_m") return 0;
        if (glottis && name == "flow_rate_m2_s") return 1;
        throw Error("the mock run reads the signal '" + name + "', which no plugin publishes; published signals: " +
                    (glottis ? "glottal_width_m, flow_rate_m2_s" : "(none)"));
    }
    int contact(const std::string& name) const override {
        if (glottis && name == "contact") return 0;
        throw Error("there is no contact block named '" + name + "'");
    }
};

/// Collects scalars and cell fields; a repeated key is a test failure (thrown).
class MockResults final : public Results {
public:
    std::map<std::string, double> scalars;
    std::map<std::string, std::vector<double>> fields;

    void scalar(const std::string& key, double value) override {
        if (!scalars.emplace(key, value).second) throw std::logic_error("scalar '" + key + "' reported twice");
    }
    void cell_field(const std::string& name, const std::vector<double>& values) override {
        if (!fields.emplace(name, values).second) throw std::logic_error("field '" + name + "' reported twice");
    }
    double at(const std::string& key) const {
        auto it = scalars.find(key);
        if (it == scalars.end()) throw std::logic_error("no scalar '" + key + "'");
        return it->second;
    }
};

/// Plays steps n = 0 … total_steps: sets step, time t_n = n·dt, calls fill(view, n) to set
/// the level's data, then observe(). Ends with finish() into the returned results.
inline MockResults play(Postprocessor& p, MockStepView& v, int total_steps, double dt,
                        const std::function<void(MockStepView&, int)>& fill) {
    v.total_ = total_steps;
    v.dt_ = dt;
    MockSetup setup;
    setup.glottis = v.glottis;
    p.setup(setup);
    std::vector<double> row(p.columns().size());
    for (int n = 0; n <= total_steps; ++n) {
        v.step_ = n;
        v.t_ = n * dt;
        fill(v, n);
        p.observe(v, row.data());
    }
    MockResults r;
    p.finish(r);
    return r;
}

/// Like play(), across a checkpoint: `first` observes steps 0 … restart_after, then a fresh
/// object from make() gets first's save_state() through load_state() and observes the rest
/// (steps restart_after+1 … total_steps), as `vfsim run --restart` does; it finishes.
template <class Make>
MockResults play_with_restart(const Make& make, MockStepView& v, int total_steps, double dt,
                              const std::function<void(MockStepView&, int)>& fill, int restart_after) {
    v.total_ = total_steps;
    v.dt_ = dt;
    auto first = make();
    auto second = make();
    MockSetup setup;
    setup.glottis = v.glottis;
    first->setup(setup);
    second->setup(setup);
    std::vector<double> row(first->columns().size());
    for (int n = 0; n <= total_steps; ++n) {
        if (n == restart_after + 1) second->load_state(first->save_state());
        Postprocessor& p = n <= restart_after ? *first : *second;
        v.step_ = n;
        v.t_ = n * dt;
        fill(v, n);
        p.observe(v, row.data());
    }
    MockResults r;
    (restart_after < total_steps ? *second : *first).finish(r);
    return r;
}

/// Bitwise equality of two result sets (NaN equals NaN), for restart tests.
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool identical(const MockResults& a, const MockResults& b) {
    if (a.scalars.size() != b.scalars.size() || a.fields.size() != b.fields.size()) return false;
    for (const auto& [k, v] : a.scalars)
        if (!b.scalars.count(k) || !same_bits(v, b.scalars.at(k))) return false;
    for (const auto& [k, v] : a.fields) {
        if (!b.fields.count(k) || b.fields.at(k).size() != v.size()) return false;
        for (size_t i = 0; i < v.size(); ++i)
            if (!same_bits(v[i], b.fields.at(k)[i])) return false;
    }
    return true;
}

/// Synthetic stresses of sample n with all six components set, different per cell, so that a
/// postprocessor reading the wrong Voigt slot or cell gives another answer (Pa): the view's
/// cells' σ_el and σ_v, for the bulk-store tests.
inline void full_stresses(MockStepView& s, int n) {
    auto sym = [](double xx, double yy, double zz, double xy, double yz, double xz) {
        Mat3 m;
        m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
        return m;
    };
    for (size_t k = 0; k < s.cells.size(); ++k) {
        const double c = static_cast<double>(k);
        s.cells[k].sigma_el = sym(100 * std::sin(0.3 * n + c), -40.0 * c, 17 * std::cos(0.1 * n), 9.0 * n, 5.0 * c - n,
                                  3.0 * std::sin(n));
        s.cells[k].sigma_v = sym(2.0 * n, -c, 0.5, 3 * std::sin(0.7 * n), 1.5, -2.0 * c);
    }
}

/// A view of n cells for the bulk-store tests: areas (c + 1)·10⁻⁶ m², all in the cover but the
/// last, in the body (a region the postprocessor must leave out).
inline MockStepView cover_and_body(int n) {
    MockStepView v;
    v.cells.resize(n);
    for (int c = 0; c < n; ++c) v.cells[c].area = (c + 1) * 1e-6;
    v.cells[n - 1].region = "body";
    return v;
}

/// play() on a fresh object from make() twice, on views without and with the bulk store
/// (StepView ABI 2.4); true when both give the same bits. `bulk_run` gets the second results.
template <class Make>
bool same_with_bulk_store(const Make& make, MockStepView v, int total_steps, double dt,
                          const std::function<void(MockStepView&, int)>& fill, MockResults& bulk_run) {
    auto a = make();
    v.bulk = false;
    const MockResults per_cell = play(*a, v, total_steps, dt, fill);
    auto b = make();
    v.bulk = true;
    bulk_run = play(*b, v, total_steps, dt, fill);
    return identical(per_cell, bulk_run);
}

/// Mean over the window W_A (n ≥ ⌊(total_steps + 1)/2⌋) of f(cell c) after fill(view, n): the
/// expected value of a per-cell field computed from the cells' own tensors.
inline double window_mean(MockStepView v, int total_steps, const std::function<void(MockStepView&, int)>& fill, int c,
                          const std::function<double(const MockCell&)>& f) {
    double sum = 0;
    int count = 0;
    for (int n = (total_steps + 1) / 2; n <= total_steps; ++n, ++count) {
        fill(v, n);
        sum += f(v.cells.at(c));
    }
    return sum / count;
}

}  // namespace vfsim::testing
