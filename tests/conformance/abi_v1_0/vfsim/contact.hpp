#pragma once
/// @file contact.hpp
/// Contact pressure law against a rigid plane.
///
/// The kernel computes, per surface node, the penetration δ = (x·n_c) − Y_c (m; δ > 0 means
/// the node is beyond the contact plane, with the current position x) and asks the law for
/// the contact pressure p_c(δ) ≥ 0 (Pa) and dp_c/dδ (Pa/m). The kernel interpolates the nodal
/// pressures linearly along the facets and integrates them in the reference configuration.
#include <vfsim/types.hpp>

namespace vfsim {

class Contact {
public:
    virtual ~Contact();
    virtual void pressure(double penetration, double& p, double& dp_dpenetration) const noexcept = 0;
};

}  // namespace vfsim
