#pragma once
/// @file coupling.hpp
/// A coupling: a model outside the solid that the time loop exchanges data with once per
/// step (explicit, staggered coupling) — a quasi-steady channel flow, an acoustic duct, a
/// controller. Deck: one `[flow]` table or several `[[flow]]` tables, in deck order.
///
/// Life cycle, as the kernel calls it:
///
///   construction      from validated parameters (the factory); declares signals(),
///                     constants() and input_signals(), which may depend on the parameters
///   setup(s, r)       once, after the static state: the coupling's surface (reference and
///                     static positions), the body's extent; writes its constants (and any
///                     other static scalar) into r, which go to summary.json
///   start(in, out)    the level of the static state (step 0): fill the signals only. The
///                     explicit scheme applies no coupling load in the first step (p⁰ = 0).
///   evaluate(in, out) after every accepted solid step n → n+1, on the new positions: the
///                     trial output (signals, nodal pressures applied during step n+2) and a
///                     trial state; must not change the committed state
///   commit()          the step is accepted: the trial state becomes the state
///   discard()         the step is rejected (a later coupling of the chain failed, the step is
///                     cut and redone): forget the trial state
///   save_state()      checkpoint: the committed state as bytes; load_state() gets them back
///                     in a new process on an object built from the same parameters, after
///                     setup(); a restart must continue bitwise as the uninterrupted run
///
/// Chaining: `input_signals()` names signals of other plugins. Couplings are evaluated in deck
/// order; an input published by an earlier coupling has its value of the new level, one
/// published by a later coupling (or by this one) the value of the previous level. The contact
/// blocks' signals are measured when a level is recorded, after the couplings: a coupling
/// reads them one level late (NaN at the static level). So a flow
/// whose downstream pressure comes from a tract fed with the flow rate reads the tract's
/// pressure of level n while the tract reads the flow rate of level n+1.
///
/// Units: SI. In 2D the model is per unit depth (a flow rate in m²/s, a force in N/m).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <vfsim/postprocessor.hpp>
#include <vfsim/signals.hpp>
#include <vfsim/types.hpp>

namespace vfsim {

/// How the kernel orders the surface nodes it hands to a coupling.
enum class SurfaceOrder : int {
    none = 0,   ///< node order of the mesh (sorted node indices)
    chain = 1,  ///< 2D: the facets form one open chain, walked from the end nearest the origin
};

/// The facet group a coupling lives on, as the static state left it.
struct CouplingSurface {
    std::string group;                  ///< the facet group's name (`facets = "..."` of the deck block)
    int dim = 2;                        ///< dimension of the mesh (2 or 3)
    std::vector<int> nodes;             ///< mesh node indices, in the order asked for
    std::vector<Vec3> reference;        ///< reference coordinates of `nodes` (m)
    std::vector<Vec3> static_position;  ///< their positions in the static state (m)
    /// Named mesh points (point groups) that lie on the surface, with their index in `nodes`
    /// (e.g. {"separation-sup", 41}).
    std::vector<std::pair<std::string, int>> named_points;
    Vec3 body_max_reference = Vec3::Zero();  ///< componentwise maximum over all mesh nodes, reference (m)
    Vec3 body_max_static = Vec3::Zero();     ///< the same in the static state (m)
    /// The run's nominal time step Δt (s, `[time] dt`), for a coupling whose discretisation is
    /// tied to it (a wave-reflection duct); 0 where no time stepping follows. ABI 2.1.
    double dt = 0;
};

/// What a coupling gets at a level.
struct CouplingStep {
    int step = 0;                          ///< level index: 0 = the static state
    double t = 0;                          ///< time of the level (s)
    double dt = 0;                         ///< time step that led to it (s; the nominal Δt, also after a cut step)
    const std::vector<Vec3>* x = nullptr;  ///< current positions of the surface nodes (m), CouplingSurface order
    const double* inputs = nullptr;        ///< values of input_signals(), same order
};

/// What a coupling returns at a level.
struct CouplingOutput {
    /// Nodal pressure on the surface (Pa, CouplingSurface order, acting against the outward
    /// normal), applied as a follower load during the next step. Sized by the kernel; a
    /// coupling that loads its surface writes every entry at every evaluate() (the buffer keeps
    /// no meaning between calls), one that loads nothing leaves it.
    std::vector<double> pressure;
    double* signals = nullptr;  ///< values of signals(), same order (filled by the coupling)
};

class Coupling {
public:
    virtual ~Coupling();

    /// Per-level signals this coupling publishes (timeseries columns), fixed after construction.
    virtual SignalList signals() const { return {}; }
    /// Values fixed at setup that other blocks may name (they also go to summary.json).
    virtual SignalList constants() const { return {}; }
    /// Signals of other plugins this coupling reads at every level (see the file comment).
    virtual std::vector<std::string> input_signals() const { return {}; }
    /// Whether the kernel should apply `CouplingOutput::pressure` to the surface.
    virtual bool loads_surface() const { return true; }
    /// How the surface nodes should be ordered.
    virtual SurfaceOrder surface_order() const { return SurfaceOrder::none; }

    /// Once after the static state; throws vfsim::Error on a surface it cannot work on.
    /// Every constant of constants() must be written into r (r.scalar).
    virtual void setup(const CouplingSurface& s, Results& r) = 0;
    /// Signals of the static level (no load is applied from it). Never throws.
    virtual Status start(const CouplingStep& in, CouplingOutput& out) noexcept = 0;
    /// Trial output and state of a new level (see the file comment). Never throws.
    virtual Status evaluate(const CouplingStep& in, CouplingOutput& out) noexcept = 0;
    virtual void commit() noexcept {}
    virtual void discard() noexcept {}

    /// Checkpoint of the committed state (opaque bytes; doubles bit for bit). A coupling with
    /// state MUST implement both; the defaults suit a stateless one.
    virtual std::string save_state() const { return {}; }
    virtual void load_state(const std::string& state) { (void)state; }
};

/// One entry of a coupling's pressure derivative: ∂p_node/∂x_{wrt, component}, the change of
/// the nodal pressure at surface node `node` per unit motion of coordinate `component`
/// (0 = x, 1 = y, 2 = z) of surface node `wrt` (Pa/m). Indices are CouplingSurface order.
struct PressureSensitivity {
    int node = 0;
    int wrt = 0;
    int component = 0;
    double value = 0;  ///< Pa/m
};

/// Optional (plugin ABI 2.1): a coupling that loads its surface may also derive from this
/// interface to give the derivative of its nodal pressures with respect to the surface
/// positions. The analyses (`vfsim onset`: the flow-loaded equilibrium's Newton and the
/// linearised fold–flow system) use it where a coupling has it and take finite differences of
/// evaluate() otherwise; `vfsim conform` checks it against central differences. A separate
/// interface, not a new virtual of Coupling, so that the Coupling vtable of ABI 2.0 plugins is
/// unchanged (they load and run as before); the kernel finds it with dynamic_cast.
///
///     class MyFlow final : public vfsim::Coupling, public vfsim::PressureDerivative { ... };
class PressureDerivative {
public:
    virtual ~PressureDerivative();
    /// The derivative, at the positions in.x with in.inputs and the committed state held fixed,
    /// of the pressures evaluate(in, ·) would return: `out` is cleared and receives the nonzero
    /// entries (any order; repeated entries add up). Where the pressure is only piecewise
    /// smooth in x (a separation point that jumps from node to node, an area floor), the
    /// derivative of the piece that holds at in.x. Changes no state (not even the trial one).
    /// Returns what evaluate() would for the same input; never throws.
    virtual Status pressure_derivative(const CouplingStep& in, std::vector<PressureSensitivity>& out) noexcept = 0;
};

/// What TimeStepCheck::check_time_step() finds wrong: nothing (empty reason), or the reason
/// with the numbers and the fix, and the parameter key of the coupling's block it blames.
struct TimeStepRefusal {
    std::string key;     ///< e.g. "length"; empty: the block as a whole
    std::string reason;  ///< empty: the time step is fine
};

/// Optional (plugin ABI 2.2): a coupling whose discretisation is tied to the run's time step
/// (a wave-reflection duct, whose section count is 2L/(cΔt)) derives from this interface too,
/// so that the kernel checks the combination while it builds the model: `vfsim check` and the
/// run (before the static solve) refuse it with the key's file and line. Found with
/// dynamic_cast, as PressureDerivative is.
class TimeStepCheck {
public:
    virtual ~TimeStepCheck();
    /// Whether the coupling can run with the nominal time step dt (s); never throws.
    virtual TimeStepRefusal check_time_step(double dt) const noexcept = 0;
};

}  // namespace vfsim
