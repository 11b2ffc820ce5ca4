// Strips of an extruded surface: group by reference z, greedy nearest-neighbour order per plane
// (strip_layout.hpp).
#include "strip_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <vfsim/error.hpp>

namespace vfsim::laws {

StripLayout build_strips(const std::vector<Vec3>& X, const std::string& group, const std::string& law, int min_planes) {
    if (X.empty()) throw Error(law + ": the flow surface '" + group + "' has no nodes");
    double z_lo = X.front().z(), z_hi = z_lo;
    for (const Vec3& p : X) z_lo = std::min(z_lo, p.z()), z_hi = std::max(z_hi, p.z());
    const double tol = 1e-9 * std::max(z_hi - z_lo, std::numeric_limits<double>::min());

    std::vector<int> by_z(X.size());
    for (size_t i = 0; i < X.size(); ++i) by_z[i] = static_cast<int>(i);
    std::stable_sort(by_z.begin(), by_z.end(), [&](int a, int b) { return X[a].z() < X[b].z(); });
    StripLayout L;
    std::vector<std::vector<int>> members;
    for (int i : by_z) {
        if (L.z.empty() || X[i].z() - L.z.back() > tol) {
            L.z.push_back(X[i].z());
            members.emplace_back();
        }
        members.back().push_back(i);
    }
    std::ostringstream why;
    if (static_cast<int>(L.z.size()) < min_planes)
        why << "the flow surface '" << group << "' has nodes on " << L.z.size() << " plane(s) of constant z; a strip "
            << "flow needs at least " << min_planes << " (a 3D mesh extruded along z). ";
    for (size_t j = 0; j < members.size(); ++j)
        if (members[j].size() != members.front().size())
            why << "plane " << j << " (z = " << L.z[j] << " m) has " << members[j].size() << " surface nodes, plane 0 "
                << members.front().size() << "; the strips need a structured extrusion (the same section on every "
                << "plane). ";
    if (!why.str().empty()) throw Error(law + ": " + why.str());

    for (size_t j = 0; j < members.size(); ++j) {
        std::vector<int> left = members[j];
        std::sort(left.begin(), left.end());  // ties go to the lower surface index
        const Vec3 origin(0.0, 0.0, L.z[j]);
        std::vector<int> order;
        Vec3 from = origin;
        while (!left.empty()) {
            size_t best = 0;
            double best_d = std::numeric_limits<double>::infinity();
            for (size_t k = 0; k < left.size(); ++k) {
                const double d = (X[left[k]] - from).squaredNorm();
                if (d < best_d) best_d = d, best = k;
            }
            order.push_back(left[best]);
            from = X[left[best]];
            left.erase(left.begin() + static_cast<long>(best));
        }
        L.strips.push_back(std::move(order));
    }
    return L;
}

double trapezoid_mean(const std::vector<double>& q) {
    const size_t n = q.size();
    if (n == 0) return NAN;
    if (n == 1) return q[0];
    double s = 0.5 * (q.front() + q.back());
    for (size_t j = 1; j + 1 < n; ++j) s += q[j];
    return s / static_cast<double>(n - 1);
}

}  // namespace vfsim::laws
