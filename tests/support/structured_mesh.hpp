#pragma once
// Structured triangle meshes of a rectangle for kernel tests, built in memory.
// Groups: "solid" (triangles), "left", "right", "bottom", "top" (lines), and the points
// "origin" (x0, y0 + H/2 if ny is even, the mid-height of the left edge) and "tip" (the
// mid-height of the right edge).
#include <cmath>
#include <random>

#include "mesh/mesh.hpp"

namespace vfsim::testing {

/// nx × ny cells, each split into two triangles (alternating diagonals); interior nodes
/// optionally jittered by `jitter` × cell size (for a distorted patch).
inline Mesh structured_rectangle(double L, double H, int nx, int ny, double y0 = 0.0, double jitter = 0.0,
                                 unsigned seed = 1) {
    Mesh m;
    m.source = "<structured rectangle>";
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-jitter, jitter);
    auto id = [&](int i, int j) { return j * (nx + 1) + i; };
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            double x = L * i / nx, y = y0 + H * j / ny;
            if (i > 0 && i < nx && j > 0 && j < ny) x += d(rng) * L / nx, y += d(rng) * H / ny;
            m.nodes.emplace_back(x, y, 0.0);
        }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), e = id(i, j + 1);
            if ((i + j) % 2 == 0) {
                m.cells.push_back({a, b, c, -1});
                m.cells.push_back({a, c, e, -1});
            } else {
                m.cells.push_back({a, b, e, -1});
                m.cells.push_back({b, c, e, -1});
            }
            m.cell_tag.push_back(1);
            m.cell_tag.push_back(1);
        }
    for (int j = 0; j < ny; ++j) {
        m.facets.push_back({id(0, j), id(0, j + 1), -1}), m.facet_tag.push_back(2);
        m.facets.push_back({id(nx, j), id(nx, j + 1), -1}), m.facet_tag.push_back(3);
    }
    for (int i = 0; i < nx; ++i) {
        m.facets.push_back({id(i, 0), id(i + 1, 0), -1}), m.facet_tag.push_back(4);
        m.facets.push_back({id(i, ny), id(i + 1, ny), -1}), m.facet_tag.push_back(5);
    }
    m.points = {id(0, ny / 2), id(nx, ny / 2)};
    m.point_tag = {6, 7};
    m.groups = {{"solid", 2, 1}, {"left", 1, 2},   {"right", 1, 3}, {"bottom", 1, 4},
                {"top", 1, 5},   {"origin", 0, 6}, {"tip", 0, 7}};
    m.orient_cells();
    return m;
}

}  // namespace vfsim::testing
