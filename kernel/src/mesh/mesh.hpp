#pragma once
// The mesh the kernel owns, in 2D or 3D: P1 cells (triangles in plane strain, or tetrahedra),
// boundary facets of one dimension less (2-node lines, or 3-node triangles), marked points,
// and physical groups found by name. Coordinates are in metres (the reader applies the
// deck's `mesh.scale`); a 2D mesh has z = 0 on every node.
#include <array>
#include <string>
#include <vector>

#include <vfsim/types.hpp>

namespace vfsim {

struct PhysicalGroup {
    std::string name;
    int dim = -1;  ///< 0 points, 1 lines, 2 triangles (cells in 2D, facets in 3D), 3 tetrahedra
    int tag = -1;  ///< the file's physical tag
};

struct Mesh {
    std::string source;  ///< file the mesh came from (for messages)
    /// 2: cells are triangles, facets lines (plane strain); 3: cells are tetrahedra, facets
    /// triangles. Cells hold dim + 1 nodes, facets dim nodes; unused entries are -1.
    int dim = 2;
    std::vector<Vec3> nodes;                 ///< reference coordinates (m), 0-based; z = 0 in 2D
    std::vector<std::array<int, 4>> cells;   ///< node indices; counter-clockwise / positive volume
    std::vector<int> cell_tag;               ///< physical tag per cell
    std::vector<std::array<int, 3>> facets;  ///< boundary facets (node indices)
    std::vector<int> facet_tag;              ///< physical tag per facet
    std::vector<int> points;                 ///< marked nodes
    std::vector<int> point_tag;              ///< physical tag per marked node
    std::vector<PhysicalGroup> groups;
    /// Ids the file gives to each node and cell (Gmsh node and element tags), for messages
    /// that the user can look up in the file. Empty for a mesh built in memory; node_label()
    /// and cell_label() then fall back to index + 1.
    std::vector<long long> node_id;
    std::vector<long long> cell_id;

    int nodes_per_cell() const { return dim + 1; }
    int nodes_per_facet() const { return dim; }
    int num_cells() const { return static_cast<int>(cells.size()); }

    /// The group with this name and dimension; throws vfsim::Error listing the groups the
    /// file has when it is missing.
    const PhysicalGroup& group(const std::string& name, int dim) const;
    /// Indices of the cells (dimension dim) / facets (dim − 1) / points of a named group.
    std::vector<int> cells_of(const std::string& name) const;
    std::vector<int> facets_of(const std::string& name) const;
    std::vector<int> points_of(const std::string& name) const;
    /// Sorted unique node indices touched by a group of any dimension (dim, dim − 1 or 0).
    std::vector<int> nodes_of(const std::string& name, int dim) const;
    /// Orientation policy. Throws vfsim::Error on a cell of zero measure. If every cell has
    /// the wrong orientation (a triangle mesh drawn clockwise, a tetrahedron mesh of negative
    /// volumes) all are reoriented; if the orientations are mixed (folded or overlapping
    /// elements: reorienting would hide a broken mesh) throws, naming an inverted cell and
    /// its nodes.
    void orient_cells();
    /// Signed reference measure: area (m², per unit depth) of a triangle, volume (m³) of a
    /// tetrahedron; positive after orient_cells().
    double cell_measure(int c) const;
    /// The id of node i / cell c for messages ("7" in "node 7"): the file's id when known,
    /// else index + 1.
    std::string node_label(int i) const;
    std::string cell_label(int c) const;
    /// "triangle" in 2D, "tetrahedron" in 3D.
    const char* cell_name() const { return dim == 3 ? "tetrahedron" : "triangle"; }
};

}  // namespace vfsim
