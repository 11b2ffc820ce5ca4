// Kaiser-windowed sinc resampling (resample.hpp).
#include "resample.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vfsim::post {

namespace {
/// Modified Bessel function I₀ by its power series (converges for every argument used, β ≤ 20).
double bessel_i0(double x) {
    double sum = 1, term = 1;
    const double q = x * x / 4;
    for (int k = 1; k < 200 && term > 1e-17 * sum; ++k) {
        term *= q / (static_cast<double>(k) * k);
        sum += term;
    }
    return sum;
}
}  // namespace

std::vector<double> resample(const std::vector<double>& x, double dt_in, double rate_out, const ResampleFilter& f) {
    if (x.empty()) return {};
    const double pi = std::numbers::pi;
    const double rate_in = 1 / dt_in;
    const double fc = f.cutoff * std::min(rate_in, rate_out) / 2;
    const double T = f.zero_crossings / (2 * fc);
    const double i0b = bessel_i0(f.beta);
    const long M = static_cast<long>(x.size());
    const double duration = (M - 1) * dt_in;
    const long J = static_cast<long>(std::floor(duration * rate_out + 1e-9)) + 1;
    std::vector<double> y(static_cast<size_t>(J), 0.0);
    for (long j = 0; j < J; ++j) {
        const double t = j / rate_out;
        const long lo = std::max(0L, static_cast<long>(std::ceil((t - T) / dt_in)));
        const long hi = std::min(M - 1, static_cast<long>(std::floor((t + T) / dt_in)));
        double s = 0;
        for (long n = lo; n <= hi; ++n) {
            const double tau = t - n * dt_in;
            const double u = tau / T;
            if (u <= -1 || u >= 1) continue;
            const double arg = 2 * fc * tau;
            const double sinc = arg == 0 ? 1.0 : std::sin(pi * arg) / (pi * arg);
            s += x[n] * 2 * fc * sinc * bessel_i0(f.beta * std::sqrt(1 - u * u)) / i0b;
        }
        y[j] = s * dt_in;
    }
    return y;
}

}  // namespace vfsim::post
