// Compressible neo-Hookean material; the physics is written out in neo_hookean.hpp:
//   S = μ(I − C⁻¹) + λ ln J C⁻¹,   𝒞 = λ C⁻¹⊗C⁻¹ + 2(μ − λ ln J) 𝕀_{C⁻¹}.
#include "neo_hookean.hpp"

#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>
#include <vfsim/tensor.hpp>

namespace vfsim_template {

NeoHookean::NeoHookean(double E, double nu, double rho)
    : lambda_(vfsim::tensor::lame_lambda(E, nu)), mu_(vfsim::tensor::lame_mu(E, nu)), rho_(rho) {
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
        // λ C⁻¹⊗C⁻¹ + 2(μ − λ ln J) C⁻¹⊙C⁻¹ with the SDK's tensor helpers
        using namespace vfsim::tensor;
        *C = lambda_ * dyad(Ci, Ci) + (2 * (mu_ - lambda_ * lnJ)) * symmetric_product(Ci, Ci);
    }
    return vfsim::Status::ok;
}

}  // namespace vfsim_template
