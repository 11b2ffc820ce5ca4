// Named-group look-ups and orientation of the cell mesh (triangles or tetrahedra).
#include "mesh/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>  // cross()

#include <vfsim/error.hpp>

namespace vfsim {

namespace {

const char* dim_name(int dim) {
    static const char* names[] = {"points", "lines", "triangles", "tetrahedra"};
    return dim >= 0 && dim <= 3 ? names[dim] : "?";
}

std::vector<int> select(const std::vector<int>& tags, int tag) {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(tags.size()); ++i)
        if (tags[i] == tag) out.push_back(i);
    return out;
}

double signed_area(const Vec3& a, const Vec3& b, const Vec3& c) {
    return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

}  // namespace

const PhysicalGroup& Mesh::group(const std::string& name, int d) const {
    for (const auto& g : groups)
        if (g.name == name && g.dim == d) return g;
    std::ostringstream msg;
    msg << "mesh " << source << " has no physical group '" << name << "' of " << dim_name(d)
        << "; the groups it has are:";
    if (groups.empty()) msg << " (none)";
    for (const auto& g : groups) msg << " '" << g.name << "' (" << dim_name(g.dim) << ")";
    throw Error(msg.str());
}

std::vector<int> Mesh::cells_of(const std::string& name) const { return select(cell_tag, group(name, dim).tag); }
std::vector<int> Mesh::facets_of(const std::string& name) const { return select(facet_tag, group(name, dim - 1).tag); }
std::vector<int> Mesh::points_of(const std::string& name) const { return select(point_tag, group(name, 0).tag); }

std::vector<int> Mesh::nodes_of(const std::string& name, int d) const {
    std::vector<int> out;
    if (d == dim)
        for (int t : cells_of(name)) out.insert(out.end(), cells[t].begin(), cells[t].begin() + nodes_per_cell());
    else if (d == dim - 1 && d > 0)
        for (int l : facets_of(name)) out.insert(out.end(), facets[l].begin(), facets[l].begin() + nodes_per_facet());
    else if (d == 0)
        for (int p : points_of(name)) out.push_back(points[p]);
    else
        group(name, d);  // no elements of that dimension are kept: throws unless such a group exists
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

double Mesh::cell_measure(int c) const {
    const auto& n = cells[c];
    if (dim == 3) return signed_volume(nodes[n[0]], nodes[n[1]], nodes[n[2]], nodes[n[3]]);
    return signed_area(nodes[n[0]], nodes[n[1]], nodes[n[2]]);
}

std::string Mesh::node_label(int i) const {
    const auto k = static_cast<std::size_t>(i);
    return std::to_string(k < node_id.size() ? node_id[k] : static_cast<long long>(i) + 1);
}

std::string Mesh::cell_label(int c) const {
    const auto k = static_cast<std::size_t>(c);
    return std::to_string(k < cell_id.size() ? cell_id[k] : static_cast<long long>(c) + 1);
}

void Mesh::orient_cells() {
    const int nn = nodes_per_cell();
    const auto describe = [&](int c) {
        const auto& n = cells[c];
        std::string s = std::string(cell_name()) + " " + cell_label(c) + " (nodes ";
        for (int k = 0; k < nn; ++k) s += (k ? ", " : "") + node_label(n[k]);
        return s + ")";
    };
    // The two orientations in words: a triangle's turning sense, a tetrahedron's volume sign.
    const bool solid = dim == 3;
    const char* wrong = solid ? "of negative volume" : "clockwise";
    const char* right = solid ? "of positive volume" : "counter-clockwise";
    const char* plural = solid ? "tetrahedra" : "triangles";
    const int count = num_cells();
    int negative = 0, first_neg = -1, first_pos = -1;
    for (int c = 0; c < count; ++c) {
        const double m = cell_measure(c);
        // Relative to the cell's own size, so the check is independent of units.
        const auto& n = cells[c];
        double h2 = 0;
        for (int i = 0; i < nn; ++i)
            for (int j = i + 1; j < nn; ++j) h2 = std::max(h2, (nodes[n[j]] - nodes[n[i]]).squaredNorm());
        const double scale = solid ? h2 * std::sqrt(h2) : h2;
        if (!(std::abs(m) > 1e-12 * scale))
            throw Error("mesh " + source + ": " + describe(c) + (solid ? " has zero volume" : " has zero area"));
        if (m < 0) {
            ++negative;
            if (first_neg < 0) first_neg = c;
        } else if (first_pos < 0) {
            first_pos = c;
        }
    }
    if (negative == 0) return;
    if (negative == count) {
        // One consistent orientation: the mesh was drawn the other way round, nothing is folded.
        for (auto& n : cells) std::swap(n[1], n[2]);
        return;
    }
    // Mixed: the minority orientation is the inverted one (a fold or an overlap in the mesh);
    // on a tie, the negative cells, since a positive measure is the convention.
    const bool neg_minority = negative <= count - negative;
    const int bad = neg_minority ? first_neg : first_pos;
    const int good = neg_minority ? first_pos : first_neg;
    const int minority = neg_minority ? negative : count - negative;
    const int others = count - minority - 1;
    std::ostringstream msg;
    msg << "mesh " << source << ": " << describe(bad) << " is inverted: it is " << (neg_minority ? wrong : right)
        << " while " << describe(good);
    if (others > 0) msg << " and " << others << (others == 1 ? " other" : " others");
    msg << (others > 0 ? " are " : " is ") << (neg_minority ? right : wrong) << " (inverted: " << minority << " of "
        << count << " " << plural << "). Mixed orientations mean folded or overlapping elements; fix the mesh (a mesh "
        << "with every " << cell_name() << " " << wrong << " is accepted and reoriented)";
    throw Error(msg.str());
}

}  // namespace vfsim
