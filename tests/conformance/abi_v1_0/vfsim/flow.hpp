#pragma once
/// @file flow.hpp
/// A quasi-steady glottal flow model on an ordered chain of surface nodes.
///
/// Set-up: the kernel orders the nodes of the flow's facet group streamwise (from the node
/// nearest the origin along the facet chain) and passes their reference coordinates, the
/// symmetry-plane position Y_mid (m) and the area lower bound A_lb (m; "area" of a 2D channel
/// is its full width, both folds). Evaluation: from the current node coordinates the model
/// returns the flow rate q (m²/s, per unit depth) and the nodal pressures p_i (Pa). The
/// kernel applies p as a follower load (explicitly coupled: lagged by one step).
#include <string>
#include <utility>
#include <vector>

#include <vfsim/types.hpp>

namespace vfsim {

struct FlowGeometry {
    std::vector<Vec2> reference;  ///< ordered surface nodes, reference coordinates (m)
    /// Named mesh points (physical groups of dimension 0) that lie on the chain, with their
    /// index in `reference` (e.g. {"separation-sup", 41}).
    std::vector<std::pair<std::string, int>> named_points;
    double y_mid = 0.0;       ///< symmetry plane position (m)
    double area_floor = 0.0;  ///< A_lb, lower bound of the channel width (m)
};

struct FlowResult {
    double q = 0.0;            ///< flow rate per unit depth (m²/s)
    std::vector<double> p;     ///< nodal pressures (Pa), same order as FlowGeometry::reference
    std::vector<double> area;  ///< channel width used at each node (m), after clamping
    int i_min = -1;            ///< index of the minimum area
    int i_sep = -1;            ///< index of the separation node (-1 if not applicable)
};

class Flow {
public:
    virtual ~Flow();
    /// Called once after the static state is known (Y_mid may depend on it).
    virtual void setup(const FlowGeometry& g) = 0;
    /// Evaluate for the current coordinates x (same order, m). Must be reentrant.
    virtual Status evaluate(const std::vector<Vec2>& x, FlowResult& out) const noexcept = 0;
};

}  // namespace vfsim
