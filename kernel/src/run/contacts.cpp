#include "run/contacts.hpp"

#include <algorithm>
#include <cmath>

#include <vfsim/error.hpp>

namespace vfsim {

void ContactBlocks::add(ContactBlock b, int dim, SignalBus& bus) {
    for (const ContactBlock& o : blocks_)
        if (o.name == b.name)
            throw Error(b.context + ": a contact block named '" + b.name + "' exists already (" + o.context +
                        "); give each block its own name = \"...\"");
    // Per unit depth in 2D (N/m, a length in m), whole in 3D (N, an area in m²).
    if (dim == 3) {
        b.force_signal = bus.publish({b.name + "_force_n", "N", "resultant contact force of " + b.context}, b.context);
        b.length_signal =
            bus.publish({b.name + "_area_m2", "m^2", "area of the facets in contact of " + b.context}, b.context);
    } else {
        b.force_signal =
            bus.publish({b.name + "_force_n_per_m", "N/m", "resultant contact force of " + b.context}, b.context);
        b.length_signal =
            bus.publish({b.name + "_length_m", "m", "length of the facets in contact of " + b.context}, b.context);
    }
    blocks_.push_back(std::move(b));
}

void ContactBlocks::resolve(const SignalBus& constants, int k) {
    ContactBlock& b = blocks_[k];
    if (!b.plane_from.empty()) b.constant = constants.resolve(b.plane_from, b.context + " plane_from");
}

void ContactBlocks::place_planes(System& sys, const SignalBus& constants) const {
    for (const ContactBlock& b : blocks_) {
        const double c = b.plane_from.empty() ? b.plane_at : constants.value(b.constant);
        if (!std::isfinite(c))
            throw Error(b.context + ": the contact plane position " +
                        (b.plane_from.empty() ? "" : "from '" + b.plane_from + "' ") + "is not finite");
        sys.contacts()[b.term].plane = c;
    }
}

double ContactBlocks::pressure(const System& sys, int k, int n, const Vector& u) const {
    const ContactTerm& c = sys.contacts()[blocks_[k].term];
    if (!std::isfinite(c.plane)) return 0.0;
    const Vec3 x = sys.mesh().nodes[n] + sys.dofs().node_vector(u, n);
    double p = 0, dp = 0;
    c.law->pressure(x.dot(c.normal) - c.plane, p, dp);
    return p;
}

const std::vector<int>& ContactBlocks::nodes(const System& sys, int k) const {
    if (nodes_.size() != blocks_.size()) nodes_.assign(blocks_.size(), {});
    std::vector<int>& list = nodes_[k];
    if (!list.empty()) return list;
    std::vector<char> seen(sys.mesh().nodes.size(), 0);
    for (int f : sys.contacts()[blocks_[k].term].facets) {
        const std::array<int, 3> n = sys.facets()[f].nodes();
        for (int i = 0; i < sys.dim(); ++i)
            if (!seen[n[i]]) seen[n[i]] = 1, list.push_back(n[i]);
    }
    return list;
}

void ContactBlocks::node_pressures(const System& sys, int k, const Vector& u, std::vector<double>& p) const {
    if (p.size() != sys.mesh().nodes.size()) p.assign(sys.mesh().nodes.size(), 0.0);
    for (int n : nodes(sys, k)) p[n] = pressure(sys, k, n, u);
}

void ContactBlocks::measure(const System& sys, const Vector& u, SignalBus& bus) const {
    for (int k = 0; k < static_cast<int>(blocks_.size()); ++k) {
        const ContactTerm& c = sys.contacts()[blocks_[k].term];
        node_pressures(sys, k, u, node_p_);  // once per node, not once per facet of the node
        double force = 0, length = 0;
        const int nf = sys.dim();  // nodes per facet
        for (int f : c.facets) {
            const OrientedFacet& of = sys.facets()[f];
            const std::array<int, 3> nodes = of.nodes();
            double sum = 0, top = 0;
            for (int i = 0; i < nf; ++i) {
                const double p = node_p_[nodes[i]];
                sum += p;
                top = std::max(top, p);
            }
            force += of.measure * sum / nf;  // ∫ of the P1 pressure over the facet
            if (top > 0) length += of.measure;
        }
        bus.set(blocks_[k].force_signal, force);
        bus.set(blocks_[k].length_signal, length);
    }
}

int ContactBlocks::index(const std::string& name) const {
    std::string list;
    for (size_t k = 0; k < blocks_.size(); ++k) {
        if (blocks_[k].name == name) return static_cast<int>(k);
        list += (list.empty() ? "" : ", ") + blocks_[k].name;
    }
    throw Error("there is no contact block named '" + name +
                "'; contact blocks of the deck: " + (list.empty() ? "(none)" : list));
}

}  // namespace vfsim
