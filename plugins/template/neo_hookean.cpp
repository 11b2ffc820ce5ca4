// Compressible neo-Hookean material; the physics is written out in neo_hookean.hpp:
//   S = μ(I − C⁻¹) + λ ln J C⁻¹,   𝒞 = λ C⁻¹⊗C⁻¹ + 2(μ − λ ln J) 𝕀_{C⁻¹}.
#include "neo_hookean.hpp"

#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

namespace vfsim_template {

NeoHookean::NeoHookean(double E, double nu, double rho)
    : lambda_(E * nu / ((1 + nu) * (1 - 2 * nu))), mu_(E / (2 * (1 + nu))), rho_(rho) {
    std::ostringstream why;
    if (!(E > 0) || !std::isfinite(E)) why << "E = " << E << " Pa must be finite and > 0. ";
    if (!(nu > -1 && nu < 0.5)) why << "nu = " << nu << " must lie in (-1, 0.5). ";
    if (!(rho > 0) || !std::isfinite(rho)) why << "rho = " << rho << " kg/m^3 must be finite and > 0. ";
    if (!why.str().empty()) throw vfsim::Error("template_neohookean: " + why.str());
}

vfsim::Status NeoHookean::stress(const vfsim::StressPoint& p, vfsim::Mat3& S, vfsim::Tensor4* C) const noexcept {
    using vfsim::Mat3;
    if (!p.F.allFinite()) return vfsim::Status::inadmissible;
    const double J = p.F.determinant();
    if (!(J > 0)) return vfsim::Status::inadmissible;
    const Mat3 Fi = p.F.inverse();
    const Mat3 FiFiT = Fi * Fi.transpose();
    const Mat3 Ci = 0.5 * (FiFiT + FiFiT.transpose());  // C⁻¹, symmetric bit for bit
    const double lnJ = std::log(J);
    S = mu_ * (Mat3::Identity() - Ci) + (lambda_ * lnJ) * Ci;
    if (C) {
        const double g = mu_ - lambda_ * lnJ;
        for (int I = 0; I < 3; ++I)
            for (int Jj = 0; Jj < 3; ++Jj)
                for (int K = 0; K < 3; ++K)
                    for (int L = 0; L < 3; ++L)
                        (*C)(3 * I + Jj, 3 * K + L) =
                            lambda_ * Ci(I, Jj) * Ci(K, L) + g * (Ci(I, K) * Ci(Jj, L) + Ci(I, L) * Ci(Jj, K));
    }
    return vfsim::Status::ok;
}

}  // namespace vfsim_template
