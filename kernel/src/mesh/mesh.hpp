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
    /// Ids the file gives to each node and triangle (Gmsh node and element tags), for
    /// messages that the user can look up in the file. Empty for a mesh built in memory;
    /// node_label() and triangle_label() then fall back to index + 1.
    std::vector<long long> node_id;
    std::vector<long long> triangle_id;

    /// The group with this name and dimension; throws vfsim::Error listing the groups the
    /// file has when it is missing.
    const PhysicalGroup& group(const std::string& name, int dim) const;
    /// Indices of the triangles / lines / points of a named group.
    std::vector<int> cells_of(const std::string& name) const;
    std::vector<int> facets_of(const std::string& name) const;
    std::vector<int> points_of(const std::string& name) const;
    /// Sorted unique node indices touched by a group of any dimension.
    std::vector<int> nodes_of(const std::string& name, int dim) const;
    /// Orientation policy. Throws vfsim::Error on a zero-area triangle. If every triangle is
    /// clockwise (a mesh drawn the other way round) all are reoriented counter-clockwise; if
    /// the orientations are mixed (folded or overlapping elements: reorienting would hide a
    /// broken mesh) throws, naming an inverted triangle and its nodes.
    void orient_triangles();
    double triangle_area(int t) const;  ///< reference area (m²), positive after orient
    /// "node 7" / "triangle 12": the file's id when known, else index + 1.
    std::string node_label(int i) const;
    std::string triangle_label(int t) const;
};

}  // namespace vfsim
