// A correct surface law on 2D and 3D facets (see edge_bars.hpp): `vfsim conform` must pass
// it, which exercises the suite's 3D facet checks.
#include "edge_bars.hpp"

namespace {
void register_all(vfsim::Registry& r) {
    edge_bars::add(r, "test_edge_bars", "linear bars along facet edges (test law)", false);
}
}  // namespace

VFSIM_PLUGIN("test_edge_bars", "0.0.1", register_all)
