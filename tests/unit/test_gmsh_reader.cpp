// Gmsh reader: MSH 2.2 and 4.1 texts of the same unit square (2 triangles; groups "body",
// "fixed", "top", "corner"), real gmsh output, the shared vocal-fold mesh, and every refusal.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <vfsim/error.hpp>

#include "mesh/gmsh_reader.hpp"

using Catch::Contains;
using vfsim::Mesh;

namespace {

Mesh parse(const std::string& text, double scale = 1.0) {
    std::istringstream in(text);
    return vfsim::parse_gmsh(in, "mem.msh", scale);
}

// The text with one occurrence of `from` replaced; fails the test if `from` is absent so a
// typo cannot turn an error case into a silently passing one.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

std::string cut_after(const std::string& text, const std::string& last) {
    auto at = text.find(last);
    REQUIRE(at != std::string::npos);
    return text.substr(0, at + last.size());
}

// Node ids 1, 2, 7, 9 (non-contiguous); both triangles are clockwise (a mesh drawn the other
// way round, which the reader reorients); an unknown $NodeData
// section follows the elements. Line numbers matter to the error tests below.
const std::string square_22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
4
0 4 "corner"
1 2 "fixed"
1 3 "top"
2 1 "body"
$EndPhysicalNames
$Nodes
4
1 0 0 0
2 1 0 0
7 1 1 0
9 0 1 0
$EndNodes
$Elements
5
1 15 2 4 3 7
2 1 2 2 1 1 2
3 1 2 3 3 7 9
4 2 2 1 1 1 7 2
5 2 2 1 1 1 9 7
$EndElements
$NodeData
1
"u"
1
0.0
3
0
1
4
1 0
2 0
7 0
9 0
$EndNodeData
)";

// Same square in 4.1: node 2 sits in a parametric curve block (x y z u), curve 4 has no
// physical group (its element is skipped), both triangles are clockwise.
const std::string square_41 = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
4
0 4 "corner"
1 2 "fixed"
1 3 "top"
2 1 "body"
$EndPhysicalNames
$Entities
4 4 1 0
1 0 0 0 0
2 1 0 0 0
3 1 1 0 1 4
4 0 1 0 0
1 0 0 0 1 0 0 1 2 2 1 -2
2 1 0 0 1 1 0 0 2 2 -3
3 0 1 0 1 1 0 1 3 2 3 -4
4 0 0 0 0 1 0 0 2 4 -1
1 0 0 0 1 1 0 1 1 4 1 2 3 4
$EndEntities
$Periodic
0
$EndPeriodic
$Nodes
4 4 1 9
0 1 0 1
1
0 0 0
1 1 1 1
2
1 0 0 1
0 3 0 1
7
1 1 0
0 4 0 1
9
0 1 0
$EndNodes
$Elements
5 6 1 6
0 3 15 1
1 7
1 1 1 1
2 1 2
1 3 1 1
3 7 9
1 4 1 1
4 9 1
2 1 2 2
5 1 7 2
6 1 9 7
$EndElements
)";

// Written by gmsh 4.8.4 (`gmsh -2 sq.geo -format msh41`) from a transfinite unit square with
// Physical Surface("body") = {1}; Physical Curve("fixed") = {1}; Physical Curve("top") = {3};
// Physical Curve("lid") = {3}; Physical Point("corner") = {3}. Curve 3 carries two physical
// tags (3 and 4); its line goes to the first one only. Trailing blanks are gmsh's.
const std::string gmsh_41 =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
    "$PhysicalNames\n5\n0 5 \"corner\"\n1 2 \"fixed\"\n1 3 \"top\"\n1 4 \"lid\"\n2 1 \"body\"\n$EndPhysicalNames\n"
    "$Entities\n4 4 1 0\n"
    "1 0 0 0 0 \n2 1 0 0 0 \n3 1 1 0 1 5 \n4 0 1 0 0 \n"
    "1 0 0 0 1 0 0 1 2 2 1 -2 \n2 1 0 0 1 1 0 0 2 2 -3 \n3 0 1 0 1 1 0 2 3 4 2 3 -4 \n4 0 0 0 0 1 0 0 2 4 -1 \n"
    "1 0 0 0 1 1 0 1 1 4 1 2 3 4 \n"
    "$EndEntities\n"
    "$Nodes\n7 4 1 4\n0 1 0 1\n1\n0 0 0\n0 2 0 1\n2\n1 0 0\n0 3 0 1\n3\n1 1 0\n0 4 0 1\n4\n0 1 0\n"
    "1 1 0 0\n1 3 0 0\n2 1 0 0\n$EndNodes\n"
    "$Elements\n4 5 1 5\n0 3 15 1\n1 3 \n1 1 1 1\n2 1 2 \n1 3 1 1\n3 3 4 \n2 1 2 2\n4 1 2 4 \n5 4 2 3 \n"
    "$EndElements\n";

// The same geometry written by gmsh as MSH 2.2: 2.2 has no entities, so gmsh repeats the
// line of curve 3 once per physical group (elements 3 and 4).
const std::string gmsh_22 =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
    "$PhysicalNames\n5\n0 5 \"corner\"\n1 2 \"fixed\"\n1 3 \"top\"\n1 4 \"lid\"\n2 1 \"body\"\n$EndPhysicalNames\n"
    "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n"
    "$Elements\n6\n1 15 2 5 3 3\n2 1 2 2 1 1 2\n3 1 2 3 3 3 4\n4 1 2 4 3 3 4\n5 2 2 1 1 1 2 4\n6 2 2 1 1 4 2 3\n"
    "$EndElements\n";

void check_square(const Mesh& m, double scale) {
    REQUIRE(m.nodes.size() == 4);
    REQUIRE(m.cells.size() == 2);
    REQUIRE(m.cell_tag.size() == 2);
    REQUIRE(m.facets.size() == 2);
    REQUIRE(m.facet_tag.size() == 2);
    REQUIRE(m.points.size() == 1);
    REQUIRE(m.point_tag.size() == 1);
    CHECK(m.source == "mem.msh");

    // Ids 1, 2, 7, 9 map to indices 0..3 in file order.
    const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; ++i) {
        CHECK(m.nodes[i].x() == Approx(scale * xy[i][0]));
        CHECK(m.nodes[i].y() == Approx(scale * xy[i][1]));
    }

    REQUIRE(m.groups.size() == 4);
    CHECK(m.group("body", 2).tag == 1);
    CHECK(m.group("fixed", 1).tag == 2);
    CHECK(m.group("top", 1).tag == 3);
    CHECK(m.group("corner", 0).tag == 4);
    CHECK(m.cell_tag == std::vector<int>{1, 1});
    CHECK(m.facet_tag == std::vector<int>{2, 3});
    CHECK(m.point_tag == std::vector<int>{4});

    CHECK(m.cells_of("body") == std::vector<int>{0, 1});
    CHECK(m.facets_of("fixed") == std::vector<int>{0});
    CHECK(m.facets_of("top") == std::vector<int>{1});
    CHECK(m.points_of("corner") == std::vector<int>{0});
    CHECK(m.nodes_of("fixed", 1) == std::vector<int>{0, 1});
    CHECK(m.nodes_of("top", 1) == std::vector<int>{2, 3});
    CHECK(m.nodes_of("corner", 0) == std::vector<int>{2});
    CHECK(m.nodes_of("body", 2) == std::vector<int>{0, 1, 2, 3});

    // Both were clockwise, (0, 2, 1) and (0, 3, 2), and are flipped.
    CHECK(m.cells[0] == std::array<int, 4>{0, 1, 2, -1});
    CHECK(m.cells[1] == std::array<int, 4>{0, 2, 3, -1});
    for (int t = 0; t < 2; ++t) CHECK(m.cell_measure(t) == Approx(0.5 * scale * scale));
}

}  // namespace

TEST_CASE("MSH 2.2 unit square", "[gmsh]") {
    SECTION("scale 1") { check_square(parse(square_22), 1.0); }
    SECTION("scale 0.01 (cm to m)") { check_square(parse(square_22, 0.01), 0.01); }
    SECTION("Windows line ends") {
        std::string crlf;
        for (char c : square_22) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        check_square(parse(crlf), 1.0);
    }
    SECTION("elements without a physical tag are skipped") {
        Mesh m = parse(replaced(replaced(square_22, "$Elements\n5\n", "$Elements\n6\n"), "$EndElements",
                                "6 1 2 0 4 9 1\n$EndElements"));
        CHECK(m.facets.size() == 2);
    }
}

TEST_CASE("MSH 4.1 unit square", "[gmsh]") {
    SECTION("scale 1") { check_square(parse(square_41), 1.0); }
    SECTION("scale 1e-3 (mm to m)") { check_square(parse(square_41, 1e-3), 1e-3); }
}

TEST_CASE("real gmsh 4.1 output", "[gmsh]") {
    Mesh m = parse(gmsh_41);
    CHECK(m.nodes.size() == 4);
    CHECK(m.cells.size() == 2);
    CHECK(m.facets.size() == 2);
    CHECK(m.points.size() == 1);
    CHECK(m.groups.size() == 5);
    CHECK(m.cells_of("body").size() == 2);
    CHECK(m.nodes_of("fixed", 1) == std::vector<int>{0, 1});
    CHECK(m.nodes_of("top", 1) == std::vector<int>{2, 3});
    CHECK(m.facets_of("lid").empty());  // second physical tag of curve 3: not filled
    CHECK(m.nodes_of("corner", 0) == std::vector<int>{2});
    CHECK(m.cell_measure(0) + m.cell_measure(1) == Approx(1.0));
}

TEST_CASE("real gmsh 2.2 output", "[gmsh]") {
    Mesh m = parse(gmsh_22);
    CHECK(m.nodes.size() == 4);
    CHECK(m.cells.size() == 2);
    CHECK(m.facets.size() == 3);  // the duplicated line of curve 3 is kept, once per group
    CHECK(m.nodes_of("top", 1) == std::vector<int>{2, 3});
    CHECK(m.nodes_of("lid", 1) == std::vector<int>{2, 3});
    CHECK(m.nodes_of("corner", 0) == std::vector<int>{2});
    for (int t = 0; t < 2; ++t) CHECK(m.cell_measure(t) > 0);
}

TEST_CASE("a missing group lists the groups the file has", "[gmsh]") {
    Mesh m = parse(square_41);
    REQUIRE_THROWS_AS(m.cells_of("tissue"), vfsim::Error);
    REQUIRE_THROWS_WITH(m.cells_of("tissue"), Contains("'tissue'") && Contains("'body'") && Contains("'fixed'") &&
                                                  Contains("'top'") && Contains("'corner'"));
    // Right name, wrong dimension.
    REQUIRE_THROWS_WITH(m.facets_of("body"), Contains("no physical group 'body'") && Contains("lines"));
}

TEST_CASE("gmsh reader refusals", "[gmsh]") {
    SECTION("missing file") {
        REQUIRE_THROWS_AS(vfsim::read_gmsh("/nonexistent/dir/none.msh"), vfsim::Error);
        REQUIRE_THROWS_WITH(vfsim::read_gmsh("/nonexistent/dir/none.msh"),
                            Contains("cannot open mesh file '/nonexistent/dir/none.msh'"));
    }
    SECTION("not a gmsh file") {
        REQUIRE_THROWS_WITH(parse("solid cube\nfacet normal 0 0 1\n"),
                            Contains("mem.msh:1") && Contains("expected $MeshFormat"));
        REQUIRE_THROWS_WITH(parse(""), Contains("expected $MeshFormat") && Contains("end of file"));
    }
    SECTION("binary") {
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "4.1 0 8", "4.1 1 8")),
                            Contains("mem.msh:2") && Contains("binary") && Contains("ASCII"));
    }
    SECTION("unsupported version") {
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "4.1 0 8", "4 0 8")), Contains("mem.msh:2") &&
                                                                                Contains("unsupported MSH version 4") &&
                                                                                Contains("2.2") && Contains("4.1"));
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "2.2 0 8", "3 0 8")), Contains("unsupported MSH version 3"));
    }
    SECTION("truncated sections") {
        // $Nodes announces 5 nodes, holds 4: $EndNodes (line 17) comes too early.
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "$Nodes\n4\n", "$Nodes\n5\n")),
                            Contains("mem.msh:17") && Contains("$Nodes section is truncated") && Contains("node id") &&
                                Contains("'$EndNodes'"));
        // More entries than announced.
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "$Nodes\n4\n", "$Nodes\n3\n")),
                            Contains("mem.msh:16") && Contains("expected $EndNodes"));
        // The file stops in the middle of $Elements / before $EndElements.
        REQUIRE_THROWS_WITH(parse(cut_after(square_22, "4 2 2 1 1 1 7 2\n")),
                            Contains("$Elements section is truncated") && Contains("end of file"));
        REQUIRE_THROWS_WITH(parse(cut_after(square_22, "5 2 2 1 1 1 9 7\n")),
                            Contains("mem.msh:24") && Contains("expected $EndElements") && Contains("end of file"));
        REQUIRE_THROWS_WITH(parse(cut_after(square_41, "3 0 1 0 1 1 0 1 3 2 3 -4\n")),
                            Contains("$Entities section is truncated"));
        // An unknown section that is never closed.
        REQUIRE_THROWS_WITH(parse(cut_after(square_22, "\"u\"\n")),
                            Contains("mem.msh:26") && Contains("$NodeData is truncated") && Contains("$EndNodeData"));
        REQUIRE_THROWS_WITH(parse(cut_after(square_22, "$EndMeshFormat\n")), Contains("no $Nodes section"));
    }
    SECTION("bad numbers") {
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "2 1 0 0", "2 1.0.0 0 0")),
                            Contains("mem.msh:14") && Contains("x coordinate") && Contains("'1.0.0'"));
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "2 1 0 0", "2 1 nan 0")),
                            Contains("mem.msh:14") && Contains("finite number") && Contains("'nan'"));
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "3 1 2 3 3 7 9", "3 1 2 3 3 7 9.5")),
                            Contains("mem.msh:22") && Contains("integer") && Contains("'9.5'"));
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "5 6 1 6", "5 six 1 6")),
                            Contains("number of elements") && Contains("'six'"));
    }
    SECTION("unknown node id") {
        REQUIRE_THROWS_WITH(
            parse(replaced(square_22, "3 1 2 3 3 7 9", "3 1 2 3 3 7 99")),
            Contains("mem.msh:22") && Contains("element 3") && Contains("node id 99") && Contains("unknown node"));
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "5 1 7 2", "5 1 8 2")),
                            Contains("element 5") && Contains("unknown node"));
    }
    SECTION("duplicate node id") {
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "7 1 1 0", "2 1 1 0")), Contains("mem.msh:15") &&
                                                                                  Contains("duplicate node id 2") &&
                                                                                  Contains("first defined at line 14"));
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "0 4 0 1\n9\n", "0 4 0 1\n7\n")),
                            Contains("duplicate node id 7"));
    }
    SECTION("unsupported element types") {
        // (Tetrahedra, type 4, are read since 3D meshes: a hexahedron stands in for a 3D type.)
        std::string hex = replaced(replaced(square_22, "$Elements\n5\n", "$Elements\n6\n"), "$EndElements",
                                   "6 5 2 1 1 1 2 7 9 1 2 7 9\n$EndElements");
        REQUIRE_THROWS_WITH(parse(hex), Contains("mem.msh:25") && Contains("type 5") && Contains("hexahedron") &&
                                            Contains("only linear triangles"));
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "2 1 2 2\n", "2 1 9 2\n")),
                            Contains("type 9") && Contains("6-node") && Contains("only linear triangles"));
    }
    SECTION("not a 2D mesh") {
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "7 1 1 0", "7 1 1 0.25")),
                            Contains("mem.msh:15") && Contains("node 7") && Contains("not a 2D mesh"));
        // Round-off far below the mesh size is accepted.
        CHECK(parse(replaced(square_22, "7 1 1 0", "7 1 1 1e-17")).nodes.size() == 4);
    }
    SECTION("4.1 structure") {
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "2 1 2 2\n", "2 5 2 2\n")),
                            Contains("entity (dimension 2, tag 5)") && Contains("not in $Entities"));
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "4 4 1 9", "4 5 1 9")),
                            Contains("announces 5 nodes") && Contains("hold 4"));
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "$PhysicalNames",
                                           "$PartitionedEntities\n$EndPartitionedEntities\n$PhysicalNames")),
                            Contains("partitioned"));
        std::string no_entities =
            square_41.substr(0, square_41.find("$Entities")) + square_41.substr(square_41.find("$Periodic"));
        REQUIRE_THROWS_WITH(parse(no_entities), Contains("no $Entities section"));
    }
    SECTION("bad scale") {
        REQUIRE_THROWS_WITH(parse(square_22, 0.0), Contains("scale must be a positive number"));
        REQUIRE_THROWS_WITH(parse(square_22, -1.0), Contains("scale must be a positive number"));
    }
    SECTION("zero-area triangle") {
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "4 2 2 1 1 1 7 2", "4 2 2 1 1 1 2 2")),
                            Contains("triangle 4 (nodes 1, 2, 2) has zero area"));
    }
    SECTION("mixed orientations") {
        // Element 4 turned counter-clockwise while 5 stays clockwise: a fold, not a mesh drawn
        // the other way round. The message names the file's element and node ids.
        REQUIRE_THROWS_WITH(parse(replaced(square_22, "4 2 2 1 1 1 7 2", "4 2 2 1 1 1 2 7")),
                            Contains("mem.msh: triangle 5 (nodes 1, 9, 7) is inverted: it is clockwise while "
                                     "triangle 4 (nodes 1, 2, 7) is counter-clockwise (inverted: 1 of 2 triangles)"));
        // With more counter-clockwise triangles, the clockwise minority is the inverted one.
        std::string three = replaced(replaced(square_22, "$Elements\n5\n", "$Elements\n6\n"), "$EndElements",
                                     "6 2 2 1 1 2 7 9\n$EndElements");
        REQUIRE_THROWS_WITH(parse(replaced(three, "4 2 2 1 1 1 7 2", "4 2 2 1 1 1 2 7")),
                            Contains("triangle 5 (nodes 1, 9, 7) is inverted") &&
                                Contains("while triangle 4 (nodes 1, 2, 7) and 1 other are counter-clockwise"));
    }
    SECTION("counts the file cannot hold") {
        // Refused from the header, before anything is sized by the count.
        REQUIRE_THROWS_WITH(
            parse(replaced(square_22, "$Nodes\n4\n", "$Nodes\n4000000000000\n")),
            Contains("mem.msh:12") && Contains("announces 4000000000000 nodes") && Contains("count is corrupt"));
        REQUIRE_THROWS_WITH(parse(replaced(square_41, "5 6 1 6", "5 600000000 1 6")),
                            Contains("announces 600000000 elements"));
    }
}

TEST_CASE("shared vocal-fold mesh M5 (MSH 2.2, cm)", "[gmsh][shared]") {
#ifdef VFSIM_SOURCE_DIR
    std::filesystem::path shared = std::filesystem::path(VFSIM_SOURCE_DIR) / ".." / "shared";
#else
    std::filesystem::path shared = "../shared";
#endif
    if (const char* env = std::getenv("VFSIM_SHARED_DIR")) shared = env;
    auto file = shared / "meshes" / "M5_BC--GA3.00--DZ0.00e+00--NZ1--CL5.00e-01.msh";
    if (!std::filesystem::exists(file)) {
        WARN("skipped: " << file.string() << " not found (set VFSIM_SHARED_DIR)");
        return;
    }
    Mesh m = vfsim::read_gmsh(file, 1.0);
    CHECK(m.source == file.string());
    CHECK(m.nodes.size() == 296);
    CHECK(m.cells.size() == 521);
    for (const char* g : {"cover", "body"}) CHECK_NOTHROW(m.group(g, 2));
    for (const char* g : {"pressure", "fixed"}) CHECK_NOTHROW(m.group(g, 1));
    CHECK(m.cells_of("cover").size() + m.cells_of("body").size() == 521);
    CHECK(m.facets_of("pressure").size() == 50);
    CHECK(m.facets_of("fixed").size() == 19);
    double max_y = -1e300;
    for (const auto& p : m.nodes) max_y = std::max(max_y, p.y());
    CHECK(max_y == Approx(0.5));
    bool all_ccw = true;
    for (int t = 0; t < static_cast<int>(m.cells.size()); ++t) all_ccw = all_ccw && m.cell_measure(t) > 0;
    CHECK(all_ccw);
}

// --- 3D meshes ------------------------------------------------------------------------------

namespace {

// The unit cube as 6 positively oriented tetrahedra (elements 5–10, the Kuhn split along the
// diagonal from node 1 to node 7), its bottom face z = 0 as two triangles written with the
// normal pointing into the cube, a line (dropped: a 3D mesh keeps no lines) and a point.
const std::string cube_22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
4
0 5 "corner"
1 3 "edge"
2 2 "bottom"
3 1 "body"
$EndPhysicalNames
$Nodes
8
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
5 0 0 1
6 1 0 1
7 1 1 1
8 0 1 1
$EndNodes
$Elements
10
1 15 2 5 1 7
2 1 2 3 1 1 2
3 2 2 2 1 1 2 3
4 2 2 2 1 1 3 4
5 4 2 1 1 1 2 3 7
6 4 2 1 1 1 6 2 7
7 4 2 1 1 1 3 4 7
8 4 2 1 1 1 4 8 7
9 4 2 1 1 1 5 6 7
10 4 2 1 1 1 8 5 7
$EndElements
)";

// The same cube in MSH 4.1.
const std::string cube_41 = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
4
0 5 "corner"
1 3 "edge"
2 2 "bottom"
3 1 "body"
$EndPhysicalNames
$Entities
1 1 1 1
1 1 1 1 1 5
1 0 0 0 1 0 0 1 3 0
1 0 0 0 1 1 0 1 2 0
1 0 0 0 1 1 1 1 1 0
$EndEntities
$Nodes
1 8 1 8
3 1 0 8
1
2
3
4
5
6
7
8
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
$EndNodes
$Elements
4 10 1 10
0 1 15 1
1 7
1 1 1 1
2 1 2
2 1 2 2
3 1 2 3
4 1 3 4
3 1 4 6
5 1 2 3 7
6 1 6 2 7
7 1 3 4 7
8 1 4 8 7
9 1 5 6 7
10 1 8 5 7
$EndElements
)";

void check_cube(const Mesh& m, double scale) {
    CHECK(m.dim == 3);
    REQUIRE(m.nodes.size() == 8);
    REQUIRE(m.cells.size() == 6);
    REQUIRE(m.facets.size() == 2);
    REQUIRE(m.points.size() == 1);
    CHECK(m.nodes[6] == vfsim::Vec3(scale, scale, scale));  // z is kept
    CHECK(m.cell_id == std::vector<long long>{5, 6, 7, 8, 9, 10});
    CHECK(m.cell_tag == std::vector<int>(6, 1));
    CHECK(m.facet_tag == std::vector<int>{2, 2});
    // The line group names nothing a 3D mesh keeps: dropped with its line.
    REQUIRE(m.groups.size() == 3);
    CHECK_THROWS_WITH(m.group("edge", 1), Contains("no physical group 'edge' of lines"));
    CHECK(m.cells_of("body").size() == 6);
    CHECK(m.facets_of("bottom") == std::vector<int>{0, 1});
    CHECK(m.nodes_of("bottom", 2) == std::vector<int>{0, 1, 2, 3});
    CHECK(m.nodes_of("body", 3).size() == 8);
    CHECK(m.nodes_of("corner", 0) == std::vector<int>{6});
    double volume = 0;
    for (int c = 0; c < 6; ++c) {
        CHECK(m.cell_measure(c) > 0);
        volume += m.cell_measure(c);
    }
    CHECK(volume == Approx(scale * scale * scale));
    CHECK(m.facets[0] == std::array<int, 3>{0, 1, 2});
    CHECK(m.cells[0] == std::array<int, 4>{0, 1, 2, 6});
}

}  // namespace

TEST_CASE("MSH 2.2 and 4.1 unit cube of tetrahedra", "[gmsh][3d]") {
    SECTION("2.2") { check_cube(parse(cube_22), 1.0); }
    SECTION("2.2, scale 1e-3") { check_cube(parse(cube_22, 1e-3), 1e-3); }
    SECTION("4.1") { check_cube(parse(cube_41), 1.0); }
    SECTION("4.1, scale 0.01") { check_cube(parse(cube_41, 0.01), 0.01); }
}

TEST_CASE("orientation policy of tetrahedra", "[gmsh][3d]") {
    SECTION("all negative volumes are reoriented") {
        std::string flipped = cube_22;
        for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"1 2 3 7\n", "2 1 3 7\n"},
                                                                                       {"1 6 2 7\n", "6 1 2 7\n"},
                                                                                       {"1 3 4 7\n", "3 1 4 7\n"},
                                                                                       {"1 4 8 7\n", "4 1 8 7\n"},
                                                                                       {"1 5 6 7\n", "5 1 6 7\n"},
                                                                                       {"1 8 5 7\n", "8 1 5 7\n"}})
            flipped = replaced(flipped, "1 1 " + from, "1 1 " + to);
        const Mesh m = parse(flipped);
        for (int c = 0; c < 6; ++c) CHECK(m.cell_measure(c) > 0);
    }
    SECTION("mixed orientations are refused, naming the file's ids") {
        REQUIRE_THROWS_WITH(parse(replaced(cube_22, "6 4 2 1 1 1 6 2 7", "6 4 2 1 1 6 1 2 7")),
                            Contains("mem.msh: tetrahedron 6 (nodes 6, 1, 2, 7) is inverted: it is of negative "
                                     "volume while tetrahedron 5 (nodes 1, 2, 3, 7) and 4 others are of positive "
                                     "volume (inverted: 1 of 6 tetrahedra)"));
    }
    SECTION("zero volume") {
        REQUIRE_THROWS_WITH(parse(replaced(cube_22, "5 4 2 1 1 1 2 3 7", "5 4 2 1 1 1 2 3 4")),
                            Contains("tetrahedron 5 (nodes 1, 2, 3, 4) has zero volume"));
    }
    SECTION("a 2D mesh still needs z = 0; a 3D one has no such limit") {
        const std::string no_tets = replaced(replaced(cube_22, "$Elements\n10\n", "$Elements\n4\n"),
                                             "5 4 2 1 1 1 2 3 7\n6 4 2 1 1 1 6 2 7\n7 4 2 1 1 1 3 4 7\n"
                                             "8 4 2 1 1 1 4 8 7\n9 4 2 1 1 1 5 6 7\n10 4 2 1 1 1 8 5 7\n",
                                             "");
        REQUIRE_THROWS_WITH(parse(no_tets), Contains("mem.msh:17") && Contains("node 5") && Contains("not a 2D mesh"));
    }
}
