// Named-group look-ups and orientation of the triangle mesh.
#include "mesh/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

namespace vfsim {

const PhysicalGroup& Mesh::group(const std::string& name, int dim) const {
    for (const auto& g : groups)
        if (g.name == name && g.dim == dim) return g;
    static const char* dims[] = {"points", "lines", "triangles"};
    std::ostringstream msg;
    msg << "mesh " << source << " has no physical group '" << name << "' of "
        << (dim >= 0 && dim <= 2 ? dims[dim] : "?") << "; the groups it has are:";
    if (groups.empty()) msg << " (none)";
    for (const auto& g : groups) msg << " '" << g.name << "' (" << (g.dim >= 0 && g.dim <= 2 ? dims[g.dim] : "?") << ")";
    throw Error(msg.str());
}

static std::vector<int> select(const std::vector<int>& tags, int tag) {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(tags.size()); ++i)
        if (tags[i] == tag) out.push_back(i);
    return out;
}

std::vector<int> Mesh::cells_of(const std::string& name) const { return select(triangle_tag, group(name, 2).tag); }
std::vector<int> Mesh::facets_of(const std::string& name) const { return select(line_tag, group(name, 1).tag); }
std::vector<int> Mesh::points_of(const std::string& name) const { return select(point_tag, group(name, 0).tag); }

std::vector<int> Mesh::nodes_of(const std::string& name, int dim) const {
    std::vector<int> out;
    if (dim == 2)
        for (int t : cells_of(name)) out.insert(out.end(), triangles[t].begin(), triangles[t].end());
    else if (dim == 1)
        for (int l : facets_of(name)) out.insert(out.end(), lines[l].begin(), lines[l].end());
    else
        for (int p : points_of(name)) out.push_back(points[p]);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

static double signed_area(const Vec2& a, const Vec2& b, const Vec2& c) {
    return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

double Mesh::triangle_area(int t) const {
    const auto& n = triangles[t];
    return signed_area(nodes[n[0]], nodes[n[1]], nodes[n[2]]);
}


std::string Mesh::node_label(int i) const {
    const auto k = static_cast<std::size_t>(i);
    return std::to_string(k < node_id.size() ? node_id[k] : static_cast<long long>(i) + 1);
}

std::string Mesh::triangle_label(int t) const {
    const auto k = static_cast<std::size_t>(t);
    return std::to_string(k < triangle_id.size() ? triangle_id[k] : static_cast<long long>(t) + 1);
}

void Mesh::orient_triangles() {
    const auto describe = [&](int t) {
        const auto& n = triangles[t];
        return "triangle " + triangle_label(t) + " (nodes " + node_label(n[0]) + ", " + node_label(n[1]) + ", " +
               node_label(n[2]) + ")";
    };
    const int count = static_cast<int>(triangles.size());
    int clockwise = 0, first_cw = -1, first_ccw = -1;
    for (int t = 0; t < count; ++t) {
        const double a = triangle_area(t);
        // Relative to the triangle's own size, so the check is independent of units.
        const auto& n = triangles[t];
        const double h2 = std::max({(nodes[n[1]] - nodes[n[0]]).squaredNorm(),
                                    (nodes[n[2]] - nodes[n[1]]).squaredNorm(),
                                    (nodes[n[0]] - nodes[n[2]]).squaredNorm()});
        if (!(std::abs(a) > 1e-12 * h2)) throw Error("mesh " + source + ": " + describe(t) + " has zero area");
        if (a < 0) {
            ++clockwise;
            if (first_cw < 0) first_cw = t;
        } else if (first_ccw < 0) {
            first_ccw = t;
        }
    }
    if (clockwise == 0) return;
    if (clockwise == count) {
        // One consistent orientation: the mesh was drawn the other way round, nothing is folded.
        for (auto& n : triangles) std::swap(n[1], n[2]);
        return;
    }
    // Mixed: the minority orientation is the inverted one (a fold or an overlap in the mesh);
    // on a tie, the clockwise triangles, since counter-clockwise is the convention.
    const bool cw_minority = clockwise <= count - clockwise;
    const int bad = cw_minority ? first_cw : first_ccw;
    const int good = cw_minority ? first_ccw : first_cw;
    const int minority = cw_minority ? clockwise : count - clockwise;
    const int others = count - minority - 1;
    std::ostringstream msg;
    msg << "mesh " << source << ": " << describe(bad) << " is inverted: it is "
        << (cw_minority ? "clockwise" : "counter-clockwise") << " while " << describe(good);
    if (others > 0) msg << " and " << others << (others == 1 ? " other" : " others");
    msg << (others > 0 ? " are " : " is ") << (cw_minority ? "counter-clockwise" : "clockwise") << " (inverted: "
        << minority << " of " << count << " triangles). Mixed orientations mean folded or overlapping "
        << "elements; fix the mesh (a mesh with every triangle clockwise is accepted and reoriented)";
    throw Error(msg.str());
}

}  // namespace vfsim
