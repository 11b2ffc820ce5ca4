#include "run/surface_chain.hpp"

#include <algorithm>
#include <map>

#include <vfsim/error.hpp>

namespace vfsim {

std::vector<int> order_surface_chain(const Mesh& mesh, const std::vector<OrientedFacet>& facets,
                                     const std::vector<int>& group, const std::string& group_name) {
    std::map<int, std::vector<int>> neighbours;
    for (int f : group) {
        neighbours[facets[f].a].push_back(facets[f].b);
        neighbours[facets[f].b].push_back(facets[f].a);
    }
    const std::string what = "facet group '" + group_name + "' of mesh " + mesh.source;
    if (neighbours.empty()) throw Error(what + " is empty; a flow needs a chain of facets");
    std::vector<int> ends;
    for (const auto& [n, nb] : neighbours) {
        if (nb.size() > 2)
            throw Error(what + " is not a single chain: node " + std::to_string(n + 1) + " has " +
                        std::to_string(nb.size()) + " facets");
        if (nb.size() == 1) ends.push_back(n);
    }
    if (ends.size() != 2) throw Error(what + " is not an open chain (it is closed or has several pieces)");
    const int start = mesh.nodes[ends[0]].squaredNorm() <= mesh.nodes[ends[1]].squaredNorm() ? ends[0] : ends[1];
    std::vector<int> order{start};
    int prev = -1, cur = start;
    while (true) {
        const auto& nb = neighbours[cur];
        int next = -1;
        for (int n : nb)
            if (n != prev) next = n;
        if (next < 0 || (nb.size() == 1 && prev >= 0)) break;
        order.push_back(next);
        prev = cur, cur = next;
    }
    if (order.size() != neighbours.size())
        throw Error(what + " is not a single chain: walking from node " + std::to_string(start + 1) + " reaches " +
                    std::to_string(order.size()) + " of its " + std::to_string(neighbours.size()) + " nodes");
    return order;
}

std::vector<int> greedy_nearest_order(const Mesh& mesh, std::vector<int> nodes) {
    std::vector<int> order;
    if (nodes.empty()) return order;
    auto nearest = [&](const Vec3& p) {
        size_t best = 0;
        for (size_t i = 1; i < nodes.size(); ++i)
            if ((mesh.nodes[nodes[i]] - p).squaredNorm() < (mesh.nodes[nodes[best]] - p).squaredNorm()) best = i;
        return best;
    };
    Vec3 p = Vec3::Zero();
    while (!nodes.empty()) {
        size_t i = nearest(p);
        order.push_back(nodes[i]);
        p = mesh.nodes[nodes[i]];
        nodes.erase(nodes.begin() + static_cast<long>(i));
    }
    return order;
}

}  // namespace vfsim
