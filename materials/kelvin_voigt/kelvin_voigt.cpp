// Kelvin–Voigt viscous stress; the physics is written out in kelvin_voigt.hpp:
//   σ_v = η ε̇,   D = ∂σ_v/∂ε̇ = η 𝕀   (weak form ∫ η ε(u̇) : ε(δu) dX, no factor 2).
#include "kelvin_voigt.hpp"

#include <algorithm>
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

template <int Dim>
Status KelvinVoigt::block(const RateCells<Dim>& in, CellStresses<Dim>& out) const noexcept {
    constexpr int nv = voigt_size<Dim>();
    const double h = eta_ * 0.5;  // as viscous_stress: (η·½)(ε̇_ij + ε̇_ji)
    for (int k = 0; k < in.n; ++k) {
        const double* r = in.rate + nv * k;
        for (int p = 0; p < nv; ++p)
            if (!std::isfinite(r[p])) return Status::inadmissible;
        for (int p = 0; p < nv; ++p) out.S[nv * k + p] = h * (r[p] + r[p]);
    }
    if (out.C && in.n > 0) {
        // η 𝕀 in Voigt components: η on the normal ones, η·½ on the shears (symmetric_identity()).
        std::fill(out.C, out.C + nv * nv, 0.0);
        for (int p = 0; p < nv; ++p) out.C[nv * p + p] = p < Dim ? eta_ * 1.0 : eta_ * 0.5;
        for (int k = 1; k < in.n; ++k) std::copy(out.C, out.C + nv * nv, out.C + nv * nv * k);
    }
    return Status::ok;
}

Status KelvinVoigt::stress_cells(const RateCells<2>& in, CellStresses<2>& out) const noexcept { return block(in, out); }
Status KelvinVoigt::stress_cells(const RateCells<3>& in, CellStresses<3>& out) const noexcept { return block(in, out); }

}  // namespace vfsim::laws
