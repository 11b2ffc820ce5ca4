#pragma once
// Streamwise ordering of a facet group's nodes for a 1D flow model (physics-spec §2.4): the
// facets must form one open chain; it is walked by edge connectivity starting at the chain
// end nearest the origin. Also cross-checked against the reference code's rule (greedy
// nearest neighbour from the node nearest the origin), which gives the same order on a
// chain whose nodes are not closer across than along it.
#include <string>
#include <vector>

#include "fem/system.hpp"

namespace vfsim {

/// Node indices in streamwise order; throws vfsim::Error naming the group if its facets do
/// not form a single open chain (a branch, a loop, or several pieces).
std::vector<int> order_surface_chain(const Mesh& mesh, const std::vector<OrientedFacet>& facets,
                                     const std::vector<int>& group, const std::string& group_name);

/// The reference implementation's greedy nearest-neighbour order (for the cross-check).
std::vector<int> greedy_nearest_order(const Mesh& mesh, std::vector<int> nodes);

}  // namespace vfsim
