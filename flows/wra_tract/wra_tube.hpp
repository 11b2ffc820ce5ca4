#pragma once
/// @file wra_tube.hpp
/// The wave-reflection analog (Kelly–Lochbaum) of a vocal tract, physics-spec-models §3, in SI.
///
/// N cylindrical sections k = 0…N−1 (N even) from the glottis to the lips, each of length
/// Δ = L/N, area A_k (m²), impedance Z_k = ρc/A_k (Pa·s/m³) and amplitude factor γ_k per
/// traversal (1: lossless). A wave crosses one section in Δt/2, so Δt = 2L/(Nc): one time step
/// takes a wave through an odd junction (between sections 2k, 2k+1) to the next even junction.
/// The state lives at the even junctions E_m (m = 0…M, M = N/2): four partial pressures each
/// (Pa), f_in/b_in arriving and b_out/f_out leaving. Scattering at a junction with
/// r = (A_left − A_right)/(A_left + A_right) (pressure waves): F = (1+r)φ − rψ, B = rφ + (1−r)ψ.
///
/// Glottis (E_0): ideal volume-velocity source U_g (m³/s), reflection +1:
///     f_out_0 = Z_0 U_g + γ_0 b_in_0,   p_g = Z_0 U_g + 2γ_0 b_in_0           (Pa)
/// Lips (E_M), `LipLoad::rl`: Flanagan's piston in a baffle, a parallel R–L load of
/// R = ℛZ_{N−1}, L = 8a/(3πc)·Z_{N−1}, a = √(A_{N−1}/π), ℛ = 128/(9π²), discretised by the
/// bilinear transform s → K(1−z⁻¹)/(1+z⁻¹) with the reference's K = 2/Δt (spec §3.3 step 5),
/// or pre-warped at a frequency f_w: K = ω_w / tan(ω_w Δt/2), ω_w = 2πf_w, which makes the
/// discrete load exact at f_w instead of at 0 (the bilinear transform maps the analog frequency
/// (2/Δt)tan(ωΔt/2) to ω, so the lip inductance is seen too large by tan(x)/x, x = ωΔt/2:
/// 2.3 % at 3.3 kHz at 43.2 kHz). With φ = γ_{N−1} f_in_M and φ' its previous value
/// (attenuated too: the spec's recommended form, so p_L = φ + b_out_M holds exactly for every
/// γ), Λ = K·8a/(3πc), D = ℛ + Λ + ℛΛ:
///     b_out_M = [(ℛΛ−ℛ−Λ)φ + (Λ−ℛ−ℛΛ)φ' + (Λ−ℛ+ℛΛ) b_out_M'] / D
///     p_L     = [(Λ−ℛ+ℛΛ) p_L' + 2ℛΛ(φ − φ')] / D                              (Pa)
/// `LipLoad::closed` reflects +1 (p_L = 2φ), `LipLoad::open` −1 (p_L = 0, ℛ = 0).
/// Lip volume velocity U_L = (φ − b_out_M)/Z_{N−1} (m³/s).
///
/// Energy: with lossless sections (γ = 1), closed lips and U_g = 0 every scattering conserves
/// wave power (Σ p²/Z in = Σ p²/Z out), so wave_power() is the same at every step to round-off.
#include <string>
#include <vector>

namespace vfsim::acoustics {

enum class LipLoad { rl, closed, open };

struct TubeParameters {
    std::vector<double> area;  ///< A_k (m²), N entries, N even, glottis first
    double sound_speed = 343;  ///< c (m/s)
    double rho = 1.2;          ///< ρ (kg/m³)
    double dt = 0;             ///< Δt (s) = 2L/(Nc); L = N c Δt / 2
    double loss = 1;           ///< γ, the same for every section, (0, 1]
    LipLoad lips = LipLoad::rl;
    /// f_w (Hz) of the R–L lips' pre-warped bilinear transform, in (0, 1/(2Δt)); 0: the
    /// reference's K = 2/Δt (exact at 0 Hz).
    double lip_prewarp_hz = 0;
};

class WraTube {
public:
    /// Throws vfsim::Error on an odd or zero N, a non-positive area, c, ρ, Δt or γ ∉ (0, 1].
    explicit WraTube(const TubeParameters& p);

    int sections() const { return n_; }
    double length() const;                           ///< L = N c Δt / 2 (m)
    double impedance(int k) const { return z_[k]; }  ///< Z_k (Pa·s/m³)

    /// The part of the next glottal pressure that the next source does not change:
    /// P_b = 2γ_0 b_in_0 of the next step (Pa), so p_g(next) = Z_0 U_g(next) + P_b.
    double next_back_pressure() const;
    /// Advance one Δt with the glottal volume velocity U_g (m³/s) of the new level.
    void step(double u_glottis);

    double glottal_pressure() const { return p_g_; }  ///< p_g (Pa)
    double lip_pressure() const { return p_l_; }      ///< p_L (Pa)
    double lip_flow() const;                          ///< U_L (m³/s)
    /// W = Σ_{m<M} f_out_m²/Z_{2m} + Σ_{m≥1} b_out_m²/Z_{2m−1} (W): the power of the waves that
    /// leave the even junctions into the sections; the acoustic energy in transit is W·Δt/2 (J).
    double wave_power() const;

    /// Checkpoint: the state as raw doubles (bit for bit), and back.
    std::vector<double> state() const;
    void set_state(const std::vector<double>& s);  ///< throws vfsim::Error on a wrong size

private:
    int n_ = 0, m_ = 0;
    std::vector<double> area_, z_, r_;  ///< r_[j]: reflection coefficient of junction j = 1…N−1
    double gamma_ = 1, length_ = 0;
    LipLoad lips_;
    double rr_ = 0, lam_ = 0, d_ = 1;  ///< ℛ, Λ, D of the lip load
    // state (Pa): per even junction
    std::vector<double> fin_, bin_, fout_, bout_;
    double phi_prev_ = 0;  ///< γ f_in_M of the previous step
    double p_l_ = 0, p_g_ = 0;
    std::vector<double> F_, B_;  ///< odd-junction scratch
};

/// Story's neutral-vowel area function (spec §3.4): 44 sections, glottis → lips, A_k = πd_k²/4
/// (m²), d_k in the spec's centimetres converted to metres.
std::vector<double> story_neutral_areas();
/// Resample a piecewise-constant area function given on sections of equal length (any count) to
/// N sections of equal length over the same tube: section k takes the value at its midpoint.
std::vector<double> resample_sections(const std::vector<double>& area, int n);
/// Resample a table of (distance from the glottis x_i (m), area A_i (m²)), x increasing, to N
/// sections over [0, L]: linear interpolation at each section midpoint, constant beyond the ends.
std::vector<double> resample_table(const std::vector<double>& x, const std::vector<double>& area, double length, int n);

}  // namespace vfsim::acoustics
