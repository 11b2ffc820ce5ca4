// The tract coupling of wra_tract.hpp: the glottal flow in, the tract's pressures out.
#include "wra_tract.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>

#include <vfsim/error.hpp>

namespace vfsim::acoustics {

namespace {
constexpr const char* state_tag = "wra_tract/1";
}

void read_area_table(const std::string& file, const std::string& key, std::vector<double>& x,
                     std::vector<double>& area) {
    std::ifstream in(file);
    if (!in) throw Error("wra_tract: " + key + " = \"" + file + "\": cannot open the file");
    x.clear(), area.clear();
    std::string line;
    int n = 0;
    bool header_allowed = true;
    while (std::getline(in, line)) {
        ++n;
        const auto at = [&] { return "wra_tract: " + key + " = \"" + file + "\" line " + std::to_string(n) + ": "; };
        if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
        if (line.find_first_not_of(" \t\r,") == std::string::npos) continue;
        for (char& c : line)
            if (c == ',' || c == ';' || c == '\t') c = ' ';
        std::istringstream s(line);
        double xi = 0, ai = 0;
        std::string rest;
        if (!(s >> xi >> ai)) {
            if (header_allowed && x.empty()) {
                header_allowed = false;
                continue;
            }
            throw Error(at() + "expected two numbers: distance from the glottis (m), area (m^2)");
        }
        if (s >> rest) throw Error(at() + "more than two columns ('" + rest + "')");
        if (!std::isfinite(xi) || xi < 0) throw Error(at() + "distance " + std::to_string(xi) + " m must be >= 0");
        if (!std::isfinite(ai) || !(ai > 0)) throw Error(at() + "area " + std::to_string(ai) + " m^2 must be > 0");
        if (!x.empty() && !(xi > x.back()))
            throw Error(at() + "distances must increase (" + std::to_string(xi) + " after " + std::to_string(x.back()) +
                        " m)");
        x.push_back(xi), area.push_back(ai);
        header_allowed = false;
    }
    if (x.size() < 2)
        throw Error("wra_tract: " + key + " = \"" + file + "\": " + std::to_string(x.size()) +
                    " rows; an area table needs at least 2 (x_m, area_m2)");
}

std::string section_count_refusal(double length, double sound_speed, double dt) {
    const double n_real = 2 * length / (sound_speed * dt);
    const double n = std::round(n_real);
    const bool even = std::fmod(n, 2.0) == 0;
    if (std::abs(n_real - n) <= 1e-9 * n && n >= 2 && even && n < 1e6) return {};
    // nearest even section counts and the lengths that would give them exactly
    const double lo = std::max(2.0, 2 * std::floor(n_real / 2)), hi = lo + 2;
    std::ostringstream s;
    s.precision(10);
    s << "the tract needs N = 2 length/(sound_speed · dt) sections, an even integer (a wave crosses one "
         "section in dt/2); length = "
      << length << " m, sound_speed = " << sound_speed << " m/s and [time] dt = " << dt << " s give N = " << n_real
      << ". Use e.g. length = " << lo * sound_speed * dt / 2 << " m (N = " << lo
      << ") or length = " << hi * sound_speed * dt / 2 << " m (N = " << hi << "), or change sound_speed or dt";
    return s.str();
}

int section_count(double length, double sound_speed, double dt) {
    const std::string why = section_count_refusal(length, sound_speed, dt);
    if (!why.empty()) throw Error("wra_tract: " + why);
    return static_cast<int>(std::round(2 * length / (sound_speed * dt)));
}

TimeStepRefusal WraTract::check_time_step(double dt) const noexcept {
    try {
        if (par_.lips == LipLoad::rl && !(par_.lip_prewarp_hz < 0.5 / dt)) {
            std::ostringstream s;
            s.precision(10);
            s << "the pre-warping frequency " << par_.lip_prewarp_hz << " Hz must be below the Nyquist frequency "
              << 0.5 / dt << " Hz of [time] dt = " << dt << " s";
            return {"lip_prewarp_hz", s.str()};
        }
        return {"length", section_count_refusal(par_.length, par_.sound_speed, dt)};
    } catch (...) {  // only std::bad_alloc of the message
        return {"length", "the section count could not be checked"};
    }
}

WraTract::WraTract(TractParameters p) : par_(std::move(p)) {
    std::ostringstream why;
    const auto positive = [&](double v, const char* key, const char* unit) {
        if (!(v > 0) || !std::isfinite(v)) why << key << " = " << v << " " << unit << " must be finite and > 0. ";
    };
    positive(par_.depth, "depth", "m");
    positive(par_.length, "length", "m");
    positive(par_.sound_speed, "sound_speed", "m/s");
    positive(par_.rho, "rho", "kg/m^3");
    positive(par_.area_m2, "area_m2", "m^2");
    positive(par_.distance, "distance", "m");
    if (!(par_.loss > 0 && par_.loss <= 1)) why << "loss = " << par_.loss << " must be in (0, 1]. ";
    if (!(par_.lip_prewarp_hz >= 0) || !std::isfinite(par_.lip_prewarp_hz))
        why << "lip_prewarp_hz = " << par_.lip_prewarp_hz << " Hz must be finite and >= 0. ";
    if (par_.area == AreaFunction::table && par_.table_x.size() < 2) why << "the area table has < 2 rows. ";
    if (!why.str().empty()) throw Error("wra_tract: " + why.str());
}

SignalList WraTract::signals() const {
    return {{"tract_p_glottis_pa", "Pa", "pressure at the glottal end of the tract p_g (the supraglottal pressure)"},
            {"tract_p_back_pa", "Pa", "P_b of the next level: p_g(next) = depth·Z_0·q(next) + P_b"},
            {"tract_impedance_pa_s_m2", "Pa*s/m^2", "depth·Z_0 = depth·ρc/A_0, the tract's load per unit depth"},
            {"tract_p_lips_pa", "Pa", "pressure at the lip end of the last section p_L"},
            {"tract_u_lips_m3_s", "m^3/s", "lip volume velocity U_L"},
            {"tract_p_radiated_pa", "Pa", "radiated pressure ρ/(2πr)·dU_L/dt at the distance r on the axis"}};
}

SignalList WraTract::constants() const {
    return {{"tract_sections", "1", "section count N = 2L/(cΔt)"}, {"tract_length_m", "m", "tract length L"}};
}

void WraTract::setup(const CouplingSurface& s, Results& r) {
    const int n = section_count(par_.length, par_.sound_speed, s.dt);
    switch (par_.area) {
        case AreaFunction::uniform: areas_.assign(n, par_.area_m2); break;
        case AreaFunction::story_neutral: areas_ = resample_sections(story_neutral_areas(), n); break;
        case AreaFunction::table: areas_ = resample_table(par_.table_x, par_.table_area, par_.length, n); break;
    }
    TubeParameters tp;
    tp.area = areas_;
    tp.sound_speed = par_.sound_speed;
    tp.rho = par_.rho;
    tp.dt = s.dt;
    tp.loss = par_.loss;
    tp.lips = par_.lips;
    tp.lip_prewarp_hz = par_.lip_prewarp_hz;
    tube_.emplace(tp);
    trial_ = tube_;
    dt_ = s.dt;
    u_lips_prev_ = trial_u_prev_ = 0;
    r.scalar("tract_sections", n);
    r.scalar("tract_length_m", tube_->length());
}

void WraTract::publish(const WraTube& t, double u_lips_prev, double dt, double* out) const {
    out[0] = t.glottal_pressure();
    out[1] = t.next_back_pressure();
    out[2] = par_.depth * t.impedance(0);
    out[3] = t.lip_pressure();
    out[4] = t.lip_flow();
    out[5] = dt > 0 ? par_.rho / (2 * std::numbers::pi * par_.distance) * (t.lip_flow() - u_lips_prev) / dt : 0.0;
}

Status WraTract::start(const CouplingStep&, CouplingOutput& out) noexcept {
    if (!tube_) return Status::failed;
    publish(*tube_, u_lips_prev_, 0.0, out.signals);
    return Status::ok;
}

Status WraTract::evaluate(const CouplingStep& in, CouplingOutput& out) noexcept {
    if (!tube_) return Status::failed;
    const double q = in.inputs[0];
    if (!std::isfinite(q)) return Status::inadmissible;
    *trial_ = *tube_;
    trial_u_prev_ = tube_->lip_flow();
    trial_->step(par_.depth * q);
    publish(*trial_, trial_u_prev_, dt_, out.signals);
    return Status::ok;
}

void WraTract::commit() noexcept {
    if (!tube_) return;
    *tube_ = *trial_;
    u_lips_prev_ = trial_u_prev_;
}

void WraTract::discard() noexcept {
    if (!tube_) return;
    *trial_ = *tube_;
    trial_u_prev_ = u_lips_prev_;
}

std::string WraTract::save_state() const {
    std::vector<double> s = tube_ ? tube_->state() : std::vector<double>{};
    s.push_back(u_lips_prev_);
    std::string out(state_tag);
    out.push_back('\0');
    out.append(reinterpret_cast<const char*>(s.data()), s.size() * sizeof(double));
    return out;
}

void WraTract::load_state(const std::string& state) {
    const std::string tag(state_tag);
    if (state.size() < tag.size() + 1 || state.compare(0, tag.size(), tag) != 0 || state[tag.size()] != '\0')
        throw Error("wra_tract: cannot restart: the checkpoint holds no wra_tract state");
    const std::size_t bytes = state.size() - tag.size() - 1;
    if (bytes % sizeof(double) != 0 || bytes < sizeof(double) || !tube_)
        throw Error("wra_tract: cannot restart: a tract state of " + std::to_string(bytes) + " bytes");
    std::vector<double> s(bytes / sizeof(double));
    std::memcpy(s.data(), state.data() + tag.size() + 1, bytes);
    u_lips_prev_ = trial_u_prev_ = s.back();
    s.pop_back();
    tube_->set_state(s);
    *trial_ = *tube_;
}

}  // namespace vfsim::acoustics
