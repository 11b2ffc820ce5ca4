#pragma once
// The couplings of a run ([flow] blocks, vfsim/coupling.hpp) and the staggered scheme that
// drives them: after every accepted solid step each coupling is evaluated on the new
// positions, in deck order (a trial), then all are committed together; a failure of any of
// them discards every trial of the level, so a redone (cut) step starts from the same state.
// A committed coupling's nodal pressures load its facets during the next step.
#include <memory>
#include <string>
#include <vector>

#include <vfsim/coupling.hpp>

#include "fem/system.hpp"
#include "run/signal_bus.hpp"

namespace vfsim {

/// One [flow] block: a coupling on a facet group.
struct CouplingBlock {
    std::string context;  ///< "[[flow]] #1 (<type>)", for messages
    std::shared_ptr<Coupling> law;
    std::string group;         ///< facet group
    std::vector<int> facets;   ///< its oriented facets (indices into System::facets)
    int pressure_term = -1;    ///< index into System::pressures when the coupling loads the surface
    CouplingSurface surface;   ///< filled at setup()
    std::vector<int> outputs;  ///< bus slots of law->signals()
    std::vector<int> inputs;   ///< bus slots of law->input_signals()
    // Work arrays of an evaluation (sized once: no allocation in the time loop).
    std::vector<Vec3> x;
    std::vector<double> in_values, out_values;
    CouplingOutput out;
};

class Couplings {
public:
    /// Add a block: its surface nodes are ordered now (a facet group that is not what the
    /// coupling asks for is an input error), and its signals published on `bus`, so later
    /// blocks and postprocessors can name them. Throws vfsim::Error.
    void add(const System& sys, CouplingBlock b, SignalBus& bus, SignalBus& constants);
    /// Resolve block k's input signals (after all blocks are added); throws vfsim::Error
    /// listing the published signals.
    void resolve_inputs(const SignalBus& bus, int k);

    /// After the static state u: order each surface, set the couplings up (their static
    /// scalars go to `summary`, their constants to `constants`). Throws vfsim::Error.
    void setup(System& sys, const Vector& u, double dt, Results& summary, SignalBus& constants);
    /// Signals of the static level (step 0). Returns false with `why` on a failed coupling.
    bool start(const System& sys, const Vector& u, double t, SignalBus& bus, std::string& why);
    /// Trial evaluation of every coupling at a new level, in deck order, with its signals on
    /// the bus. On a failure every trial of the level is discarded, the bus is as before, and
    /// `why` names the coupling.
    bool evaluate(const System& sys, const Vector& u, int step, double t, double dt, SignalBus& bus, std::string& why);
    /// Accept the level: commit each coupling's state and put its pressures on its facets.
    void commit(System& sys);

    /// Block k's coupling has the optional vfsim::PressureDerivative (ABI 2.1).
    bool has_pressure_derivative(int k) const;
    /// ∂p/∂x (Pa/m, vfsim::PressureSensitivity in block k's surface order) of block k's
    /// coupling at displacement u, its inputs read from `bus` and held fixed. Returns false with
    /// `why` naming the coupling when it fails or has no derivative. Changes no state.
    bool pressure_derivative(const System& sys, const Vector& u, int k, const SignalBus& bus,
                             std::vector<PressureSensitivity>& out, std::string& why);

    /// Checkpoint: each coupling's committed state, and the pressures of the next step.
    std::vector<std::string> save_states() const;
    void load_states(const std::vector<std::string>& states);

    const std::vector<CouplingBlock>& blocks() const { return blocks_; }
    bool empty() const { return blocks_.empty(); }

private:
    void gather_positions(const System& sys, const Vector& u, CouplingBlock& b) const;
    std::vector<CouplingBlock> blocks_;
    std::vector<double> bus_before_;  ///< bus values before a trial, restored on a failure
};

}  // namespace vfsim
