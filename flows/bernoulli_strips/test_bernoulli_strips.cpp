// Tests of the 3D strip flow (physics-spec-3d-growth.md A6, A10; checks C5, C6 and the strip
// part of C4). The surface is a synthetic extrusion of a 2D channel: the same (x, y) chain on
// NZ + 1 planes, its nodes handed over in a scrambled order as the kernel's sorted node indices
// would be. Strips on a z-invariant geometry must reproduce the 2D flow exactly (the same
// arithmetic on the same numbers), so those comparisons are exact.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <vfsim/error.hpp>

#include "../bernoulli_separation/bernoulli_separation.hpp"
#include "../common/test_support.hpp"
#include "bernoulli_strips.hpp"

using vfsim::CouplingOutput;
using vfsim::CouplingStep;
using vfsim::CouplingSurface;
using vfsim::Status;
using vfsim::Vec3;
using namespace vfsim::laws;
using vfsim::laws::testing::NullResults;

namespace {

constexpr double p_sub = 400.0;  // Pa
constexpr double rho = 1.2;      // kg/m³
constexpr int NZ = 6;
constexpr double DZ = 0.015;  // m

/// A convergent-divergent 2D channel x_i, y_i (m): the fold's top y_max = 5e-3 at i = 7.
std::vector<Vec3> section() {
    std::vector<Vec3> s;
    for (int i = 0; i < 12; ++i) {
        const double x = 7.8e-3 * i / 11.0;
        const double y = 5e-3 - 1.5e-3 * std::pow((i - 7) / 7.0, 2);
        s.emplace_back(x, i == 0 || i == 11 ? 0.0 : y, 0.0);
    }
    s.front() = Vec3(0, 0, 0);
    return s;
}

struct Extruded {
    CouplingSurface surface;
    std::vector<int> plane, index;  // per surface entry: its plane and its position in the section
};

/// The section on NZ + 1 planes; the entries are shuffled.
Extruded extrude() {
    Extruded e;
    const std::vector<Vec3> sec = section();
    std::vector<std::pair<int, int>> entries;
    for (int j = 0; j <= NZ; ++j)
        for (int i = 0; i < static_cast<int>(sec.size()); ++i) entries.emplace_back(j, i);
    std::mt19937 rng(3);
    std::shuffle(entries.begin(), entries.end(), rng);
    CouplingSurface& s = e.surface;
    s.group = "pressure";
    s.dim = 3;
    for (size_t k = 0; k < entries.size(); ++k) {
        const auto [j, i] = entries[k];
        s.nodes.push_back(static_cast<int>(k));
        s.reference.push_back(sec[i] + Vec3(0, 0, DZ * j / NZ));
        e.plane.push_back(j), e.index.push_back(i);
    }
    s.static_position = s.reference;
    s.body_max_reference = s.body_max_static = Vec3(7.8e-3, 5e-3, DZ);
    return e;
}

BernoulliStripsParameters params() {
    BernoulliStripsParameters p;
    p.p_sub = p_sub;
    p.rho_air = rho;
    p.r_sep = 1.2;
    p.planes = NZ + 1;
    return p;
}

struct Run {
    std::vector<double> pressure, signals;
};

Run evaluate(BernoulliStrips& f, const std::vector<Vec3>& x) {
    Run r;
    r.pressure.assign(x.size(), NAN);
    r.signals.assign(f.signals().size(), NAN);
    CouplingStep in;
    in.step = 1;
    in.x = &x;
    CouplingOutput out;
    out.pressure = r.pressure;
    out.signals = r.signals.data();
    REQUIRE(f.evaluate(in, out) == Status::ok);
    r.pressure = out.pressure;
    return r;
}

}  // namespace

TEST_CASE("bernoulli_strips: one strip per plane in streamwise order, end planes included", "[bernoulli_strips]") {
    Extruded e = extrude();
    BernoulliStrips f(params());
    NullResults nr;
    f.setup(e.surface, nr);
    const StripLayout& L = f.layout();
    REQUIRE(L.strips.size() == NZ + 1);
    for (int j = 0; j <= NZ; ++j) {
        CHECK(L.z[j] == Approx(DZ * j / NZ).margin(1e-15));
        REQUIRE(L.strips[j].size() == 12);
        for (int i = 0; i < 12; ++i) {
            CHECK(e.plane[L.strips[j][i]] == j);
            CHECK(e.index[L.strips[j][i]] == i);  // greedy order from (0, 0, z_j) = the chain
        }
    }
    CHECK(trapezoid_mean({1, 2, 3}) == 2.0);
    CHECK(trapezoid_mean({2, 4, 4, 2}) == Approx((1 + 4 + 4 + 1) / 3.0));
}

TEST_CASE("bernoulli_strips: a z-invariant geometry gives the 2D flow on every strip (C4, flow part)",
          "[bernoulli_strips]") {
    Extruded e = extrude();
    BernoulliStrips f(params());
    NullResults nr;
    f.setup(e.surface, nr);
    // Move the interior of every plane the same way (a z-invariant current geometry).
    std::vector<Vec3> x = e.surface.reference;
    for (size_t k = 0; k < x.size(); ++k) x[k].y() += 1e-4 * std::sin(0.7 * e.index[k]);
    const Run r = evaluate(f, x);

    BernoulliSeparationParameters p2;
    p2.p_sub = p_sub, p2.rho_air = rho, p2.r_sep = 1.2;
    BernoulliSeparation flow2d(p2);
    std::vector<vfsim::Vec2> chain;
    std::vector<Vec3> x2;
    for (const Vec3& s : section()) chain.emplace_back(s.x(), s.y());
    CouplingSurface s2 = vfsim::laws::testing::surface(chain);
    s2.body_max_reference = s2.body_max_static = Vec3(7.8e-3, 5e-3, 0);
    flow2d.setup(s2, nr);
    for (int i = 0; i < 12; ++i) x2.push_back(Vec3(chain[i].x(), chain[i].y() + 1e-4 * std::sin(0.7 * i), 0));
    FlowSolution sol;
    REQUIRE(flow2d.solve(x2, sol) == Status::ok);
    for (int j = 0; j <= NZ; ++j) CHECK(r.signals[2 + j] == sol.q);
    CHECK(r.signals[1] == Approx(sol.q).epsilon(1e-15));  // q̄ of equal strips
    for (size_t k = 0; k < x.size(); ++k) CHECK(r.pressure[k] == sol.p[e.index[k]]);
    CHECK(r.signals[0] == flow2d.channel().width(x2));
}

TEST_CASE("bernoulli_strips: strips are independent (C5)", "[bernoulli_strips]") {
    Extruded e = extrude();
    BernoulliStrips f(params());
    NullResults nr;
    f.setup(e.surface, nr);
    std::vector<Vec3> x = e.surface.reference;
    const Run base = evaluate(f, x);
    const int k_plane = 3;
    for (size_t k = 0; k < x.size(); ++k)
        if (e.plane[k] == k_plane) x[k].y() += 2e-4 * (e.index[k] == 7 ? 1.0 : 0.3);
    const Run moved = evaluate(f, x);
    for (int j = 0; j <= NZ; ++j) {
        if (j == k_plane) {
            CHECK(moved.signals[2 + j] < base.signals[2 + j]);  // narrower strip, smaller q
            CHECK(moved.signals[2 + NZ + 1 + j] < base.signals[2 + NZ + 1 + j]);
        } else {
            CHECK(moved.signals[2 + j] == base.signals[2 + j]);
            CHECK(moved.signals[2 + NZ + 1 + j] == base.signals[2 + NZ + 1 + j]);
        }
    }
    for (size_t k = 0; k < x.size(); ++k)
        if (e.plane[k] != k_plane) CHECK(moved.pressure[k] == base.pressure[k]);
    // The global width is the narrowest strip's.
    CHECK(moved.signals[0] == moved.signals[2 + NZ + 1 + k_plane]);
}

TEST_CASE("bernoulli_strips: fixed end strips, q̄ weights and the capped global width (C6)", "[bernoulli_strips]") {
    Extruded e = extrude();
    BernoulliStripsParameters p = params();
    p.channel.half_gap = 3e-4;
    BernoulliStrips f(p);
    struct Keep final : vfsim::Results {
        std::map<std::string, double> v;
        void scalar(const std::string& k, double x) override { v[k] = x; }
        void cell_field(const std::string&, const std::vector<double>&) override {}
    } keep;
    f.setup(e.surface, keep);
    CHECK(keep.v.at("y_mid_m") == Approx(5.3e-3).epsilon(1e-15));
    CHECK(keep.v.at("flow_strips") == NZ + 1);
    CHECK(keep.v.at("flow_strip_nodes") == 12);
    CHECK(keep.v.at("prephonatory_gap_m") == Approx(6e-4).epsilon(1e-12));
    // Interior planes bulge towards the midline (j(NZ − j) profile); the end planes stay.
    std::vector<Vec3> x = e.surface.reference;
    for (size_t k = 0; k < x.size(); ++k) {
        const int j = e.plane[k];
        if (e.index[k] > 0 && e.index[k] < 11) x[k].y() += 2e-5 * j * (NZ - j) * (e.index[k] == 7 ? 1.0 : 0.5);
    }
    const Run r = evaluate(f, x);
    const double q_end = std::sqrt(2 * p_sub / rho) * 1.2 * 6e-4;  // m²/s: r_sep · 2(Y_mid − y_max)
    CHECK(r.signals[2] == Approx(q_end).epsilon(1e-14));
    CHECK(r.signals[2 + NZ] == Approx(q_end).epsilon(1e-14));
    double s = 0.5 * (r.signals[2] + r.signals[2 + NZ]);
    for (int j = 1; j < NZ; ++j) s += r.signals[2 + j];
    CHECK(r.signals[1] == Approx(s / NZ).epsilon(1e-15));
    CHECK(r.signals[1] < q_end);
    CHECK(r.signals[0] == Approx(6e-4 - 2 * 2e-5 * 9).epsilon(1e-12));  // the middle plane j = 3
    // The spec's closed forms in CGS: 227.684 cm²/s at 600 Pa, 185.903 cm²/s at 400 Pa, 0.06 cm.
    CHECK(q_end * 1e4 == Approx(185.903).epsilon(2e-6));
}

TEST_CASE("bernoulli_strips: refuses a 4D surface, a wrong plane count and unequal strips", "[bernoulli_strips]") {
    NullResults nr;
    {
        Extruded e = extrude();
        e.surface.dim = 4;
        BernoulliStrips f(params());
        CHECK_THROWS_WITH(f.setup(e.surface, nr), Catch::Contains("needs 2D or 3D"));
    }
    {
        Extruded e = extrude();
        BernoulliStripsParameters p = params();
        p.planes = NZ;
        BernoulliStrips f(p);
        CHECK_THROWS_WITH(f.setup(e.surface, nr), Catch::Contains("set planes = 7"));
    }
    {
        Extruded e = extrude();
        e.surface.reference.pop_back();
        e.surface.nodes.pop_back();
        e.surface.static_position.pop_back();
        BernoulliStrips f(params());
        CHECK_THROWS_WITH(f.setup(e.surface, nr), Catch::Contains("structured extrusion"));
    }
    BernoulliStripsParameters p = params();
    p.variant = "nonsense";
    CHECK_THROWS_AS(BernoulliStrips(p), vfsim::Error);
}

TEST_CASE("bernoulli_strips: the pressure derivative equals central differences, strip by strip",
          "[bernoulli_strips]") {
    Extruded e = extrude();
    BernoulliStrips f(params());
    NullResults nr;
    f.setup(e.surface, nr);
    // A z-varying shape: every interior plane narrowed by its own amount, so each strip has its
    // own minimum and separation node (the end planes stay, as on the clamped mesh).
    std::vector<Vec3> x = e.surface.reference;
    for (size_t k = 0; k < x.size(); ++k)
        if (e.plane[k] > 0 && e.plane[k] < NZ && e.index[k] > 0 && e.index[k] < 11)
            x[k].y() += 4e-4 * std::sin(0.7 * e.plane[k] + 0.3 * e.index[k]) + 2e-4;
    CouplingStep in;
    in.step = 1;
    in.x = &x;
    std::vector<vfsim::PressureSensitivity> d;
    REQUIRE(f.pressure_derivative(in, d) == Status::ok);
    const size_t n = x.size();
    std::vector<double> T(n * 3 * n, 0.0);
    for (const auto& s : d) {
        REQUIRE(s.node >= 0);
        REQUIRE(static_cast<size_t>(s.node) < n);
        REQUIRE(static_cast<size_t>(s.wrt) < n);
        CHECK(e.plane[s.node] == e.plane[s.wrt]);  // no entry couples two strips
        T[s.node * 3 * n + 3 * s.wrt + s.component] += s.value;
    }
    CHECK(d.size() > n);                           // the jet node's column is there, not only the diagonal
    const double h = 1e-10, scale = p_sub / 2e-4;  // Pa/m: p_sub over a channel width
    double worst = 0;
    for (size_t j = 0; j < n; ++j)
        for (int c = 0; c < 3; ++c) {
            std::vector<Vec3> xp = x, xm = x;
            xp[j][c] += h, xm[j][c] -= h;
            const Run rp = evaluate(f, xp), rm = evaluate(f, xm);
            for (size_t i = 0; i < n; ++i) {
                const double fd = (rp.pressure[i] - rm.pressure[i]) / (2 * h);
                worst = std::max(worst, std::abs(fd - T[i * 3 * n + 3 * j + c]) / scale);
            }
        }
    INFO("worst |FD - derivative| / (p_sub / 0.2 mm) = " << worst);
    CHECK(worst <= 1e-6);
}
