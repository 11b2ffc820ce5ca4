// Tests of the sound postprocessor's parts: the windowed-sinc resampler against exact sines
// (pass band) and its stop band, the frame count, the autocorrelation f0, and a WAV written
// with libsndfile read back with libsndfile (rate, frames, samples).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <sndfile.h>

#include "resample.hpp"
#include "sound.hpp"

using namespace vfsim::post;

namespace {
const double pi = std::numbers::pi;
constexpr double dt = 1.25e-5;  // the paper's step: 80 kHz

std::vector<double> sine(double f, int n) {
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = std::sin(2 * pi * f * i * dt);
    return x;
}
}  // namespace

TEST_CASE("resampling 80 kHz -> 44.1 kHz: pass band exact to 1e-4, 30 kHz suppressed, frame count") {
    const int n = 8001;  // 0.1 s
    for (double f : {440.0, 5000.0, 15000.0}) {
        const std::vector<double> y = resample(sine(f, n), dt, 44100);
        CHECK(y.size() == static_cast<size_t>(std::floor(0.1 * 44100)) + 1);
        double worst = 0;
        for (size_t j = 100; j + 100 < y.size(); ++j)  // away from the record's ends (kernel half-width 0.8 ms)
            worst = std::max(worst, std::abs(y[j] - std::sin(2 * pi * f * j / 44100.0)));
        INFO(f << " Hz: max error " << worst);
        CHECK(worst < 1e-4);
    }
    const std::vector<double> alias = resample(sine(30000.0, n), dt, 44100);
    double peak = 0;
    for (size_t j = 100; j + 100 < alias.size(); ++j) peak = std::max(peak, std::abs(alias[j]));
    INFO("30 kHz (above the output Nyquist 22.05 kHz): peak " << peak);
    CHECK(peak < 1e-3);
    CHECK(resample(sine(440, n), dt, 48000).size() == 4801);
}

TEST_CASE("autocorrelation f0 of a glottal-like pulse train, and none for noise-free silence") {
    const double f0 = 123.4;
    std::vector<double> x(20000);
    for (size_t i = 0; i < x.size(); ++i) {
        const double ph = std::fmod(i * dt * f0, 1.0);
        x[i] = ph < 0.6 ? std::sin(pi * ph / 0.6) * std::sin(pi * ph / 0.6) : 0.0;  // open 60 %, closed 40 %
        x[i] += 0.3 * std::exp(-ph / 0.2) * std::sin(2 * pi * 700 * ph / f0);       // a formant ringing per pulse
    }
    double corr = 0;
    const double f = autocorrelation_f0(x, dt, 50, 1000, &corr);
    INFO("f0 = " << f << ", r = " << corr);
    CHECK(f == Approx(f0).epsilon(2e-3));
    CHECK(corr > 0.99);
    // alternate cycles 10 % larger (a period-2 fold): r(2T) > r(T), the period T is still taken
    std::vector<double> alt(x);
    for (size_t i = 0; i < alt.size(); ++i)
        if (static_cast<long>(std::floor(i * dt * f0)) % 2) alt[i] *= 1.1;
    CHECK(autocorrelation_f0(alt, dt, 50, 1000) == Approx(f0).epsilon(2e-3));
    CHECK(std::isnan(autocorrelation_f0(std::vector<double>(20000, 0.0), dt, 50, 1000)));
}

TEST_CASE("write_wav: libsndfile reads back the rate, the frame count and the samples") {
    const std::string file = "test_sound_out.wav";
    std::vector<double> x(4410);
    for (size_t i = 0; i < x.size(); ++i) x[i] = 0.05 * std::sin(2 * pi * 200 * i / 44100.0);
    write_wav(file, x, 44100, 2.0);
    SF_INFO info{};
    SNDFILE* f = sf_open(file.c_str(), SFM_READ, &info);
    REQUIRE(f != nullptr);
    CHECK(info.samplerate == 44100);
    CHECK(info.channels == 1);
    CHECK(info.frames == 4410);
    CHECK((info.format & SF_FORMAT_TYPEMASK) == SF_FORMAT_WAV);
    CHECK((info.format & SF_FORMAT_SUBMASK) == SF_FORMAT_FLOAT);
    std::vector<double> y(4410);
    sf_command(f, SFC_SET_NORM_DOUBLE, nullptr, SF_FALSE);
    CHECK(sf_read_double(f, y.data(), 4410) == 4410);
    sf_close(f);
    double worst = 0;
    for (size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(y[i] - 2.0 * x[i]));
    CHECK(worst < 1e-7);  // float samples
    std::remove(file.c_str());
}
