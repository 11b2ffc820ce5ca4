// Deliberately broken surface law: edge bars (tests/conformance/surface3d/edge_bars.hpp) whose
// tangent has the wrong sign on 3D facets only. `vfsim conform` must fail its 3D check.
#include "../surface3d/edge_bars.hpp"

namespace {
void register_all(vfsim::Registry& r) {
    edge_bars::add(r, "broken_surface3d_tangent", "edge bars with -K on 3D facets (deliberately broken)", true);
}
}  // namespace

VFSIM_PLUGIN("broken_surface3d_tangent", "0.0.1", register_all)
