#pragma once
// The 2D mesh the kernel owns: P1 triangles, 2-node boundary lines, marked points, and
// physical groups found by name. Coordinates are in metres (the reader applies the deck's
// `mesh.scale`).
#include <array>
#include <string>
#include <vector>

#include <vfsim/types.hpp>

namespace vfsim {

struct PhysicalGroup {
    std::string name;
    int dim = -1;  ///< 0 points, 1 lines, 2 triangles
    int tag = -1;  ///< the file's physical tag
};

struct Mesh {
    std::string source;                         ///< file the mesh came from (for messages)
    std::vector<Vec2> nodes;                    ///< reference coordinates (m), 0-based
    std::vector<std::array<int, 3>> triangles;  ///< node indices, counter-clockwise
    std::vector<int> triangle_tag;              ///< physical tag per triangle
    std::vector<std::array<int, 2>> lines;      ///< boundary facets (node indices)
    std::vector<int> line_tag;                  ///< physical tag per line
    std::vector<int> points;                    ///< marked nodes
    std::vector<int> point_tag;                 ///< physical tag per marked node
    std::vector<PhysicalGroup> groups;

    /// The group with this name and dimension; throws vfsim::Error listing the groups the
    /// file has when it is missing.
    const PhysicalGroup& group(const std::string& name, int dim) const;
    /// Indices of the triangles / lines / points of a named group.
    std::vector<int> cells_of(const std::string& name) const;
    std::vector<int> facets_of(const std::string& name) const;
    std::vector<int> points_of(const std::string& name) const;
    /// Sorted unique node indices touched by a group of any dimension.
    std::vector<int> nodes_of(const std::string& name, int dim) const;
    /// Signed-area check and counter-clockwise reorientation of every triangle; throws on a
    /// zero-area triangle.
    void orient_triangles();
    double triangle_area(int t) const;  ///< reference area (m²), positive after orient
};

}  // namespace vfsim
