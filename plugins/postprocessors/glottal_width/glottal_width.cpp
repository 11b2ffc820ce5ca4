// Glottal width measures, physics-spec §7.2–7.3 (the definitions are written out in
// glottal_width.hpp):
//   window W_A = {n ≥ ⌊N_t/2⌋};  peaks = scipy find_peaks, kept if ≥ 0.8·max;
//   f0 = mean_k 1/(Δt (i_{k+1} − i_k)) (Hz), f0_std (Hz), amplitude = max − min (m).
#include "glottal_width.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <vfsim/error.hpp>

#include "../common/state.hpp"
#include "../common/window.hpp"

namespace vfsim::post {

std::vector<int> find_peaks(const std::vector<double>& x) {
    std::vector<int> peaks;
    const int n = static_cast<int>(x.size());
    int i = 1;
    const int i_max = n - 1;  // the last sample never qualifies
    while (i < i_max) {
        if (x[i - 1] < x[i]) {
            int ahead = i + 1;
            while (ahead < i_max && x[ahead] == x[i]) ++ahead;  // skip a plateau
            if (x[ahead] < x[i]) {
                peaks.push_back((i + ahead - 1) / 2);  // ⌊(left + right)/2⌋
                i = ahead;
            }
        }
        ++i;
    }
    return peaks;
}

F0Estimate estimate_f0(const std::vector<double>& x, double dt, double peak_fraction) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    F0Estimate e;
    e.f0_hz = e.f0_std_hz = nan;
    if (x.empty()) return e;
    const double threshold = peak_fraction * *std::max_element(x.begin(), x.end());
    for (int p : find_peaks(x))
        if (x[p] >= threshold) e.peaks.push_back(p);
    if (e.peaks.size() < 2) return e;
    const size_t m = e.peaks.size() - 1;
    std::vector<double> f(m);
    for (size_t k = 0; k < m; ++k) f[k] = 1.0 / (dt * (e.peaks[k + 1] - e.peaks[k]));
    double mean = 0;
    for (double v : f) mean += v;
    mean /= static_cast<double>(m);
    double var = 0;
    for (double v : f) var += (v - mean) * (v - mean);
    e.f0_hz = mean;
    e.f0_std_hz = std::sqrt(var / static_cast<double>(m));
    return e;
}

GlottalWidth::GlottalWidth(double peak_fraction, std::string signal)
    : peak_fraction_(peak_fraction), signal_(std::move(signal)) {
    if (!(peak_fraction > 0 && peak_fraction <= 1)) {
        std::ostringstream s;
        s << "glottal_width: peak_fraction = " << peak_fraction << " must lie in (0, 1]";
        throw Error(s.str());
    }
}

void GlottalWidth::setup(const RunSetup& s) { slot_ = s.signal(signal_); }

void GlottalWidth::observe(const StepView& s, double*) {
    if (s.step() == 0) {
        if (slot_ < 0) throw Error("glottal_width: observe() before setup()");
        width_.clear();
        width_.reserve(static_cast<size_t>(s.total_steps() + 1 - window_start(s.total_steps())));
        dt_ = s.dt();
    }
    if (in_window(s)) width_.push_back(s.signal(slot_));
}

void GlottalWidth::finish(Results& r) {
    const F0Estimate e = estimate_f0(width_, dt_, peak_fraction_);
    r.scalar("f0_hz", e.f0_hz);
    r.scalar("f0_std_hz", e.f0_std_hz);
    double amplitude = std::numeric_limits<double>::quiet_NaN();
    if (!width_.empty()) {
        const auto [lo, hi] = std::minmax_element(width_.begin(), width_.end());
        amplitude = *hi - *lo;
    }
    r.scalar("glottal_width_amplitude_m", amplitude);
}

std::string GlottalWidth::save_state() const {
    StateWriter w("glottal_width/1");
    w.pod(dt_);
    w.vec(width_);
    return w.bytes();
}

void GlottalWidth::load_state(const std::string& state) {
    StateReader r(state, "glottal_width/1", "glottal_width");
    dt_ = r.pod<double>();
    width_ = r.vec<double>();
    r.done();
}

}  // namespace vfsim::post
