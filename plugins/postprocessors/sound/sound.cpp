// sound.wav, radiated SPL, f0 and acoustic power (sound.hpp).
#include "sound.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include <sndfile.h>

#include <vfsim/error.hpp>

#include "../common/state.hpp"
#include "../common/window.hpp"

namespace vfsim::post {

namespace {
constexpr const char* state_tag = "sound/1";
const double nan = std::numeric_limits<double>::quiet_NaN();

double rms(const std::vector<double>& x) {
    if (x.empty()) return nan;
    double s = 0;
    for (double v : x) s += v * v;
    return std::sqrt(s / static_cast<double>(x.size()));
}

double mean(const std::vector<double>& x) {
    if (x.empty()) return nan;
    double s = 0;
    for (double v : x) s += v;
    return s / static_cast<double>(x.size());
}
}  // namespace

double autocorrelation_f0(const std::vector<double>& x, double dt, double f0_min, double f0_max, double* corr) {
    if (corr) *corr = nan;
    const long n = static_cast<long>(x.size());
    const long lag_lo = std::max(1L, static_cast<long>(std::floor(1 / (f0_max * dt))));
    const long lag_hi = std::min(n - 2, static_cast<long>(std::ceil(1 / (f0_min * dt))));
    if (lag_hi <= lag_lo + 1) return nan;
    const double m = mean(x);
    std::vector<double> y(x.size());
    for (long i = 0; i < n; ++i) y[i] = x[i] - m;
    std::vector<double> cum(y.size() + 1, 0.0);  // cum[i] = Σ_{j<i} y_j²
    for (long i = 0; i < n; ++i) cum[i + 1] = cum[i] + y[i] * y[i];
    if (!(cum[n] > 0)) return nan;
    std::vector<double> r(static_cast<size_t>(lag_hi + 2), 0.0);
    for (long k = lag_lo - 1; k <= lag_hi + 1; ++k) {
        if (k < 1) continue;
        double s = 0;
        for (long i = 0; i + k < n; ++i) s += y[i] * y[i + k];
        const double norm = std::sqrt(cum[n - k] * (cum[n] - cum[k]));  // both overlapping parts
        r[k] = norm > 0 ? s / norm : 0.0;
    }
    long best = -1;
    for (long k = lag_lo; k <= lag_hi; ++k)  // the highest local maximum
        if (r[k] >= r[k - 1] && r[k] >= r[k + 1] && (best < 0 || r[k] > r[best])) best = k;
    if (best < 0 || r[best] < 0.3) return nan;
    // a multiple of the period (2T, 3T …) correlates almost as well as T: prefer the period
    // best/d (d = 5 … 2, the shortest first) when it has a local maximum of at least r(best)/2
    for (long d = 5; d >= 2; --d) {
        const long k0 = static_cast<long>(std::lround(static_cast<double>(best) / d));
        long pick = -1;
        const long w = 2 + k0 / 50;  // ±2 % (the period of an almost periodic signal drifts)
        for (long k = std::max(lag_lo, k0 - w); k <= std::min(lag_hi, k0 + w); ++k)
            if (r[k] >= r[k - 1] && r[k] >= r[k + 1] && r[k] >= 0.5 * r[best] && (pick < 0 || r[k] > r[pick])) pick = k;
        if (pick >= 0) {
            best = pick;
            break;
        }
    }
    if (corr) *corr = r[best];
    const double a = r[best - 1], b = r[best], c = r[best + 1];
    const double den = a - 2 * b + c;
    const double shift = den != 0 ? 0.5 * (a - c) / den : 0.0;
    return 1 / ((static_cast<double>(best) + shift) * dt);
}

void write_wav(const std::string& file, const std::vector<double>& x, int rate, double gain) {
    SF_INFO info{};
    info.samplerate = rate;
    info.channels = 1;
    info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
    SNDFILE* f = sf_open(file.c_str(), SFM_WRITE, &info);
    if (!f) throw Error("sound: cannot write '" + file + "': " + sf_strerror(nullptr));
    sf_command(f, SFC_SET_NORM_DOUBLE, nullptr, SF_FALSE);  // samples as given, no scaling
    // no PEAK chunk: it carries the time of writing, and a restarted run must give the same bytes
    sf_command(f, SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);
    std::vector<double> y(x);
    for (double& v : y) v *= gain;
    const sf_count_t n = sf_write_double(f, y.data(), static_cast<sf_count_t>(y.size()));
    const std::string err = sf_strerror(f);
    sf_close(f);
    if (n != static_cast<sf_count_t>(y.size())) throw Error("sound: writing '" + file + "' failed: " + err);
}

Sound::Sound(SoundParameters p) : par_(std::move(p)) {
    if (par_.rate != 44100 && par_.rate != 48000)
        throw Error("sound: rate = " + std::to_string(par_.rate) + " Hz; use 44100 or 48000");
    if (!(par_.f0_min > 0 && par_.f0_max > par_.f0_min))
        throw Error("sound: f0_min and f0_max must satisfy 0 < f0_min < f0_max");
    if (par_.file.empty() || par_.file.find('/') != std::string::npos)
        throw Error("sound: file = \"" + par_.file + "\" must be a plain file name (it goes into the run folder)");
}

void Sound::setup(const RunSetup& s) {
    slot_p_ = s.signal(par_.pressure);
    if (!par_.lip_pressure.empty() && !par_.lip_flow.empty()) {
        slot_pl_ = s.signal(par_.lip_pressure);
        slot_ul_ = s.signal(par_.lip_flow);
    }
}

void Sound::observe(const StepView& s, double*) {
    if (s.step() == 0) {
        dt_ = s.dt();
        window_start_ = post::window_start(s.total_steps());
    }
    p_.push_back(s.signal(slot_p_));
    if (slot_pl_ >= 0 && s.step() >= window_start_) {
        const double pl = s.signal(slot_pl_);
        p_lips_.push_back(pl);
        power_.push_back(pl * s.signal(slot_ul_));
    }
}

void Sound::finish(Results& r) {
    const std::vector<double> window(p_.begin() + std::min<long>(window_start_, static_cast<long>(p_.size())),
                                     p_.end());
    const double prms = rms(window);
    r.scalar("radiated_pressure_rms_pa", prms);
    r.scalar("radiated_spl_db", prms > 0 ? 20 * std::log10(prms / 20e-6) : nan);
    double corr = nan;
    r.scalar("radiated_f0_hz", autocorrelation_f0(window, dt_, par_.f0_min, par_.f0_max, &corr));
    r.scalar("radiated_f0_correlation", corr);
    if (slot_pl_ >= 0) {
        r.scalar("lip_pressure_rms_pa", rms(p_lips_));
        r.scalar("acoustic_power_w", mean(power_));
    }
    const std::vector<double> y = resample(p_, dt_, par_.rate, par_.filter);
    r.scalar("sound_rate_hz", par_.rate);
    r.scalar("sound_frames", static_cast<double>(y.size()));
    r.scalar("sound_duration_s", static_cast<double>(y.size()) / par_.rate);
    const std::string folder = r.output_folder();
    if (!folder.empty()) write_wav((std::filesystem::path(folder) / par_.file).string(), y, par_.rate, par_.gain);
}

std::string Sound::save_state() const {
    StateWriter w(state_tag);
    w.pod(window_start_), w.pod(dt_);
    w.vec(p_), w.vec(power_), w.vec(p_lips_);
    return w.bytes();
}

void Sound::load_state(const std::string& state) {
    StateReader rd(state, state_tag, "sound");
    window_start_ = rd.pod<int>();
    dt_ = rd.pod<double>();
    p_ = rd.vec<double>(), power_ = rd.vec<double>(), p_lips_ = rd.vec<double>();
    rd.done();
}

}  // namespace vfsim::post
