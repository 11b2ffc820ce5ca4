// Tests of the SPL postprocessor (physics-spec §7.4 and the corrected SPL of spl.hpp).
//
// Closed forms: for Q_n = L(q0 + q1 sin(2π f t_n)) over a record holding an integer number of
// periods (f = k0/(MΔt)) and no taper, |Q̂_k0| = L q1 M/2 and every other bin but DC vanishes,
// so |P̂_k0| = ρ f L q1 M/(2r), S = 2|P̂_k0|²/N and, with K = ⌊M/2⌋ + 1,
//     paper, N = K (authors' code): p_rms = (ρ f L q1/r) M/(√2 K)      (≈ 2 × true RMS)
//     paper, N = M (spec text):     p_rms = (ρ f L q1/r) sqrt(M/(2K))  (≈ √2 × true RMS)
//     corrected:                    p_rms = ρ f L q1/(√2 r)   (the RMS of ρ/(2πr) dQ/dt).
// With the Tukey window the expected value comes from a straightforward O(M²) DFT written
// independently here. Tolerances: 1e-9 relative on p_rms (FFT round-off is ~1e-13 relative
// to the largest bin), 1e-9 dB on levels.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include <vfsim/error.hpp>

#include "../../../tests/support/mock_step_view.hpp"
#include "spl.hpp"

using vfsim::post::FftMethod;
using vfsim::post::PistonRadiation;
using vfsim::post::Spl;
using vfsim::testing::MockStepView;
using vfsim::testing::play;
using cd = std::complex<double>;

namespace {

constexpr double pi = std::numbers::pi;

/// X_k = Σ_n x_n e^{−2πikn/M}, k = 0 … ⌊M/2⌋, by the definition (kn reduced mod M).
std::vector<cd> direct_rfft(const std::vector<double>& x) {
    const long M = static_cast<long>(x.size());
    std::vector<cd> X(M / 2 + 1);
    for (long k = 0; k <= M / 2; ++k) {
        cd s = 0;
        for (long n = 0; n < M; ++n) s += x[n] * std::polar(1.0, -2 * pi * static_cast<double>((k * n) % M) / M);
        X[k] = s;
    }
    return X;
}

/// The §7.4 recipe written out once more, from the spec's text, with the direct DFT; the power
/// sum is divided by N = K (by_bins, the authors' code) or N = M (the spec's text).
double recipe_spl_db(const std::vector<double>& q, double dt, double L, double r, double rho, double alpha,
                     bool by_bins) {
    const int M = static_cast<int>(q.size());
    const double a = alpha * (M - 1);
    const int W = static_cast<int>(std::floor(a / 2));
    std::vector<double> Q(M);
    for (int n = 0; n < M; ++n) {
        double w = 1;
        if (n <= W) w = 0.5 * (1 + std::cos(pi * (-1 + 2.0 * n / a)));
        if (n >= M - W - 1) w = 0.5 * (1 + std::cos(pi * (-2 / alpha + 1 + 2.0 * n / a)));
        Q[n] = w * q[n] * L;
    }
    const auto X = direct_rfft(Q);
    const int K = M / 2 + 1;
    double S = 0;
    for (int k = 0; k < K; ++k) {
        const double P = rho * (k / (M * dt)) * std::abs(X[k]) / r;
        S += (k == 0 || k == K - 1 ? 1 : 2) * P * P;
    }
    S /= by_bins ? K : M;
    return 20 * std::log10(std::sqrt(S / K) / 20e-6);
}

}  // namespace

TEST_CASE("spl: Tukey window matches scipy.signal.windows.tukey", "[spl]") {
    // scipy.signal.windows.tukey(11, 0.5)
    const std::vector<double> expected{0, 0.3454915028125263, 0.9045084971874737, 1, 1, 1, 1,
                                       1, 0.9045084971874737, 0.3454915028125263, 0};
    const auto w = vfsim::post::tukey_window(11, 0.5);
    REQUIRE(w.size() == expected.size());
    for (size_t i = 0; i < w.size(); ++i) CHECK(w[i] == Approx(expected[i]).margin(1e-15));
    // α = 0.15 of the paper, M = 40 001: W = ⌊0.15·40000/2⌋ = 3000
    const auto p = vfsim::post::tukey_window(40001, 0.15);
    CHECK(p[0] == 0.0);
    CHECK(p[2999] < 1.0);
    CHECK(p[3000] == Approx(1.0).epsilon(1e-15));  // the taper ends at exactly 1
    CHECK(p[3001] == 1.0);
    CHECK(p[36999] == 1.0);
    CHECK(p[37000] == Approx(1.0).epsilon(1e-15));
    CHECK(p[37001] < 1.0);
    CHECK(p[1500] == Approx(0.5).epsilon(1e-12));  // half-way up the taper
    CHECK(p[40000] == Approx(0.0).margin(1e-15));
    for (int n = 0; n < 40001; ++n) REQUIRE(p[n] == Approx(p[40000 - n]).margin(1e-14));  // symmetric
    CHECK(vfsim::post::tukey_window(5, 0.0) == std::vector<double>(5, 1.0));
    CHECK(vfsim::post::tukey_window(1, 0.15) == std::vector<double>{1.0});
}

TEST_CASE("spl: rfft against the direct DFT, both methods", "[spl]") {
    for (const int M : {1, 2, 3, 7, 64, 97, 100, 1601, 2001}) {
        std::vector<double> x(M);
        for (int n = 0; n < M; ++n) x[n] = std::sin(0.37 * n) + 0.1 * n / M + (n % 5 == 0 ? 1.0 : 0.0);
        const auto ref = direct_rfft(x);
        double scale = 0;
        for (const cd& v : ref) scale = std::max(scale, std::abs(v));
        for (const FftMethod m : {FftMethod::automatic, FftMethod::kissfft, FftMethod::bluestein}) {
            const auto X = vfsim::post::rfft(x, m);
            CAPTURE(M, static_cast<int>(m));
            REQUIRE(X.size() == ref.size());
            double err = 0;
            for (size_t k = 0; k < X.size(); ++k) err = std::max(err, std::abs(X[k] - ref[k]));
            CHECK(err <= 1e-11 * scale);
        }
    }
}

TEST_CASE("spl: the record lengths of the study transform correctly", "[spl]") {
    // M = N_t of the reference (10 001 = 73·137) and of the paper (40 001 = 13·17·181), and a
    // prime length (40 009) that takes the Bluestein path. Checked against the direct sum at a
    // few bins (O(M) each); how fast they go is bench/'s business, not a unit test's.
    for (const int M : {10001, 40001, 40009}) {
        std::vector<double> x(M);
        for (int n = 0; n < M; ++n) x[n] = std::sin(0.01 * n) * std::exp(-1e-4 * n);
        const auto X = vfsim::post::rfft(x);
        REQUIRE(X.size() == static_cast<size_t>(M / 2 + 1));
        double scale = 0;
        for (double v : x) scale += std::abs(v);
        for (const int k : {0, 1, 16, M / 3, M / 2}) {
            std::complex<double> direct = 0;
            for (int n = 0; n < M; ++n)
                direct += x[n] * std::polar(1.0, -2.0 * std::numbers::pi *
                                                     static_cast<double>((static_cast<long long>(k) * n) % M) / M);
            CAPTURE(M, k);
            CHECK(std::abs(X[k] - direct) <= 1e-11 * scale);
        }
    }
}

TEST_CASE("spl: sine over whole periods matches the closed form, no taper", "[spl]") {
    const PistonRadiation air;                     // L = 0.02 m, r = 1 m, ρ = 1.225 kg/m³
    const double dt = 5e-5, q0 = 0.15, q1 = 0.12;  // m²/s
    for (const int M : {2000, 2001}) {
        const int k0 = 27;  // bin of the sine
        const double f = k0 / (M * dt);
        std::vector<double> q(M);
        for (int n = 0; n < M; ++n) q[n] = q0 + q1 * std::sin(2 * pi * f * n * dt + 0.4);
        const int K = M / 2 + 1;
        const double a = air.rho * f * air.length * q1 / air.distance;  // amplitude of p(t) (Pa)
        const double p_bins = a * M / (std::sqrt(2.0) * K);
        const double p_samples = a * std::sqrt(M / (2.0 * K));
        const double p_true = a / std::sqrt(2.0);
        CAPTURE(M);
        const double bins = vfsim::post::paper_spl_db(q, dt, air, 0.0);  // default: N = K
        const double samples = vfsim::post::paper_spl_db(q, dt, air, 0.0, vfsim::post::PowerNormalisation::samples);
        CHECK(bins == Approx(20 * std::log10(p_bins / 20e-6)).margin(1e-9));
        CHECK(samples == Approx(20 * std::log10(p_samples / 20e-6)).margin(1e-9));
        CHECK(vfsim::post::radiated_pressure_rms(q, dt, air) == Approx(p_true).epsilon(1e-9));
        // the normalisations: paper = true + 20 log10(M/K) ≈ 6.02 dB (authors) or
        // 10 log10(M/K) ≈ 3.01 dB (spec text)
        const double true_db = vfsim::post::spl_from_pressure(p_true);
        CHECK(bins - true_db == Approx(20 * std::log10(static_cast<double>(M) / K)).margin(1e-9));
        CHECK(samples - true_db == Approx(10 * std::log10(static_cast<double>(M) / K)).margin(1e-9));
    }
}

TEST_CASE("spl: the postprocessor on a run reproduces the recipe by a direct DFT", "[spl]") {
    // A run of 2000 steps (N_t = 2001, W_A = 1000 … 2000, 1001 samples): q_0 = 0 at the static
    // state, a start-up ramp, then q = q0 + q1 sin(2π f t) with 13 periods in the window.
    const double dt = 1e-4, q0 = 0.2, q1 = 0.15;
    const int total = 2000;
    const double f = 13.0 / (1001 * dt);
    auto flow = [&](int n) {
        if (n == 0) return 0.0;
        const double ramp = std::min(1.0, n / 300.0);
        return ramp * (q0 + q1 * std::sin(2 * pi * f * n * dt)) +
               (n < 1000 ? 0.05 * std::sin(2 * pi * 420 * n * dt) : 0);
    };
    std::vector<double> record(total + 1);
    for (int n = 0; n <= total; ++n) record[n] = flow(n);

    PistonRadiation air;
    air.length = 0.017, air.distance = 0.5, air.rho = 1.2, air.c = 340;
    Spl spl(air, 0.15);
    MockStepView v;
    auto r = play(spl, v, total, dt, [&](MockStepView& s, int n) { s.q = flow(n); });
    CHECK(r.scalars.size() == 2);
    CHECK(r.at("spl_db") == Approx(recipe_spl_db(record, dt, 0.017, 0.5, 1.2, 0.15, true)).margin(1e-9));
    // the spec's text (N = M) is 10 log10(M/K) lower
    Spl spec_text(air, 0.15, vfsim::post::PowerNormalisation::samples);
    auto rs = play(spec_text, v, total, dt, [&](MockStepView& s, int n) { s.q = flow(n); });
    CHECK(rs.at("spl_db") == Approx(recipe_spl_db(record, dt, 0.017, 0.5, 1.2, 0.15, false)).margin(1e-9));
    CHECK(r.at("spl_db") - rs.at("spl_db") == Approx(10 * std::log10(2001.0 / 1001.0)).margin(1e-9));
    CHECK(rs.at("spl_corrected_db") == r.at("spl_corrected_db"));
    // corrected: the window's 1001 samples hold 13 whole periods of the sine → closed form
    const double p_true = air.rho * f * air.length * q1 / (std::sqrt(2.0) * air.distance);
    CHECK(r.at("spl_corrected_db") == Approx(20 * std::log10(p_true / 20e-6)).margin(1e-9));
    // the paper recipe differs: whole record, taper and /K normalisation
    CHECK(std::abs(r.at("spl_db") - r.at("spl_corrected_db")) > 1.0);
}

TEST_CASE("spl: p_rms_last_half_pa is the paper recipe on the second half alone (growth studies, B4)", "[spl]") {
    // N_t = 2001 samples: the window W_A = n ≥ 1000 holds 1001; N_t = 2000: 1000 (n ≥ 1000).
    const double dt = 1e-4;
    auto flow = [](int n) { return n == 0 ? 0.0 : 0.2 + 0.1 * std::sin(0.07 * n) + 0.03 * std::cos(0.31 * n); };
    PistonRadiation air;
    for (int total : {2000, 1999}) {
        std::vector<double> half;
        for (int n = (total + 1) / 2; n <= total; ++n) half.push_back(flow(n));
        Spl spl(air, 0.15, vfsim::post::PowerNormalisation::rfft_bins, "flow_rate_m2_s", true);
        MockStepView v;
        auto r = play(spl, v, total, dt, [&](MockStepView& s, int n) { s.q = flow(n); });
        CHECK(r.scalars.size() == 4);
        CHECK(r.at("p_rms_last_half_samples") == static_cast<double>(total + 1 - (total + 1) / 2));
        const double expected_db = recipe_spl_db(half, dt, air.length, air.distance, air.rho, 0.15, true);
        CHECK(20 * std::log10(r.at("p_rms_last_half_pa") / 20e-6) == Approx(expected_db).margin(1e-9));
        CHECK(r.at("p_rms_last_half_pa") == vfsim::post::paper_p_rms(half, dt, air, 0.15));
    }
    // Off by default: the run's summary keys are unchanged.
    Spl plain(air, 0.15);
    MockStepView v;
    CHECK(play(plain, v, 100, dt, [&](MockStepView& s, int n) { s.q = flow(n); }).scalars.size() == 2);
}

TEST_CASE("spl: the corrected RMS equals the time-domain RMS of the spectral derivative", "[spl]") {
    // Parseval check on a non-periodic record: p_n = IDFT(i ρ f_k Q̂_k / r) in the time domain
    // (the phase e^{−iκr} is a delay and does not change the RMS).
    const int M = 301;
    const double dt = 2e-4;
    std::vector<double> q(M);
    for (int n = 0; n < M; ++n) q[n] = 0.1 + 0.05 * std::sin(0.11 * n) + 0.02 * std::cos(0.53 * n + 1);
    PistonRadiation air;
    const auto X = direct_rfft(q);
    double ms = 0;
    for (int n = 0; n < M; ++n) {
        cd p = 0;
        for (int k = 1; k <= M / 2; ++k) {
            const cd P = cd(0, 1) * air.rho * (k / (M * dt)) * X[k] * air.length / air.distance;
            p += 2.0 * P * std::polar(1.0, 2 * pi * static_cast<double>((static_cast<long>(k) * n) % M) / M);
        }
        ms += std::pow(p.real() / M, 2);
    }
    CHECK(vfsim::post::radiated_pressure_rms(q, dt, air) == Approx(std::sqrt(ms / M)).epsilon(1e-10));
}

TEST_CASE("spl: bad parameters and out-of-order levels are refused", "[spl]") {
    PistonRadiation air;
    CHECK_NOTHROW(Spl(air, 0.15));
    CHECK_THROWS_AS(Spl(air, 1.5), vfsim::Error);
    air.distance = 0;
    CHECK_THROWS_AS(Spl(air, 0.15), vfsim::Error);
    air = PistonRadiation{};
    air.rho = NAN;
    CHECK_THROWS_AS(Spl(air, 0.15), vfsim::Error);
    Spl spl(PistonRadiation{}, 0.15);
    spl.setup(vfsim::testing::MockSetup{});
    MockStepView v;
    v.total_ = 10;
    std::vector<double> row;
    v.step_ = 0;
    spl.observe(v, row.data());
    v.step_ = 2;  // step 1 missing
    CHECK_THROWS_AS(spl.observe(v, row.data()), vfsim::Error);
}

TEST_CASE("spl: a restarted run reports exactly what an uninterrupted one does", "[spl]") {
    const double dt = 1e-4;
    auto fill = [&](MockStepView& s, int n) { s.q = n == 0 ? 0.0 : 0.2 + 0.1 * std::sin(2 * pi * 131 * n * dt); };
    auto make = [] { return std::make_unique<Spl>(PistonRadiation{}, 0.15); };
    MockStepView v;
    auto whole = make();
    const auto ref = play(*whole, v, 3000, dt, fill);
    for (const int k : {0, 1499, 1500, 2999}) {
        CAPTURE(k);
        CHECK(vfsim::testing::identical(vfsim::testing::play_with_restart(make, v, 3000, dt, fill, k), ref));
    }
    Spl s(PistonRadiation{}, 0.15);
    CHECK_THROWS_AS(s.load_state("garbage"), vfsim::Error);
}
