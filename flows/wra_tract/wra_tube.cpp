// The wave-reflection analog of wra_tube.hpp (physics-spec-models §3.3, steps 1–5).
#include "wra_tube.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <vfsim/error.hpp>

namespace vfsim::acoustics {

WraTube::WraTube(const TubeParameters& p) : area_(p.area), gamma_(p.loss), lips_(p.lips) {
    n_ = static_cast<int>(p.area.size());
    std::ostringstream why;
    if (n_ < 2 || n_ % 2 != 0) why << "the section count N = " << n_ << " must be even and >= 2. ";
    for (int k = 0; k < n_; ++k)
        if (!(p.area[k] > 0) || !std::isfinite(p.area[k])) {
            why << "area of section " << k << " = " << p.area[k] << " m^2 must be finite and > 0. ";
            break;
        }
    if (!(p.sound_speed > 0) || !std::isfinite(p.sound_speed))
        why << "sound_speed = " << p.sound_speed << " m/s must be finite and > 0. ";
    if (!(p.rho > 0) || !std::isfinite(p.rho)) why << "rho = " << p.rho << " kg/m^3 must be finite and > 0. ";
    if (!(p.dt > 0) || !std::isfinite(p.dt)) why << "dt = " << p.dt << " s must be finite and > 0. ";
    if (!(p.loss > 0 && p.loss <= 1)) why << "loss = " << p.loss << " must be in (0, 1]. ";
    if (!(p.lip_prewarp_hz >= 0) || (p.dt > 0 && !(p.lip_prewarp_hz < 0.5 / p.dt)))
        why << "lip_prewarp_hz = " << p.lip_prewarp_hz << " Hz must be in [0, 1/(2 dt)) = [0, " << 0.5 / p.dt
            << ") Hz. ";
    if (!why.str().empty()) throw Error("wra_tract: " + why.str());
    m_ = n_ / 2;
    z_.resize(n_);
    for (int k = 0; k < n_; ++k) z_[k] = p.rho * p.sound_speed / area_[k];
    r_.assign(n_, 0.0);
    for (int j = 1; j < n_; ++j) r_[j] = (area_[j - 1] - area_[j]) / (area_[j - 1] + area_[j]);
    const double pi = std::numbers::pi;
    const double a = std::sqrt(area_[n_ - 1] / pi);  // piston radius (m)
    rr_ = 128.0 / (9.0 * pi * pi);
    const double w = 2 * pi * p.lip_prewarp_hz;
    const double K = p.lip_prewarp_hz > 0 ? w / std::tan(w * p.dt / 2) : 2.0 / p.dt;  // s ≈ K(1−z⁻¹)/(1+z⁻¹)
    lam_ = K * 8.0 * a / (3.0 * pi * p.sound_speed);
    d_ = rr_ + lam_ + rr_ * lam_;
    length_ = n_ * p.sound_speed * p.dt / 2;
    fin_.assign(m_ + 1, 0.0), bin_.assign(m_ + 1, 0.0), fout_.assign(m_ + 1, 0.0), bout_.assign(m_ + 1, 0.0);
    F_.assign(m_, 0.0), B_.assign(m_, 0.0);
}

double WraTube::length() const { return length_; }

double WraTube::next_back_pressure() const {
    // B_0 of the odd junction 1 (step 1) becomes b_in_0 of the next level (step 2).
    const double phi = gamma_ * fout_[0], psi = gamma_ * bout_[1], r = r_[1];
    return 2.0 * gamma_ * (r * phi + (1 - r) * psi);
}

void WraTube::step(double u_glottis) {
    const double g = gamma_;
    // 1. odd junctions 2k+1, between sections 2k and 2k+1
    for (int k = 0; k < m_; ++k) {
        const double phi = g * fout_[k], psi = g * bout_[k + 1], r = r_[2 * k + 1];
        F_[k] = (1 + r) * phi - r * psi;
        B_[k] = r * phi + (1 - r) * psi;
    }
    // 2. carry to the even junctions
    fin_[0] = 0;
    for (int m = 1; m <= m_; ++m) fin_[m] = F_[m - 1];
    for (int m = 0; m < m_; ++m) bin_[m] = B_[m];
    bin_[m_] = 0;
    // 3. interior even junctions 2m, between sections 2m−1 and 2m
    for (int m = 1; m < m_; ++m) {
        const double phi = g * fin_[m], psi = g * bin_[m], r = r_[2 * m];
        fout_[m] = (1 + r) * phi - r * psi;
        bout_[m] = r * phi + (1 - r) * psi;
    }
    // 4. glottis: ideal volume-velocity source, reflection +1
    const double psi0 = g * bin_[0];
    fout_[0] = z_[0] * u_glottis + psi0;
    bout_[0] = fout_[0] + psi0;
    p_g_ = bout_[0];
    // 5. lips
    const double phi = g * fin_[m_];
    switch (lips_) {
        case LipLoad::rl: {
            const double R = rr_, L = lam_;
            bout_[m_] = ((R * L - R - L) * phi + (L - R - R * L) * phi_prev_ + (L - R + R * L) * bout_[m_]) / d_;
            p_l_ = ((L - R + R * L) * p_l_ + 2 * R * L * (phi - phi_prev_)) / d_;
            break;
        }
        case LipLoad::closed:
            bout_[m_] = phi;
            p_l_ = 2 * phi;
            break;
        case LipLoad::open:
            bout_[m_] = -phi;
            p_l_ = 0;
            break;
    }
    fout_[m_] = p_l_;
    phi_prev_ = phi;
}

double WraTube::lip_flow() const { return (phi_prev_ - bout_[m_]) / z_[n_ - 1]; }

double WraTube::wave_power() const {
    double w = 0;
    for (int m = 0; m < m_; ++m) w += fout_[m] * fout_[m] / z_[2 * m];
    for (int m = 1; m <= m_; ++m) w += bout_[m] * bout_[m] / z_[2 * m - 1];
    return w;
}

std::vector<double> WraTube::state() const {
    std::vector<double> s;
    s.reserve(4 * (m_ + 1) + 3);
    for (const auto* v : {&fin_, &bin_, &fout_, &bout_}) s.insert(s.end(), v->begin(), v->end());
    s.push_back(phi_prev_), s.push_back(p_l_), s.push_back(p_g_);
    return s;
}

void WraTube::set_state(const std::vector<double>& s) {
    const std::size_t want = 4 * static_cast<std::size_t>(m_ + 1) + 3;
    if (s.size() != want)
        throw Error("wra_tract: a checkpointed tract state of " + std::to_string(s.size()) + " values, expected " +
                    std::to_string(want) + " (another section count?)");
    auto it = s.begin();
    for (auto* v : {&fin_, &bin_, &fout_, &bout_}) {
        std::copy(it, it + static_cast<long>(v->size()), v->begin());
        it += static_cast<long>(v->size());
    }
    phi_prev_ = *it++, p_l_ = *it++, p_g_ = *it++;
}

std::vector<double> story_neutral_areas() {
    static const double d_cm[44] = {0.636, 0.561, 0.561, 0.550, 0.598, 0.895, 1.187, 1.417, 1.380, 1.273, 1.340,
                                    1.399, 1.433, 1.506, 1.493, 1.473, 1.499, 1.529, 1.567, 1.601, 1.591, 1.547,
                                    1.570, 1.546, 1.532, 1.496, 1.429, 1.425, 1.496, 1.608, 1.668, 1.757, 1.842,
                                    1.983, 2.073, 2.123, 2.194, 2.175, 2.009, 1.785, 1.675, 1.539, 1.405, 1.312};
    std::vector<double> a(44);
    for (int k = 0; k < 44; ++k) {
        const double d = d_cm[k] * 1e-2;
        a[k] = std::numbers::pi * d * d / 4;
    }
    return a;
}

std::vector<double> resample_sections(const std::vector<double>& area, int n) {
    const int m = static_cast<int>(area.size());
    std::vector<double> out(n);
    for (int k = 0; k < n; ++k) {
        const double mid = (k + 0.5) / n;  // fraction of the length
        out[k] = area[std::min(m - 1, static_cast<int>(std::floor(mid * m)))];
    }
    return out;
}

std::vector<double> resample_table(const std::vector<double>& x, const std::vector<double>& area, double length,
                                   int n) {
    std::vector<double> out(n);
    for (int k = 0; k < n; ++k) {
        const double s = (k + 0.5) * length / n;
        if (s <= x.front()) {
            out[k] = area.front();
        } else if (s >= x.back()) {
            out[k] = area.back();
        } else {
            const auto j = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), s) - x.begin());
            const double w = (s - x[j - 1]) / (x[j] - x[j - 1]);
            out[k] = area[j - 1] + w * (area[j] - area[j - 1]);  // exact where the two are equal
        }
    }
    return out;
}

}  // namespace vfsim::acoustics
