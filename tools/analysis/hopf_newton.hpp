#pragma once
// Newton on the Hopf conditions (models spec §4.5): the subglottal pressure p* where an
// eigenvalue λ = iω of the fold–flow system linearised about its flow-loaded equilibrium lies
// on the imaginary axis,
//   T(λ; p) φ = 0,   T(λ; p) = K_c(u(p); p) + λ C(u(p)) + λ² M,   cᴴφ = 1,   Re λ = 0,
// with u(p) the equilibrium R_static(u; p(u)) = 0. It is the Griewank–Reddien system with the
// equilibrium equation solved exactly at every iterate (a nested Newton), so the unknowns left
// are (φ, λ, p):
//   1. at p_k: the equilibrium (Newton continued from the previous one), the linearisation, the
//      least stable eigenpair (Arnoldi), refined by Newton on the bordered system
//        [T(λ)  T_λ φ] [δφ]     [T(λ) φ  ]
//        [cᴴ      0  ] [δλ] = − [cᴴφ − 1 ],   T_λ = C + 2λM,  c = φ (unit norm)
//      to round-off;
//   2. dλ/dp from the same bordered matrix with the right side [−T_p φ; 0], where
//      T_p = dK_c/dp + λ dC/dp is the total derivative along the equilibrium branch (central
//      differences over p_k ± δ, δ = rel_step·p_k: the second derivatives of the laws the
//      direct method needs are not in the ABI);
//   3. p_{k+1} = p_k − Re λ / Re(dλ/dp).
// Converges quadratically until the O(δ²) error of T_p (≈ 1e-6 relative) makes the last steps
// linear with that factor. Complex sparse LU (Eigen::SparseLU) on the reduced unknowns.
#include <functional>
#include <string>
#include <vector>

#include "analysis/stability_solver.hpp"
#include "run/model.hpp"

namespace vfsim::analysis {

/// The model of one subglottal pressure (Pa), with its couplings set up on the static state.
using ModelAtPressure = std::function<Model&(double p_sub)>;

struct HopfSettings {
    int max_iterations = 10;
    double rel_step = 1e-3;   ///< δ / p of the central difference of T in p (1)
    double tolerance = 1e-9;  ///< stop when |Δp| ≤ tolerance · p (1)
    StabilitySettings stability;
};

/// One Newton iterate.
struct HopfIterate {
    double p_sub = 0;         ///< Pa
    double growth_rate = 0;   ///< Re λ (1/s)
    double frequency_hz = 0;  ///< |Im λ| / 2π (Hz)
    double slope = 0;         ///< Re dλ/dp (1/(s·Pa))
    double step = 0;          ///< Δp = −Re λ / Re dλ/dp (Pa)
    int equilibrium_iterations = 0;
};

struct HopfResult {
    bool converged = false;
    std::string failure;
    std::vector<HopfIterate> iterates;
    double p_onset = 0;     ///< Pa
    double f_onset_hz = 0;  ///< Hz
    Vector u_onset;         ///< the equilibrium at the last iterate (m)
};

/// Newton from p0 inside the bracket [p_lo, p_hi] (an iterate outside it is a failure: the
/// caller falls back to the bracket); `u` is the equilibrium to continue from.
HopfResult hopf_newton(const ModelAtPressure& model_at, const Vector& u_static, Vector u, double p0, double p_lo,
                       double p_hi, const HopfSettings& s);

}  // namespace vfsim::analysis
