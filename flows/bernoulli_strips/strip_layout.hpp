#pragma once
/// @file strip_layout.hpp
/// The Bernoulli strips of an extruded 3D fold (physics-spec-3d-growth.md A6): one strip per
/// node plane z_j of the flow surface, including the two end planes.
///
///     planes  the distinct reference z of the surface nodes (m), ascending; two nodes share a
///             plane when their z differ by less than 1e-9 of the surface's z extent
///     strip j the surface nodes on plane z_j, in streamwise order: start at the node nearest
///             (0, 0, z_j), then repeatedly the nearest unvisited node (2D §2.4, greedy nearest
///             neighbour in the reference configuration; ties to the lower surface index)
///
/// Every strip must have the same number of nodes N (a structured extrusion); every surface
/// node belongs to exactly one strip.
#include <string>
#include <vector>

#include <vfsim/types.hpp>

namespace vfsim::laws {

struct StripLayout {
    std::vector<double> z;                 ///< reference z of each plane (m), ascending
    std::vector<std::vector<int>> strips;  ///< per plane: indices into the surface's node list, streamwise
    int nodes_per_strip() const { return strips.empty() ? 0 : static_cast<int>(strips.front().size()); }
};

/// Groups the reference positions X (m) of a surface into strips. Throws vfsim::Error, naming
/// `law` and the surface `group`, for an empty surface, fewer than `min_planes` planes or
/// strips of unequal size.
StripLayout build_strips(const std::vector<Vec3>& X, const std::string& group, const std::string& law,
                         int min_planes = 1);

/// Trapezoid mean over the planes, [½ q_0 + q_1 + … + q_{n−2} + ½ q_{n−1}]/(n − 1), for
/// equally spaced planes (spec A10 q̄); q_0 for a single plane.
double trapezoid_mean(const std::vector<double>& q);

}  // namespace vfsim::laws
