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

void Mesh::orient_triangles() {
    for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
        double a = triangle_area(t);
        // Relative to the triangle's own size, so the check is independent of units.
        const auto& n = triangles[t];
        double h2 = std::max({(nodes[n[1]] - nodes[n[0]]).squaredNorm(), (nodes[n[2]] - nodes[n[1]]).squaredNorm(),
                              (nodes[n[0]] - nodes[n[2]]).squaredNorm()});
        if (!(std::abs(a) > 1e-12 * h2))
            throw Error("mesh " + source + ": triangle " + std::to_string(t + 1) + " (nodes " +
                        std::to_string(n[0] + 1) + ", " + std::to_string(n[1] + 1) + ", " +
                        std::to_string(n[2] + 1) + ") has zero area");
        if (a < 0) std::swap(triangles[t][1], triangles[t][2]);
    }
}

}  // namespace vfsim
