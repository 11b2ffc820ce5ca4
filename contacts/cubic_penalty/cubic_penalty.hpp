#pragma once
/// @file cubic_penalty.hpp
/// Cubic penalty contact against a rigid plane, physics-spec §3.2(f) (as coded).
///
/// Physics. With the penetration δ = x·n_c − Y_c of a surface node beyond the contact plane
/// (m, current position x; δ > 0 in contact) the contact pressure and its derivative are
///
///     p_c(δ)       = k max(δ, 0)³          (Pa)
///     dp_c/dδ (δ)  = 3k max(δ, 0)²         (Pa/m)
///
/// with the penalty stiffness k (Pa/m³). There is no factor ½ inside the cube (the paper's
/// "(max{g,0}/2)³" comes from writing max{g,0} as (g + |g|)/2; Appendix A1). p_c is C² at
/// δ = 0: p_c, p_c′ and p_c″ = 6k max(δ, 0) all vanish there. The kernel interpolates nodal
/// p_c along the facets and integrates in the reference configuration.
/// Check: k = 1e20 Pa/m³ (the reference's 1e15 dyn/cm²/cm³) gives 100 Pa at δ = 1 µm.
#include <vfsim/contact.hpp>

namespace vfsim::laws {

class CubicPenalty final : public Contact {
public:
    /// Throws vfsim::Error unless k is finite and > 0.
    explicit CubicPenalty(double k);
    /// p = k max(δ,0)³, dp/dδ = 3k max(δ,0)². A NaN penetration propagates to NaN outputs
    /// (the interface has no status) so that the kernel's residual check sees it.
    void pressure(double penetration, double& p, double& dp_dpenetration) const noexcept override;
    double k() const { return k_; }

private:
    double k_;
};

}  // namespace vfsim::laws
