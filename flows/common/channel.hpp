#pragma once
/// @file channel.hpp
/// What the quasi-steady glottal flows share: the checks of the flow surface they are set up
/// on, and the channel areas of a deformed surface (physics-spec §5).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include <vfsim/error.hpp>
#include <vfsim/flow.hpp>

namespace vfsim::laws {

/// Refuses a flow surface without nodes or with a non-finite Y_mid or area floor; `law` names
/// the plugin in the message. Throws vfsim::Error.
inline void check_flow_geometry(const FlowGeometry& g, const std::string& law) {
    std::ostringstream why;
    if (g.reference.empty()) why << "the flow surface has no nodes. ";
    if (!std::isfinite(g.y_mid)) why << "Y_mid = " << g.y_mid << " m must be finite. ";
    if (!std::isfinite(g.area_floor)) why << "the area floor A_lb = " << g.area_floor << " m must be finite. ";
    if (!why.str().empty()) throw Error(law + ": " + why.str());
}

/// Sizes out.p and out.area for the n_nodes surface nodes x (current positions, m) and fills
/// out.area with the safe widths A_i = max(2 (Y_mid − y_i), A_lb) (m², per unit depth);
/// i_min is the first index of the smallest. Returns failed for a wrong node count or no
/// memory, inadmissible for a non-finite position, ok otherwise.
inline Status channel_areas(const std::vector<Vec2>& x, std::size_t n_nodes, double y_mid, double area_floor,
                            FlowResult& out, std::size_t& i_min) noexcept {
    if (x.size() != n_nodes) return Status::failed;
    for (const Vec2& xi : x)
        if (!xi.allFinite()) return Status::inadmissible;
    try {
        out.p.resize(x.size());
        out.area.resize(x.size());
    } catch (const std::bad_alloc&) {
        return Status::failed;
    }
    i_min = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        out.area[i] = std::max(2.0 * (y_mid - x[i].y()), area_floor);
        if (out.area[i] < out.area[i_min]) i_min = i;  // strict: the first index wins ties
    }
    return Status::ok;
}

}  // namespace vfsim::laws
