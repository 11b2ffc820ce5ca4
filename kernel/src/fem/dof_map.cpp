// DofMap: construction checks and component letters.
#include "fem/dof_map.hpp"

#include <vfsim/error.hpp>

namespace vfsim {

DofMap::DofMap(int dim, int num_nodes) : dim_(dim), num_nodes_(num_nodes) {
    if (dim != 2 && dim != 3)
        throw Error("internal: a DofMap needs 2 or 3 components per node, got " + std::to_string(dim));
    if (num_nodes < 0) throw Error("internal: a DofMap needs a node count >= 0");
}

std::array<bool, 3> DofMap::components(const std::string& letters) const {
    std::array<bool, 3> c{false, false, false};
    for (char ch : letters) {
        if (ch < 'x' || ch > 'z')
            throw Error("displacement component '" + std::string(1, ch) + "' is not one of x, y, z");
        if (ch == 'z' && dim_ == 2)
            throw Error(
                "displacement component 'z' needs a 3D mesh (with tetrahedra); this mesh is 2D "
                "(plane strain has only x and y)");
        c[static_cast<std::size_t>(ch - 'x')] = true;
    }
    return c;
}

}  // namespace vfsim
