// Tests of the wave-reflection-analog tract (physics-spec-models §3, §6 item 2) and of its
// coupling: exact impulse response and quarter-wave resonances of a uniform tube, the R–L lip
// load's transfer impedance against Flanagan's continuous formula (1 % below 4 kHz) and against
// its own bilinear transform (round-off), energy conservation of a lossless closed tube over
// 10 000 steps, the section-count rule, the area table, a bitwise restart of the coupling's
// state, and the implicit flow–tract solve of flows/common/bernoulli_flow.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <unsupported/Eigen/FFT>

#include <vfsim/error.hpp>

#include "../bernoulli_separation/bernoulli_separation.hpp"
#include "../common/test_support.hpp"
#include "wra_tract.hpp"
#include "wra_tube.hpp"

using namespace vfsim::acoustics;
using cd = std::complex<double>;

namespace {

constexpr double c = 343.0, rho = 1.2, L = 0.1746;  // spec §3.5's test tube, SI
constexpr int N = 44;
const double dt = 2 * L / (N * c);
const double pi = std::numbers::pi;

TubeParameters uniform(double area, LipLoad lips, double loss = 1.0) {
    TubeParameters p;
    p.area.assign(N, area);
    p.sound_speed = c, p.rho = rho, p.dt = dt, p.loss = loss, p.lips = lips;
    return p;
}

/// p_g and p_L of a unit volume-velocity impulse (1 m³/s at the first step, then 0).
void impulse(WraTube& t, int steps, std::vector<double>& pg, std::vector<double>& pl) {
    pg.clear(), pl.clear();
    for (int n = 0; n < steps; ++n) {
        t.step(n == 0 ? 1.0 : 0.0);
        pg.push_back(t.glottal_pressure());
        pl.push_back(t.lip_pressure());
    }
}

std::vector<cd> fft(const std::vector<double>& x) {
    Eigen::FFT<double> f;
    std::vector<cd> X;
    f.fwd(X, x);
    return X;
}

}  // namespace

TEST_CASE("uniform tube, lips shorted: the unit impulse response is Z0, 2Z0(-1)^k at n = kN, 0 else") {
    WraTube t(uniform(4e-4, LipLoad::open));
    const double Z0 = rho * c / 4e-4;
    std::vector<double> pg, pl;
    impulse(t, 10 * N + 7, pg, pl);
    double worst = 0;
    for (int n = 0; n < static_cast<int>(pg.size()); ++n) {
        double expect = 0;
        if (n == 0)
            expect = Z0;
        else if (n % N == 0)
            expect = 2 * Z0 * ((n / N) % 2 ? -1.0 : 1.0);
        worst = std::max(worst, std::abs(pg[n] - expect));
    }
    INFO("max |p_g − expected| = " << worst << " Pa, Z0 = " << Z0);
    CHECK(worst <= 1e-12 * Z0);
    CHECK(t.length() == Approx(L).epsilon(1e-14));
}

TEST_CASE("uniform tube, lips shorted: |FFT(p_g)| peaks at (2k-1)c/(4L), to the bin") {
    // γ < 1 makes the response decay within the record; K = 2N·186 puts (2k−1)c/4L on bins.
    WraTube t(uniform(4e-4, LipLoad::open, 0.995));
    const int K = 2 * N * 186;
    std::vector<double> pg, pl;
    impulse(t, K, pg, pl);
    const std::vector<cd> X = fft(pg);
    std::vector<int> peaks;
    for (int k = 1; k < K / 2; ++k)
        if (std::abs(X[k]) > std::abs(X[k - 1]) && std::abs(X[k]) > std::abs(X[k + 1])) peaks.push_back(k);
    const double df = 1 / (K * dt);
    const double f1 = c / (4 * L);
    REQUIRE(peaks.size() == static_cast<size_t>(N / 2));  // resonances below Nyquist: (2k−1) f1 < 1/(2dt)
    for (size_t i = 0; i < peaks.size(); ++i) {
        const double expect_bin = (2.0 * i + 1) * f1 / df;
        INFO("resonance " << i + 1 << ": bin " << peaks[i] << ", (2k−1)c/4L at bin " << expect_bin);
        CHECK(expect_bin == Approx(std::round(expect_bin)).margin(1e-6));
        CHECK(peaks[i] == static_cast<int>(std::round(expect_bin)));
    }
}

namespace {

struct PeakCheck {
    double worst_discrete = 0;             ///< max |FFT(p_L) − H_bilinear| / max |H|
    std::vector<double> f, rel_magnitude;  ///< peaks of |FFT(p_L)| below 4 kHz, |.|/|H_continuous| − 1
    std::vector<double> f_continuous;      ///< the continuous formula's peak near each
};

/// A uniform 4 cm² tube of n sections and length len, R–L lips, a unit impulse: the DFT of p_L
/// against the spec §3.5 formula (Flanagan's continuous load) and against the same load through
/// the bilinear transform (what the tube computes, so round-off).
PeakCheck rl_transfer(int n, double len, double prewarp_hz = 0) {
    const double A = 4e-4, Z0 = rho * c / A, a = std::sqrt(A / pi), step = 2 * len / (n * c);
    const double R = 128.0 / (9 * pi * pi) * Z0, Lr = 8 * a / (3 * pi * c) * Z0;  // R′ (Pa·s/m³), L′ (Pa·s²/m³)
    TubeParameters p;
    p.area.assign(n, A);
    p.sound_speed = c, p.rho = rho, p.dt = step, p.lips = LipLoad::rl, p.lip_prewarp_hz = prewarp_hz;
    WraTube t(p);
    // 2^18 steps: lossless walls leave only radiation damping, and the first resonance loses
    // ~1 % per round trip, so the spec's 2^14 steps would cut a still ringing response (leakage);
    // after 2^18 it has decayed below round-off and the DFT is the transfer function.
    const int K = 1 << 18;
    std::vector<double> pg, pl;
    impulse(t, K, pg, pl);
    const std::vector<cd> P = fft(pl);
    const cd I(0, 1);
    const auto continuous = [&](double w) {
        const cd Zr = I * w * R * Lr / (R + I * w * Lr);
        const cd G = (Zr - Z0) / (Zr + Z0);
        return Z0 * (1.0 + G) * std::exp(-I * w * len / c) / (1.0 - G * std::exp(-2.0 * I * w * len / c));
    };
    // s → K_w(1 − z⁻¹)/(1 + z⁻¹): K_w = 2/Δt, or ω_w/tan(ω_wΔt/2) pre-warped at f_w
    const double ww = 2 * pi * prewarp_hz, Kw = prewarp_hz > 0 ? ww / std::tan(ww * step / 2) : 2 / step;
    const auto discrete = [&](double w) {  // z = e^{iωΔt}, s′ = (1 − z⁻¹)/(1 + z⁻¹)
        const cd zi = std::exp(-I * w * step);
        const cd s = (1.0 - zi) / (1.0 + zi);
        const double Rn = R / Z0, Ln = Kw * Lr / Z0;
        const cd zr = Rn * Ln * s / (Rn + Ln * s);
        const cd G = (zr - 1.0) / (zr + 1.0);
        return Z0 * (1.0 + G) * std::pow(zi, n / 2) / (1.0 - G * std::pow(zi, n));
    };
    const double df = 1 / (K * step);
    PeakCheck out;
    double h_max = 0;
    for (int k = 1; k < K / 2; ++k) h_max = std::max(h_max, std::abs(discrete(2 * pi * k * df)));
    for (int k = 1; k < K / 2; ++k) {
        const double w = 2 * pi * k * df;
        out.worst_discrete = std::max(out.worst_discrete, std::abs(P[k] - discrete(w)) / h_max);
        if (k * df < 4000 && std::abs(P[k]) > std::abs(P[k - 1]) && std::abs(P[k]) > std::abs(P[k + 1])) {
            out.f.push_back(k * df);
            out.rel_magnitude.push_back(std::abs(P[k]) / std::abs(continuous(w)) - 1);
            double best = 0, f_best = 0;
            for (double f = (k - 3) * df; f <= (k + 3) * df; f += df / 64)
                if (std::abs(continuous(2 * pi * f)) > best) best = std::abs(continuous(2 * pi * f)), f_best = f;
            out.f_continuous.push_back(f_best);
        }
    }
    return out;
}

}  // namespace

TEST_CASE("R-L lip load: transfer impedance of the spec's tube (N = 44, 17.46 cm, 43.2 kHz)") {
    const PeakCheck r = rl_transfer(44, 0.1746);
    INFO("max |FFT(p_L) − H_bilinear| / max|H|: " << r.worst_discrete);
    CHECK(r.worst_discrete < 1e-10);
    REQUIRE(r.f.size() == 4);  // near (2k−1)c/4L = 491, 1473, 2456, 3438 Hz, lowered by the lip mass
    for (size_t i = 0; i < r.f.size(); ++i) {
        INFO("peak at " << r.f[i] << " Hz (continuous formula: " << r.f_continuous[i]
                        << " Hz): |FFT(p_L)|/|H| − 1 = " << r.rel_magnitude[i]);
        CHECK(std::abs(r.f[i] - r.f_continuous[i]) <= 1e-3 * r.f[i]);
        // The bilinear transform warps the lip inductance by tan(ωΔt/2)/(ωΔt/2) − 1 (2.3 % at
        // 3.3 kHz at this rate): the 4th peak (3287 Hz) is 1.2 % low, so the spec's 1 % holds
        // below 3 kHz only at 43.2 kHz; at the decks' 80 kHz it holds below 4 kHz (next case).
        if (r.f[i] < 3000) CHECK(std::abs(r.rel_magnitude[i]) < 0.01);
    }
}

TEST_CASE("R-L lip load pre-warped at 1.75 kHz: the spec's tube at 43.2 kHz within 1 % below 4 kHz") {
    // The spec §6 test itself: |FFT(p_L)| at its peaks below 4 kHz against the §3.5 transfer
    // impedance (Flanagan's continuous load), at the spec's rate. The reference's bilinear form
    // is exact at 0 Hz and 1.2 % low at the 4th peak (previous case); a first-order discrete
    // load cannot be exact across the band, and pre-warping moves the exact point up: at
    // 1.75 kHz (the frequency that balances the worst peaks of this tube) the four peaks are
    // +0.86, +0.18, −0.33 and −0.90 %.
    const PeakCheck r = rl_transfer(44, 0.1746, 1750);
    INFO("max |FFT(p_L) − H_prewarped| / max|H|: " << r.worst_discrete);
    CHECK(r.worst_discrete < 1e-10);  // the tube computes exactly the pre-warped load
    REQUIRE(r.f.size() == 4);
    for (size_t i = 0; i < r.f.size(); ++i) {
        INFO("peak at " << r.f[i] << " Hz (continuous formula: " << r.f_continuous[i]
                        << " Hz): |FFT(p_L)|/|H| − 1 = " << r.rel_magnitude[i]);
        CHECK(std::abs(r.f[i] - r.f_continuous[i]) <= 1e-3 * r.f[i]);
        CHECK(std::abs(r.rel_magnitude[i]) < 0.01);
    }
    // pre-warping at the Nyquist frequency or above is refused
    TubeParameters p = uniform(4e-4, LipLoad::rl);
    p.lip_prewarp_hz = 0.5 / dt;
    CHECK_THROWS_AS(WraTube(p), vfsim::Error);
}

TEST_CASE("R-L lip load: transfer impedance at the decks' rate (N = 80, 17.15 cm, 80 kHz) within 1 % below 4 kHz") {
    const PeakCheck r = rl_transfer(80, 0.1715);
    INFO("max |FFT(p_L) − H_bilinear| / max|H|: " << r.worst_discrete);
    CHECK(r.worst_discrete < 1e-10);
    REQUIRE(r.f.size() == 4);
    for (size_t i = 0; i < r.f.size(); ++i) {
        INFO("peak at " << r.f[i] << " Hz (continuous formula: " << r.f_continuous[i]
                        << " Hz): |FFT(p_L)|/|H| − 1 = " << r.rel_magnitude[i]);
        CHECK(std::abs(r.f[i] - r.f_continuous[i]) <= 1e-3 * r.f[i]);
        CHECK(std::abs(r.rel_magnitude[i]) < 0.01);
    }
}

TEST_CASE("lossless tube with closed ends (Story's neutral areas): wave power conserved over 10 000 steps") {
    TubeParameters p = uniform(1, LipLoad::closed);
    p.area = story_neutral_areas();
    REQUIRE(p.area.size() == 44);
    CHECK(p.area.front() == Approx(0.31769e-4).epsilon(1e-4));  // spec §3.4: A0 = 0.31769 cm²
    CHECK(p.area.back() == Approx(1.35194e-4).epsilon(1e-4));   // A43 = 1.35194 cm²
    WraTube t(p);
    t.step(1e-4);  // a glottal pulse (m³/s), then a closed glottis
    const double W0 = t.wave_power();
    REQUIRE(W0 > 0);
    double worst = 0;
    for (int n = 0; n < 10000; ++n) {
        t.step(0.0);
        worst = std::max(worst, std::abs(t.wave_power() - W0) / W0);
    }
    INFO("max relative change of the wave power: " << worst);
    CHECK(worst < 1e-12);
    // the same tube with γ = 0.999 loses energy: the check above can tell
    p.loss = 0.999;
    WraTube lossy(p);
    lossy.step(1e-4);
    const double L0 = lossy.wave_power();
    for (int n = 0; n < 100; ++n) lossy.step(0.0);
    CHECK(lossy.wave_power() < 0.9 * L0);
}

TEST_CASE("section count N = 2L/(c dt): an even integer or refused with the numbers") {
    CHECK(section_count(0.1715, 343.0, 1.25e-5) == 80);
    CHECK(section_count(L, c, dt) == 44);
    try {
        section_count(0.1746, 343.0, 1.25e-5);
        FAIL("no refusal");
    } catch (const vfsim::Error& e) {
        const std::string m = e.what();
        INFO(m);
        CHECK(m.find("N = 81.4") != std::string::npos);
        CHECK(m.find("length = 0.1715 m (N = 80)") != std::string::npos);
        CHECK(m.find("[time] dt = 1.25e-05") != std::string::npos);
    }
    CHECK_THROWS_AS(section_count(2 * 0.1715 * 81 / 160, 343.0, 1.25e-5), vfsim::Error);  // N = 81, odd
}

TEST_CASE("area table: read, resampled at section midpoints, errors name the key, file and line") {
    const std::string f = "test_wra_tract_area.csv";
    {
        std::ofstream o(f);
        o << "# vowel\nx_m,area_m2\n0.0, 1e-4\n0.1, 3e-4\n0.2, 3e-4\n";
    }
    std::vector<double> x, a;
    read_area_table(f, "area_file", x, a);
    REQUIRE(x.size() == 3);
    const std::vector<double> s = resample_table(x, a, 0.2, 4);  // midpoints 0.025, 0.075, 0.125, 0.175
    CHECK(s[0] == Approx(1.5e-4).epsilon(1e-14));
    CHECK(s[1] == Approx(2.5e-4).epsilon(1e-14));
    CHECK(s[2] == Approx(3e-4).epsilon(1e-14));
    {
        std::ofstream o(f);
        o << "0.0, 1e-4\n0.1, -3e-4\n";
    }
    try {
        read_area_table(f, "area_file", x, a);
        FAIL("no refusal");
    } catch (const vfsim::Error& e) {
        const std::string m = e.what();
        INFO(m);
        CHECK(m.find("area_file = \"" + f + "\" line 2") != std::string::npos);
    }
    std::remove(f.c_str());
}

namespace {
vfsim::CouplingSurface with_dt(double step) {
    vfsim::CouplingSurface s;
    s.dt = step;
    return s;
}

struct Level {
    std::vector<double> sig = std::vector<double>(6);
};
}  // namespace

TEST_CASE("the tract coupling: p_g = depth·Z0·q + P_b of the level before, discard, bitwise restart") {
    TractParameters p;
    p.length = 0.1715;  // N = 80 at the paper's dt
    WraTract tract(p);
    vfsim::laws::testing::NullResults r;
    tract.setup(with_dt(1.25e-5), r);
    REQUIRE(tract.tube().sections() == 80);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> U(0.0, 0.02);  // q (m²/s)
    std::vector<double> q(400);
    for (double& v : q) v = U(gen);
    const auto run = [&](WraTract& t, int from, int to, std::vector<std::vector<double>>& out) {
        for (int n = from; n < to; ++n) {
            Level lv;
            vfsim::CouplingOutput o;
            o.signals = lv.sig.data();
            vfsim::CouplingStep in;
            in.step = n + 1, in.dt = 1.25e-5, in.inputs = &q[n];
            REQUIRE(t.evaluate(in, o) == vfsim::Status::ok);
            if (n % 7 == 3) {  // a rejected trial first: must not advance the state
                t.discard();
                REQUIRE(t.evaluate(in, o) == vfsim::Status::ok);
            }
            t.commit();
            out.push_back(lv.sig);
        }
    };
    std::vector<std::vector<double>> ref;
    Level l0;
    vfsim::CouplingOutput o0;
    o0.signals = l0.sig.data();
    REQUIRE(tract.start({}, o0) == vfsim::Status::ok);
    run(tract, 0, 200, ref);
    const std::string saved = tract.save_state();
    run(tract, 200, 400, ref);

    const double Zd = p.depth * tract.tube().impedance(0);
    CHECK(ref[0][2] == Zd);
    double worst = 0, scale = 0;
    for (int n = 1; n < 400; ++n) {
        worst = std::max(worst, std::abs(ref[n][0] - (Zd * q[n] + ref[n - 1][1])));
        scale = std::max(scale, std::abs(ref[n][0]));
    }
    INFO("max |p_g − (depth Z0 q + P_b)| = " << worst << " Pa of max |p_g| = " << scale);
    CHECK(scale > 100);
    CHECK(worst <= 1e-12 * scale);

    WraTract again(p);
    again.setup(with_dt(1.25e-5), r);
    again.load_state(saved);
    std::vector<std::vector<double>> rest;
    run(again, 200, 400, rest);
    bool same = true;
    for (int n = 0; n < 200; ++n)
        for (int k = 0; k < 6; ++k) same = same && std::memcmp(&rest[n][k], &ref[200 + n][k], sizeof(double)) == 0;
    CHECK(same);
    CHECK_THROWS_AS(again.load_state(saved.substr(0, saved.size() - 8)), vfsim::Error);
}

TEST_CASE("the tract's time-step check (before setup) blames length, with the numbers") {
    TractParameters p;
    p.length = 0.1746;
    const WraTract tract(p);
    const vfsim::TimeStepRefusal bad = tract.check_time_step(1.25e-5);
    CHECK(bad.key == "length");
    CHECK(bad.reason.find("N = 81.4") != std::string::npos);
    CHECK(bad.reason.find("length = 0.1715 m (N = 80)") != std::string::npos);
    p.length = 0.1715;
    CHECK(WraTract(p).check_time_step(1.25e-5).reason.empty());
    p.lip_prewarp_hz = 40e3;  // the Nyquist frequency of dt = 1.25e-5 s
    CHECK(WraTract(p).check_time_step(1.25e-5).key == "lip_prewarp_hz");
    p.lip_prewarp_hz = 1750;
    CHECK(WraTract(p).check_time_step(1.25e-5).reason.empty());
    // the kernel finds the interface on a Coupling
    const vfsim::Coupling& c = tract;
    CHECK(dynamic_cast<const vfsim::TimeStepCheck*>(&c) != nullptr);
}

TEST_CASE("the tract refuses the paper's dt with the spec's 17.46 cm tube at setup") {
    TractParameters p;
    p.length = 0.1746;
    WraTract tract(p);
    vfsim::laws::testing::NullResults r;
    CHECK_THROWS_WITH(tract.setup(with_dt(1.25e-5), r), Catch::Contains("N = 81.4"));
}

TEST_CASE("implicit flow–tract load: q = q_B(P_b + Z q) to round-off") {
    using namespace vfsim::laws;
    BernoulliSeparationParameters bp;
    bp.p_sub = 300, bp.r_sep = 1.2, bp.rho_air = 1.2;
    bp.p_sup_from = "tract_p_back_pa";
    bp.p_sup_impedance_from = "tract_impedance_pa_s_m2";
    BernoulliSeparation flow(bp);
    const double ymid = testing::y_mid;
    std::vector<vfsim::Vec2> x;
    for (int i = 0; i < 10; ++i) x.emplace_back(i * 1e-4, ymid - 0.5 * (1e-3 - 0.5e-4 * i));  // widths 1 … 0.55 mm
    testing::NullResults r;
    flow.setup(testing::surface(x), r);
    const std::vector<vfsim::Vec3> x3 = testing::to3(x);
    for (double Pb : {-200.0, 0.0, 150.0, 400.0}) {
        const double Z = 0.02 * 1.2 * 343 / 3.2e-5;  // depth·ρc/A0 for Story's A0 (Pa·s/m²)
        const double in[2] = {Pb, Z};
        std::vector<double> sig(2);
        vfsim::CouplingOutput o;
        o.pressure.assign(10, 0.0);
        o.signals = sig.data();
        vfsim::CouplingStep st;
        st.step = 1, st.dt = 1.25e-5, st.x = &x3, st.inputs = in;
        REQUIRE(flow.evaluate(st, o) == vfsim::Status::ok);
        const double q = sig[1];
        FlowSolution check;
        REQUIRE(flow.solve(x3, Pb + Z * q, check) == vfsim::Status::ok);
        INFO("P_b = " << Pb << " Pa: q = " << q << " m²/s, q_B(P_b + Z q) = " << check.q);
        // q_B(P_b + Z q) amplifies an error δq of q by g = Z |∂q_B/∂p_sup| = Z|q|/(2|Δp|): the
        // root holds to round-off when the re-evaluation differs by ≤ 1e-13·(1 + g)·|q|
        const double g = Z * std::abs(q) / (2 * std::abs(bp.p_sub - Pb - Z * q));
        INFO("loop gain g = " << g);
        CHECK(std::abs(check.q - q) <= 1e-13 * (1 + g) * std::abs(q));
        CHECK((Pb < 300 ? q > 0 : q < 0));
        CHECK(o.pressure[9] == Approx(Pb + Z * q).margin(1e-12 * bp.p_sub));  // p_sup downstream of separation
    }
}
