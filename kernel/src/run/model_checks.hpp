#pragma once
// Checks that refuse a model which is wrong but would run: a mesh with a node no cell holds or
// a cell given twice, a body that can move as a rigid body, a load on nodes that cannot move,
// a Newton tolerance that is met without solving, and timeseries columns that clash. Each
// throws vfsim::Error with the reason, the entity (node, cell, block) and the fix. They run
// while the model is built, so `vfsim check` refuses what `vfsim run` would get wrong.
#include <string>
#include <utility>
#include <vector>

#include "fem/system.hpp"
#include "solve/newton.hpp"

namespace vfsim {

struct Model;

/// Every node is held by a cell (a node no cell holds has no stiffness and no mass), and no
/// cell, nor a facet of one physical group, is given twice (it would count twice).
void check_mesh_topology(const Mesh& mesh);

/// The Dirichlet constraints stop every rigid motion (2D: 2 translations + 1 rotation; 3D:
/// 3 + 3) of every connected part of the mesh. `deck_file` is named in the message.
void check_supports(const System& sys, const std::string& deck_file);

/// True when every node of the facets has all its components fixed (a load there does nothing).
bool all_nodes_fixed(const System& sys, const std::vector<int>& facets);

/// The force scale of the model (the unit of the residual: N/m in 2D, N in 3D): the largest
/// diagonal entry of the static tangent at u = 0 (N/m² or N/m) times the mesh's extent (m).
double residual_scale(System& sys);

/// Every timeseries column with the block that writes it, in file order (t_s, newton_iterations,
/// the signals, the probes' displacements, the postprocessors' columns).
std::vector<std::pair<std::string, std::string>> timeseries_columns(const Model& m);

/// The columns are valid CSV names and unique; a clash names both blocks.
void check_timeseries_columns(const Model& m, const std::string& deck_file);

}  // namespace vfsim
