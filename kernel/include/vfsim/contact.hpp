#pragma once
/// @file contact.hpp
/// Contact pressure law against a rigid plane.
///
/// A `[contact]` block of the deck (one or several `[[contact]]`) puts a rigid plane
/// {x : x·n = c} against a facet group: the unit normal n (`normal`, pointing from the solid
/// towards the plane) and the position c (m) are parameters of the block: a constant another
/// plugin publishes (`plane_from`, e.g. a flow's channel), or else the number `plane_at`.
/// The kernel computes, per surface node, the penetration δ = x·n − c (m; δ > 0 means the
/// node is beyond the plane, with the current position x) and asks the law for the contact
/// pressure p_c(δ) ≥ 0 (Pa) and dp_c/dδ (Pa/m). It interpolates the nodal pressures linearly
/// over the facets and integrates them in the reference configuration. The plane acts in the
/// time steps, not in the static solve.
#include <vfsim/types.hpp>

namespace vfsim {

class Contact {
public:
    virtual ~Contact();
    virtual void pressure(double penetration, double& p, double& dp_dpenetration) const noexcept = 0;
};

}  // namespace vfsim
