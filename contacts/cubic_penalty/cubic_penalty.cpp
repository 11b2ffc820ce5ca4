// Cubic penalty contact; the physics is written out in cubic_penalty.hpp:
//   p_c = k max(δ, 0)³,   dp_c/dδ = 3k max(δ, 0)²   (no factor ½).
#include "cubic_penalty.hpp"

#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

namespace vfsim::laws {

CubicPenalty::CubicPenalty(double k) : k_(k) {
    if (!(k > 0) || !std::isfinite(k)) {
        std::ostringstream s;
        s << "cubic_penalty: k = " << k << " Pa/m^3 must be finite and > 0";
        throw Error(s.str());
    }
}

void CubicPenalty::pressure(double penetration, double& p, double& dp_dpenetration) const noexcept {
    // max(δ, 0) that keeps a NaN (std::max(NaN, 0) would depend on the argument order)
    const double d = penetration <= 0.0 ? 0.0 : penetration;
    p = k_ * d * d * d;
    dp_dpenetration = 3.0 * k_ * d * d;
}

}  // namespace vfsim::laws
