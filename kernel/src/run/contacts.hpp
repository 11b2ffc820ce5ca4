#pragma once
// The contact blocks of a run ([contact] / [[contact]]): a rigid plane {x : x·n = c} against a
// facet group, with a contact law p_c(δ) (vfsim/contact.hpp). The plane's position c is a
// number of the deck (`plane_at`) or a constant another block publishes (`plane_from`); it is
// set after the static state, which is solved without contact. Each block publishes its
// resultant force and contact length as signals, `<name>_force_n_per_m` and `<name>_length_m`
// (in 3D `<name>_force_n` and `<name>_area_m2`), measured from the nodal pressures of the law
// at every stored level.
#include <string>
#include <vector>

#include <vfsim/contact.hpp>

#include "fem/system.hpp"
#include "run/signal_bus.hpp"

namespace vfsim {

struct ContactBlock {
    std::string name;        ///< `name` of the block (signal prefix, RunSetup::contact())
    std::string context;     ///< "[[contact]] #1 (<type>)", for messages
    int term = -1;           ///< index into System::contacts()
    double plane_at = 0;     ///< c (m) when plane_from is empty
    std::string plane_from;  ///< constant that gives c
    int constant = -1;       ///< its slot on the constants bus
    int force_signal = -1, length_signal = -1;
};

class ContactBlocks {
public:
    /// Add a block whose term is already in the system (of dimension `dim`); publishes its two
    /// signals. Throws vfsim::Error on a second block of the same name.
    void add(ContactBlock b, int dim, SignalBus& bus);
    /// Resolve block k's `plane_from` (after every coupling is added); throws vfsim::Error.
    void resolve(const SignalBus& constants, int k);
    /// Put every plane at its position (after the static state and the couplings' setup).
    void place_planes(System& sys, const SignalBus& constants) const;
    /// Force (N/m) and contact length (m) of every block at displacement u, onto the bus.
    /// Const, but it fills scratch members: one ContactBlocks per run, not shared by threads.
    void measure(const System& sys, const Vector& u, SignalBus& bus) const;
    /// p_c (Pa) of the law of block k at node n for displacement u; 0 before the plane is placed.
    double pressure(const System& sys, int k, int node, const Vector& u) const;
    /// pressure() at every node of block k's facets into p[node] (p sized to the mesh's nodes;
    /// the other entries are left as they are): each node once, where a per-facet loop meets
    /// every node twice in 2D.
    void node_pressures(const System& sys, int k, const Vector& u, std::vector<double>& p) const;

    const std::vector<ContactBlock>& blocks() const { return blocks_; }
    /// Index of the block `name`; throws vfsim::Error listing the blocks.
    int index(const std::string& name) const;

private:
    const std::vector<int>& nodes(const System& sys, int k) const;  ///< block k's nodes, each once
    std::vector<ContactBlock> blocks_;
    mutable std::vector<std::vector<int>> nodes_;  ///< per block, built on first use
    mutable std::vector<double> node_p_;           ///< measure()'s nodal pressures (Pa)
};

}  // namespace vfsim
