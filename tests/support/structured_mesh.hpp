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
            m.nodes.emplace_back(x, y);
        }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), e = id(i, j + 1);
            if ((i + j) % 2 == 0) {
                m.triangles.push_back({a, b, c});
                m.triangles.push_back({a, c, e});
            } else {
                m.triangles.push_back({a, b, e});
                m.triangles.push_back({b, c, e});
            }
            m.triangle_tag.push_back(1);
            m.triangle_tag.push_back(1);
        }
    for (int j = 0; j < ny; ++j) {
        m.lines.push_back({id(0, j), id(0, j + 1)}), m.line_tag.push_back(2);
        m.lines.push_back({id(nx, j), id(nx, j + 1)}), m.line_tag.push_back(3);
    }
    for (int i = 0; i < nx; ++i) {
        m.lines.push_back({id(i, 0), id(i + 1, 0)}), m.line_tag.push_back(4);
        m.lines.push_back({id(i, ny), id(i + 1, ny)}), m.line_tag.push_back(5);
    }
    m.points = {id(0, ny / 2), id(nx, ny / 2)};
    m.point_tag = {6, 7};
    m.groups = {{"solid", 2, 1}, {"left", 1, 2}, {"right", 1, 3}, {"bottom", 1, 4},
                {"top", 1, 5},   {"origin", 0, 6}, {"tip", 0, 7}};
    m.orient_triangles();
    return m;
}

}  // namespace vfsim::testing
