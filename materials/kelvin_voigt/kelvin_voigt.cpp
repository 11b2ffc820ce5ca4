// Kelvin–Voigt viscous stress; the physics is written out in kelvin_voigt.hpp:
//   σ_v = η ε̇,   D = ∂σ_v/∂ε̇ = η 𝕀   (weak form ∫ η ε(u̇) : ε(δu) dX, no factor 2).
#include "kelvin_voigt.hpp"

#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

#include "../common/isotropic.hpp"

namespace vfsim::laws {

Mat3 viscous_stress(double eta, const Mat3& strain_rate) { return eta * 0.5 * (strain_rate + strain_rate.transpose()); }

KelvinVoigt::KelvinVoigt(double eta) : eta_(eta) {
    if (!(eta >= 0) || !std::isfinite(eta)) {
        std::ostringstream s;
        s << "kelvin_voigt: eta = " << eta << " Pa*s must be finite and >= 0";
        throw Error(s.str());
    }
}

Status KelvinVoigt::stress(const Mat3& strain_rate, Mat3& sigma_v, Tensor4* D) const noexcept {
    if (!strain_rate.allFinite()) return Status::inadmissible;
    sigma_v = viscous_stress(eta_, strain_rate);
    if (D) *D = eta_ * symmetric_identity();
    return Status::ok;
}

}  // namespace vfsim::laws
