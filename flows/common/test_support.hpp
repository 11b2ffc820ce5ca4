#pragma once
/// @file test_support.hpp
/// What the flows' unit tests share: synthetic channel surfaces for a BernoulliFlow's setup().
/// The body's highest point is at body_top, so with half_gap the symmetry plane is
/// Y_mid = body_top + half_gap, computed here exactly as the flow computes it.
#include <string>
#include <utility>
#include <vector>

#include <vfsim/coupling.hpp>

namespace vfsim::laws::testing {

constexpr double body_top = 5.0e-3;               ///< m
constexpr double half_gap = 3e-4;                 ///< m
inline const double y_mid = body_top + half_gap;  ///< m: 5.3 mm, y_max + half gap of the M5 mesh (§6.3)

/// Drops the scalars a coupling writes at setup.
struct NullResults final : Results {
    void scalar(const std::string&, double) override {}
    void cell_field(const std::string&, const std::vector<double>&) override {}
};

inline std::vector<Vec3> to3(const std::vector<Vec2>& x) {
    std::vector<Vec3> y;
    for (const Vec2& p : x) y.emplace_back(p.x(), p.y(), 0.0);
    return y;
}

/// A 2D surface through the points x (in order), with named points (name, index).
inline CouplingSurface surface(const std::vector<Vec2>& x, std::vector<std::pair<std::string, int>> named = {}) {
    CouplingSurface s;
    s.group = "test-channel";
    s.dim = 2;
    for (size_t i = 0; i < x.size(); ++i) s.nodes.push_back(static_cast<int>(i));
    s.reference = s.static_position = to3(x);
    s.named_points = std::move(named);
    s.body_max_reference = s.body_max_static = Vec3(0.0, body_top, 0.0);
    return s;
}

}  // namespace vfsim::laws::testing
