// SPL at 1 m, piston in an infinite baffle, physics-spec §7.4 in SI (written out in spl.hpp):
//   spl_db:           Q_n = w_n q_n L_VF on the whole record, Tukey α = 0.15, |P̂_k| = ρ f_k |Q̂_k|/r,
//                     S = (1/N)[|P̂_0|² + 2Σ_{k=1}^{K−2}|P̂_k|² + |P̂_{K−1}|²], p_rms = sqrt(S/K),
//                     spl = 20 log10(p_rms/20e-6)  (dB re 20 µPa; p in Pa);
//                     N = K (the authors' code, default) or N = M (spec §7.4 as written);
//   spl_corrected_db: the true RMS sqrt(S_w/M_w) over W_A, no window, proper one-sided sum.
#include "spl.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <unsupported/Eigen/FFT>

#include <vfsim/error.hpp>

#include "../common/state.hpp"
#include "../common/window.hpp"

namespace vfsim::post {

namespace {

using cd = std::complex<double>;

/// Rough costs (in units of one complex multiply-add, measured on the 2-core build machine):
/// kissfft does radix 2–5 stages in O(M) each and a generic O(M·p) stage per other prime
/// factor p; Bluestein does three power-of-two transforms of length L ≥ 2M − 1, plus the
/// twiddle table, ≈ 12 L log2 L. The cheaper one is used.
bool kissfft_is_cheaper(long M) {
    double kiss = 0, L = 1;
    long n = M;
    for (long p = 2; p * p <= n; ++p)
        while (n % p == 0) kiss += static_cast<double>(M) * (p > 5 ? p : 1), n /= p;
    if (n > 1) kiss += static_cast<double>(M) * (n > 5 ? n : 1);
    while (L < 2.0 * M - 1) L *= 2;
    return kiss <= 12 * L * std::log2(L);
}

std::vector<cd> rfft_kiss(const std::vector<double>& x, size_t K) {
    Eigen::FFT<double> fft;
    std::vector<cd> full;
    fft.fwd(full, x);  // full spectrum of length M
    full.resize(K);
    return full;
}

/// Bluestein: nk = (n² + k² − (k−n)²)/2, so with c_n = e^{−iπ n²/M}
/// X_k = c_k Σ_n (x_n c_n) conj(c_{k−n}), a linear convolution done by power-of-two FFTs.
/// n² is reduced mod 2M in integers so that the chirp angle stays exact for large n.
std::vector<cd> rfft_bluestein(const std::vector<double>& x, size_t K) {
    const long M = static_cast<long>(x.size());
    size_t L = 1;
    while (L < static_cast<size_t>(2 * M - 1)) L <<= 1;
    std::vector<cd> chirp(M);
    for (long n = 0; n < M; ++n) {
        const long long m = (static_cast<long long>(n) * n) % (2LL * M);
        chirp[n] = std::polar(1.0, -std::numbers::pi * static_cast<double>(m) / static_cast<double>(M));
    }
    std::vector<cd> a(L, cd(0, 0)), b(L, cd(0, 0));
    for (long n = 0; n < M; ++n) a[n] = x[n] * chirp[n];
    b[0] = std::conj(chirp[0]);
    for (long n = 1; n < M; ++n) b[n] = b[L - n] = std::conj(chirp[n]);
    Eigen::FFT<double> fft;
    std::vector<cd> A, B, conv;
    fft.fwd(A, a);
    fft.fwd(B, b);
    // inverse transform as conj(fwd(conj(·)))/L: one twiddle table instead of two
    for (size_t i = 0; i < L; ++i) A[i] = std::conj(A[i] * B[i]);
    fft.fwd(conv, A);
    std::vector<cd> X(K);
    for (size_t k = 0; k < K; ++k) X[k] = chirp[k] * std::conj(conv[k]) / static_cast<double>(L);
    return X;
}

void require_positive(double v, const char* name, const char* unit) {
    if (!(v > 0) || !std::isfinite(v)) {
        std::ostringstream s;
        s << "spl: " << name << " = " << v << " " << unit << " must be finite and > 0";
        throw Error(s.str());
    }
}

}  // namespace

std::vector<double> tukey_window(int M, double alpha) {
    std::vector<double> w(static_cast<size_t>(std::max(M, 0)), 1.0);
    if (M <= 1 || alpha <= 0) return w;
    const double a = std::min(alpha, 1.0) * (M - 1);  // α(M−1)
    const int W = static_cast<int>(std::floor(a / 2));
    const double pi = std::numbers::pi;
    for (int n = 0; n <= W; ++n) w[n] = 0.5 * (1 + std::cos(pi * (-1 + 2.0 * n / a)));
    for (int n = M - W - 1; n < M; ++n)
        w[n] = 0.5 * (1 + std::cos(pi * (-2.0 / std::min(alpha, 1.0) + 1 + 2.0 * n / a)));
    return w;
}

std::vector<cd> rfft(const std::vector<double>& x, FftMethod method) {
    const size_t M = x.size();
    if (M == 0) return {};
    if (M == 1) return {cd(x[0], 0)};  // kissfft does not take a length of 1
    const size_t K = M / 2 + 1;
    if (method == FftMethod::automatic)
        method = kissfft_is_cheaper(static_cast<long>(M)) ? FftMethod::kissfft : FftMethod::bluestein;
    return method == FftMethod::kissfft ? rfft_kiss(x, K) : rfft_bluestein(x, K);
}

double spl_from_pressure(double p_pa) { return 20 * std::log10(p_pa / 20e-6); }

double paper_spl_db(const std::vector<double>& q, double dt, const PistonRadiation& air, double tukey_alpha,
                    PowerNormalisation norm) {
    return spl_from_pressure(paper_p_rms(q, dt, air, tukey_alpha, norm));
}

double paper_p_rms(const std::vector<double>& q, double dt, const PistonRadiation& air, double tukey_alpha,
                   PowerNormalisation norm) {
    const int M = static_cast<int>(q.size());
    if (M == 0) return std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> w = tukey_window(M, tukey_alpha);
    std::vector<double> Q(M);
    for (int n = 0; n < M; ++n) Q[n] = w[n] * q[n] * air.length;
    const std::vector<cd> X = rfft(Q);
    const size_t K = X.size();
    double S = 0;
    for (size_t k = 0; k < K; ++k) {
        const double f = static_cast<double>(k) / (M * dt);
        const double P = air.rho * f * std::abs(X[k]) / air.distance;  // |P̂_k| (Pa)
        S += (k == 0 || k == K - 1 ? 1.0 : 2.0) * P * P;               // K = 1: the one bin once
    }
    S /= norm == PowerNormalisation::rfft_bins ? static_cast<double>(K) : static_cast<double>(M);
    return std::sqrt(S / static_cast<double>(K));
}

double radiated_pressure_rms(const std::vector<double>& q, double dt, const PistonRadiation& air) {
    const size_t M = q.size();
    if (M == 0) return std::numeric_limits<double>::quiet_NaN();
    std::vector<double> Q(M);
    for (size_t n = 0; n < M; ++n) Q[n] = q[n] * air.length;
    const std::vector<cd> X = rfft(Q);
    const size_t K = X.size();
    double S = 0;
    for (size_t k = 0; k < K; ++k) {
        const double f = static_cast<double>(k) / (static_cast<double>(M) * dt);
        const double P = air.rho * f * std::abs(X[k]) / air.distance;
        const bool single = k == 0 || (M % 2 == 0 && k == M / 2);  // DC and the Nyquist bin
        S += (single ? 1.0 : 2.0) * P * P;
    }
    S /= static_cast<double>(M);
    return std::sqrt(S / static_cast<double>(M));
}

Spl::Spl(const PistonRadiation& air, double tukey_alpha, PowerNormalisation norm, std::string flow_rate, bool last_half)
    : air_(air), alpha_(tukey_alpha), norm_(norm), signal_(std::move(flow_rate)), last_half_(last_half) {
    require_positive(air.length, "L_VF", "m");
    require_positive(air.distance, "r", "m");
    require_positive(air.rho, "rho", "kg/m^3");
    require_positive(air.c, "c", "m/s");
    if (!(tukey_alpha >= 0 && tukey_alpha <= 1)) {
        std::ostringstream s;
        s << "spl: tukey_alpha = " << tukey_alpha << " must lie in [0, 1]";
        throw Error(s.str());
    }
}

void Spl::setup(const RunSetup& s) { slot_ = s.signal(signal_); }

void Spl::observe(const StepView& s, double*) {
    if (s.step() == 0) {
        if (slot_ < 0) throw Error("spl: observe() before setup()");
        q_.clear();
        q_.reserve(static_cast<size_t>(s.total_steps()) + 1);
        dt_ = s.dt();
        total_steps_ = s.total_steps();
    }
    if (s.step() != static_cast<int>(q_.size())) {
        std::ostringstream m;
        m << "spl: expected the levels in order, got step " << s.step() << " after " << q_.size() << " levels";
        throw Error(m.str());
    }
    q_.push_back(s.signal(slot_));
}

void Spl::finish(Results& r) {
    r.scalar("spl_db", paper_spl_db(q_, dt_, air_, alpha_, norm_));
    const size_t start = std::min(q_.size(), static_cast<size_t>(window_start(total_steps_)));
    const std::vector<double> steady(q_.begin() + static_cast<std::ptrdiff_t>(start), q_.end());
    r.scalar("spl_corrected_db", spl_from_pressure(radiated_pressure_rms(steady, dt_, air_)));
    if (last_half_) {
        r.scalar("p_rms_last_half_pa", paper_p_rms(steady, dt_, air_, alpha_, norm_));
        r.scalar("p_rms_last_half_samples", static_cast<double>(steady.size()));
    }
}

std::string Spl::save_state() const {
    StateWriter w("spl/1");
    w.pod(dt_);
    w.pod(total_steps_);
    w.vec(q_);
    return w.bytes();
}

void Spl::load_state(const std::string& state) {
    StateReader r(state, "spl/1", "spl");
    dt_ = r.pod<double>();
    total_steps_ = r.pod<int>();
    q_ = r.vec<double>();
    r.done();
    q_.reserve(static_cast<size_t>(total_steps_) + 1);
}

}  // namespace vfsim::post
