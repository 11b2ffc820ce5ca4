// DofMap: the interleaved numbering (2D exactly the earlier 2·n + i), node vectors with z = 0
// in 2D, and component letters ('z' refused on a 2D model).
#include <catch2/catch.hpp>

#include <vfsim/error.hpp>

#include "fem/dof_map.hpp"

using namespace vfsim;
using Catch::Contains;

TEST_CASE("DofMap numbers unknowns node by node", "[dofmap]") {
    const DofMap d2(2, 5), d3(3, 5);
    CHECK(d2.size() == 10);
    CHECK(d3.size() == 15);
    for (int n = 0; n < 5; ++n)
        for (int i = 0; i < 2; ++i) CHECK(d2.dof(n, i) == 2 * n + i);  // the layout 2D results depend on
    for (int d = 0; d < d3.size(); ++d) CHECK(d3.dof(d3.node_of(d), d3.component_of(d)) == d);
    Eigen::VectorXd u2(10), u3(15);  // entry k holds k + 1
    for (int k = 0; k < 10; ++k) u2[k] = k + 1;
    for (int k = 0; k < 15; ++k) u3[k] = k + 1;
    CHECK(d2.node_vector(u2, 3) == Vec3(7, 8, 0));
    CHECK(d3.node_vector(u3, 3) == Vec3(10, 11, 12));
    CHECK(d3.node_block<3>(u3, 1) == Eigen::Vector3d(4, 5, 6));
    CHECK_THROWS_AS(DofMap(1, 3), Error);
}

TEST_CASE("DofMap reads component letters", "[dofmap]") {
    const DofMap d2(2, 1), d3(3, 1);
    CHECK(d2.components("xy") == std::array<bool, 3>{true, true, false});
    CHECK(d2.components("y") == std::array<bool, 3>{false, true, false});
    CHECK(d3.components("xyz") == std::array<bool, 3>{true, true, true});
    CHECK(d3.components("z") == std::array<bool, 3>{false, false, true});
    CHECK_THROWS_WITH(d2.components("xz"), Contains("'z' needs a 3D mesh"));
    CHECK_THROWS_WITH(d3.components("xw"), Contains("'w' is not one of x, y, z"));
}
