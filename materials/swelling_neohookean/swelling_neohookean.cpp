// Swelling compressible neo-Hookean law; the physics is written out in swelling_neohookean.hpp:
//   F_e = v^(−1/3) F,  C_e = v^(−2/3) C,  J_e = J/v,  W = v m(v) ψ(C_e),
//   ψ = μ/2 (tr C_e − 3 − 2 ln J_e) + λ/2 (ln J_e)²,
//   S = c_v [μ(I − C_e⁻¹) + λ ln J_e C_e⁻¹],  c_v = m(v) v^(1/3),
//   C = c_v v^(−2/3) [λ C_e⁻¹⊗C_e⁻¹ + 2(μ − λ ln J_e) 𝕀_{C_e⁻¹}],  v → v_eff = 1 + ℓ(v − 1).
#include "swelling_neohookean.hpp"

#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

#include "../common/isotropic.hpp"

namespace vfsim::laws {

void neo_hookean_stress(double lambda, double mu, const Mat3& Ci, double log_J_e, Mat3& S_e, Tensor4* tangent) {
    S_e = mu * (Mat3::Identity() - Ci) + (lambda * log_J_e) * Ci;
    if (!tangent) return;
    // 𝒞_IJKL = λ Ci_IJ Ci_KL + (μ − λ ln J_e)(Ci_IK Ci_JL + Ci_IL Ci_JK)
    const double g = mu - lambda * log_J_e;
    for (int I = 0; I < 3; ++I)
        for (int J = 0; J < 3; ++J)
            for (int K = 0; K < 3; ++K)
                for (int L = 0; L < 3; ++L)
                    (*tangent)(3 * I + J, 3 * K + L) =
                        lambda * Ci(I, J) * Ci(K, L) + g * (Ci(I, K) * Ci(J, L) + Ci(I, L) * Ci(J, K));
}

SwellingNeoHookean::SwellingNeoHookean(const SwellingNeoHookeanParameters& p)
    : lambda_(lame_lambda(p.E, p.nu)),
      mu_(lame_mu(p.E, p.nu)),
      rho_(p.rho),
      rho_v_(p.rho_v),
      v_(p.v),
      m_slope_(p.m_slope),
      law_(p.stiffness_law) {
    std::ostringstream why;
    if (!(p.E > 0) || !std::isfinite(p.E)) why << "E = " << p.E << " Pa must be finite and > 0. ";
    if (!(p.nu > -1 && p.nu < 0.5)) why << "nu = " << p.nu << " must lie in (-1, 0.5). ";
    if (!(p.v > 0) || !std::isfinite(p.v)) why << "v = " << p.v << " must be finite and > 0. ";
    if (!std::isfinite(p.m_slope)) why << "m_slope = " << p.m_slope << " must be finite. ";
    const double c_full = stiffness_factor(p.v, p.m_slope, p.stiffness_law);
    if (!(c_full > 0))
        why << "the stiffness factor c_v = " << c_full << " at v = " << p.v << ", m_slope = " << p.m_slope << " ("
            << to_string(p.stiffness_law) << " law) must be > 0 (for the linear law m_slope*(v-1) > -1). ";
    if (!(current_density() > 0))
        why << "the swollen density rho + (v-1)*rho_v = " << current_density() << " kg/m^3 must be > 0. ";
    if (!why.str().empty()) throw Error("swelling_neohookean: " + why.str());
}

Status SwellingNeoHookean::stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept {
    if (!p.F.allFinite() || !std::isfinite(p.eigen_load)) return Status::inadmissible;
    const double J = p.F.determinant();
    if (!(J > 0)) return Status::inadmissible;
    if (p.eigen_load < 0.0 || p.eigen_load > 1.0) return Status::failed;  // caller's contract

    const double v = effective_swelling(v_, p.eigen_load);
    const double cr = std::cbrt(v);
    const double a = 1.0 / (cr * cr);  // v^(−2/3)
    const double c_v = stiffness_factor(v, m_slope_, law_);

    // C_e⁻¹ = a⁻¹ F⁻¹F⁻ᵀ, symmetrised so that S and C are symmetric bit for bit (the
    // vectorised product need not sum the IJ and JI entries in the same order).
    const Mat3 Fi = p.F.inverse();
    const Mat3 FiFiT = Fi * Fi.transpose();
    const Mat3 Ci = (0.5 / a) * (FiFiT + FiFiT.transpose());
    const double log_J_e = std::log(J) - std::log(v);
    Mat3 S_e;
    neo_hookean_stress(lambda_, mu_, Ci, log_J_e, S_e, C);
    S = c_v * S_e;
    if (C) *C *= c_v * a;
    return Status::ok;
}

}  // namespace vfsim::laws
