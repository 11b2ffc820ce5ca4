#pragma once
// Reader for Gmsh .msh files into the kernel's Mesh (2D triangles or 3D tetrahedra).
#include <filesystem>
#include <istream>
#include <string>

#include "mesh/mesh.hpp"

namespace vfsim {

/// Reads a Gmsh mesh file (ASCII MSH 2.2 or MSH 4.1, detected from $MeshFormat).
///
/// Units: every coordinate in the file is multiplied by `scale` to give metres (a mesh drawn
/// in cm needs scale = 0.01). `scale` must be positive and finite.
///
/// What is read:
///  - $PhysicalNames → Mesh::groups (name, dim, tag) for the dimensions the mesh keeps;
///  - $Nodes → Mesh::nodes, in file order; node ids may be non-contiguous and are mapped to
///    0-based indices (all nodes are kept, used or not);
///  - $Elements of type 4 (4-node tetrahedron), type 2 (3-node triangle), type 1 (2-node
///    line) and type 15 (point), each with its physical tag. The mesh's dimension is that of
///    its highest cells: with tetrahedra it is 3D (cells = tetrahedra, facets = triangles;
///    lines and groups of lines are dropped), else 2D (cells = triangles, facets = lines;
///    groups of volumes are dropped). In 2.2 the physical tag is the
///    element's first tag; in 4.1 it is the first physical tag of the element's entity in
///    $Entities. Elements with no physical tag (2.2 tag 0, 4.1 entity without physical
///    groups) are skipped;
///  - any other section ($Periodic, $NodeData, $Comments, ...) is skipped.
///
/// What is refused (vfsim::Error naming file:line and what was expected): binary files,
/// versions other than 2.2 and 4.1, partitioned 4.1 meshes, any other element type
/// (quadrangles, second-order elements, hexahedra, prisms, pyramids), nodes of a mesh without
/// tetrahedra off the z = 0 plane (|z| above 1e-12 of the mesh extent: "not a 2D mesh"; z is
/// set to 0 otherwise), truncated sections, malformed numbers, coordinates that
/// are not finite once scaled, duplicate node ids, elements that reference unknown node ids,
/// and header counts larger than the rest of the file can hold (refused at the header,
/// before anything is sized by them).
///
/// Orientation (Mesh::orient_cells): a mesh whose triangles are all clockwise, or whose
/// tetrahedra all have negative volume, is reoriented; mixed orientations (a fold or an
/// overlap) and cells of zero area or volume are refused, naming the cell and its nodes by
/// their ids in the file (Mesh::node_id, Mesh::cell_id). Mesh::source is set to the file path.
Mesh read_gmsh(const std::filesystem::path& file, double scale = 1.0);

/// As read_gmsh, from a stream; `source_name` is used in messages and as Mesh::source.
Mesh parse_gmsh(std::istream& in, const std::string& source_name, double scale = 1.0);

}  // namespace vfsim
