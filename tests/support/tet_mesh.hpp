#pragma once
// Tetrahedron meshes for kernel tests, built in memory.
//
// structured_box: [x0, x0+L] × [y0, y0+H] × [z0, z0+W], nx × ny × nz cubes, each split into 6
// tetrahedra along its main diagonal (Kuhn: one per path from the cube's lowest to its
// highest corner), conforming across cubes. Interior nodes optionally jittered by `jitter` ×
// cell size. Groups: "solid" (tetrahedra); facet groups "x0", "x1", "y0", "y1", "z0", "z1"
// (the faces' triangles); points "origin" (x0, y_mid, z_mid), "tip" (x0+L, y_mid, z_mid) and
// "lift" (x0, y_mid + H/2, z_mid), the mid points existing when ny and nz are even.
//
// extruded_slab: a 2D triangle mesh (tests/support/structured_mesh.hpp) extruded by one layer
// of thickness T in z, each prism split into 3 tetrahedra (conformingly: by the global order of
// the triangle's nodes); node n of the 2D mesh becomes nodes n (z = 0) and n + N (z = T), its
// line groups become the facet groups of the same name (the split side faces) and its point
// groups keep their z = 0 node.
#include <algorithm>
#include <random>

#include <Eigen/Geometry>

#include "mesh/mesh.hpp"

namespace vfsim::testing {

namespace detail {

/// Adds tetrahedron (a, b, c, d) with positive volume (b and c swapped if needed).
inline void add_tet(Mesh& m, std::array<int, 4> t, int tag) {
    const Vec3 e1 = m.nodes[t[1]] - m.nodes[t[0]], e2 = m.nodes[t[2]] - m.nodes[t[0]],
               e3 = m.nodes[t[3]] - m.nodes[t[0]];
    if (e1.dot(e2.cross(e3)) < 0) std::swap(t[1], t[2]);
    m.cells.push_back(t);
    m.cell_tag.push_back(tag);
}

}  // namespace detail

inline Mesh structured_box(double L, double H, double W, int nx, int ny, int nz, double jitter = 0.0, unsigned seed = 1,
                           double x0 = 0.0, double y0 = 0.0, double z0 = 0.0) {
    Mesh m;
    m.source = "<structured box>";
    m.dim = 3;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-jitter, jitter);
    auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                Vec3 x(x0 + L * i / nx, y0 + H * j / ny, z0 + W * k / nz);
                if (i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz) {
                    const double dx = d(rng), dy = d(rng), dz = d(rng);
                    x += Vec3(dx * L / nx, dy * H / ny, dz * W / nz);
                }
                m.nodes.push_back(x);
            }
    // Kuhn split: the six orders in which the three axes are stepped.
    static constexpr int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                for (const auto& o : orders) {
                    int c[3] = {i, j, k};
                    std::array<int, 4> t;
                    t[0] = id(c[0], c[1], c[2]);
                    for (int s = 0; s < 3; ++s) {
                        ++c[o[s]];
                        t[s + 1] = id(c[0], c[1], c[2]);
                    }
                    detail::add_tet(m, t, 1);
                }
    // Boundary faces: each square split along the diagonal from its lowest to its highest
    // corner, as the Kuhn split cuts it.
    auto quad = [&](int a, int b, int c, int e, int tag) {  // a lowest, c highest corner
        m.facets.push_back({a, b, c}), m.facet_tag.push_back(tag);
        m.facets.push_back({a, c, e}), m.facet_tag.push_back(tag);
    };
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j) {
            quad(id(0, j, k), id(0, j + 1, k), id(0, j + 1, k + 1), id(0, j, k + 1), 2);
            quad(id(nx, j, k), id(nx, j + 1, k), id(nx, j + 1, k + 1), id(nx, j, k + 1), 3);
        }
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            quad(id(i, 0, k), id(i + 1, 0, k), id(i + 1, 0, k + 1), id(i, 0, k + 1), 4);
            quad(id(i, ny, k), id(i + 1, ny, k), id(i + 1, ny, k + 1), id(i, ny, k + 1), 5);
        }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            quad(id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0), 6);
            quad(id(i, j, nz), id(i + 1, j, nz), id(i + 1, j + 1, nz), id(i, j + 1, nz), 7);
        }
    m.points = {id(0, ny / 2, nz / 2), id(nx, ny / 2, nz / 2), id(0, ny, nz / 2)};
    m.point_tag = {8, 9, 10};
    m.groups = {{"solid", 3, 1}, {"x0", 2, 2}, {"x1", 2, 3},     {"y0", 2, 4},  {"y1", 2, 5},
                {"z0", 2, 6},    {"z1", 2, 7}, {"origin", 0, 8}, {"tip", 0, 9}, {"lift", 0, 10}};
    m.orient_cells();  // checks: every tetrahedron positive, none degenerate
    return m;
}

inline Mesh extruded_slab(const Mesh& flat, double T) {
    Mesh m;
    m.source = "<extruded " + flat.source + ">";
    m.dim = 3;
    const int N = static_cast<int>(flat.nodes.size());
    for (int layer = 0; layer < 2; ++layer)
        for (const Vec3& x : flat.nodes) m.nodes.emplace_back(x.x(), x.y(), layer * T);
    for (size_t c = 0; c < flat.cells.size(); ++c) {
        std::array<int, 3> v{flat.cells[c][0], flat.cells[c][1], flat.cells[c][2]};
        std::sort(v.begin(), v.end());
        const int b0 = v[0], b1 = v[1], b2 = v[2], t0 = v[0] + N, t1 = v[1] + N, t2 = v[2] + N;
        detail::add_tet(m, {b0, b1, b2, t0}, flat.cell_tag[c]);
        detail::add_tet(m, {b1, b2, t0, t1}, flat.cell_tag[c]);
        detail::add_tet(m, {b2, t0, t1, t2}, flat.cell_tag[c]);
    }
    // A side face over line (p, q), p < q, is cut by the diagonal from q at the bottom to p at
    // the top (as the tetrahedra above cut it).
    for (size_t f = 0; f < flat.facets.size(); ++f) {
        const int p = std::min(flat.facets[f][0], flat.facets[f][1]),
                  q = std::max(flat.facets[f][0], flat.facets[f][1]);
        m.facets.push_back({p, q, p + N}), m.facet_tag.push_back(flat.facet_tag[f]);
        m.facets.push_back({q, p + N, q + N}), m.facet_tag.push_back(flat.facet_tag[f]);
    }
    m.points = flat.points;
    m.point_tag = flat.point_tag;
    for (const PhysicalGroup& g : flat.groups) m.groups.push_back({g.name, g.dim == 0 ? 0 : g.dim + 1, g.tag});
    m.orient_cells();
    return m;
}

}  // namespace vfsim::testing
