#pragma once
// The model of one run, built from a validated deck (this is `vfsim check`): the System with
// its plugin laws (regions, surfaces, tractions, Dirichlet constraints), the couplings and
// contact blocks with their signals, the probes and postprocessors, and the settings of the
// drivers. Building it validates the whole deck against the kernel's section declarations
// (input/sections.hpp) and the plugins' own; every error names file:line:col.
#include <memory>
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

#include "fem/system.hpp"
#include "input/deck.hpp"
#include "plugins/loader.hpp"
#include "run/contacts.hpp"
#include "run/couplings.hpp"
#include "run/signal_bus.hpp"
#include "solve/newton.hpp"

namespace vfsim {

/// Driver settings, each read from its deck section (the defaults live in input/sections.cpp).
struct RunSettings {
    bool dynamic = false;  ///< [time] t_end > 0
    double dt = 0, t_end = 0;
    int steps = 0;  ///< round(t_end / dt)
    double gamma = 0, beta = 0;
    NewtonSettings newton;
    bool contact_update = false;            ///< [newton] contact_update = "woodbury" (fem/contact_update.hpp)
    bool reference_convergence = false;     ///< [newton] convergence = "reference" (Newmark::use_reference_convergence)
    LuOrdering ordering = LuOrdering::amd;  ///< [newton] ordering, `auto` resolved by the mesh's dimension
    int load_steps = 0;
    bool static_reuse = false;  ///< [static] jacobian = "reuse"
    bool cut_step = false;      ///< [failure] policy = "cut_step"
    int max_cuts = 0;
    int fields_every = 0;
};

/// A mesh point whose displacement is a timeseries column.
struct Probe {
    std::string name;
    int node = -1;
};

/// A dead load that acts in the static phase, the dynamic phase or both.
struct TractionPhase {
    int term = -1;
    std::string active;  ///< "always", "static", "dynamic"
};

struct Model {
    RunSettings settings;
    std::unique_ptr<System> system;
    SignalBus signals{"signal"};
    SignalBus constants{"constant"};
    Couplings couplings;
    ContactBlocks contacts;
    std::vector<Probe> probes;
    std::vector<TractionPhase> traction_phases;
    std::vector<std::shared_ptr<Postprocessor>> post;
    std::vector<std::string> post_context;  ///< "[[postprocess]] #2 (<type>)" per postprocessor
    /// Material parameters given per cell ([[region]] cell_parameter, run/cell_parameter.hpp):
    /// ("cell_parameter_<name>", one value per mesh cell) for every fields/*.vtu.
    std::vector<std::pair<std::string, std::vector<double>>> cell_fields;
    /// Scalars fixed when the model is built (the per-cell parameter's mean, min, max) for summary.json.
    std::vector<std::pair<std::string, double>> summary_scalars;

    /// Switch the dead loads to the static (false) or the dynamic (true) phase.
    void set_traction_phase(bool dynamic_phase);
};

/// Read `[plugins]` of a deck and load what it names (before the deck can be validated).
void load_deck_plugins(PluginManager& pm, Deck& deck);

/// What build_model() may allow beyond a model for `vfsim run`.
struct BuildOptions {
    /// Refuse a model whose Dirichlet constraints leave a rigid motion free (run/model_checks.hpp).
    /// Off for analyses where a free body is meaningful (the rigid modes of a modal analysis).
    bool require_supports = true;
};

/// Validate the deck and build the model; throws vfsim::Error with file:line:col. Also refuses
/// models that are wrong but would run (run/model_checks.hpp).
Model build_model(const Registry& reg, Deck& deck, const BuildOptions& options = {});

}  // namespace vfsim
