#pragma once
// Eigenvalues of the linearised fold–flow system M δü + C δu̇ + K_c δu = 0 with δu ~ e^{ωt}:
// (K_c + ωC + ω²M) ζ = 0. In first-order form with z = (ζ, ωζ), A z = ω B z,
// A = [[0, I], [−K_c, −C]], B = [[I, 0], [0, M]]. The eigenvalues of smallest |ω| (the slow,
// low-frequency modes where phonation onset happens) are the largest of μ = 1/ω, found by
// Spectra's Arnoldi (GenEigsSolver) on A⁻¹B, whose application needs one KLU solve with K_c:
//   A⁻¹B (x₁, x₂) = (−K_c⁻¹(C x₁ + M x₂), x₁).
#include <complex>
#include <string>
#include <vector>

#include "analysis/coupled_linearisation.hpp"

namespace vfsim::analysis {

struct StabilitySettings {
    int eigenvalues = 12;  ///< how many of the smallest |ω|
    double tolerance = 1e-10;
    int max_restarts = 1000;
};

struct StabilityResult {
    bool converged = false;
    std::string failure;
    std::vector<std::complex<double>> omega;  ///< ω (1/s), by decreasing real part
    double growth_rate = 0;                   ///< Re ω of the least stable mode (1/s)
    double frequency_hz = 0;                  ///< |Im ω| / 2π of that mode (Hz)
    Eigen::VectorXcd mode;                    ///< that mode's ζ (reduced unknowns, unit 2-norm)
};

StabilityResult solve_stability(const CoupledLinearisation& L, const StabilitySettings& s);

}  // namespace vfsim::analysis
