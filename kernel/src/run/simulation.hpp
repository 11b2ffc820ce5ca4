#pragma once
// One simulation built from a validated deck: the System with its plugin laws, the optional
// flow and contact, the static and Newmark drivers, and the outputs. Construction validates
// the whole deck against the plugins' declarations (this is `vfsim check`); run() solves and
// writes into an output folder.
//
// Run sequence (design.md §1, physics-spec §5–6):
//   static equilibrium by load stepping (no fluid, no contact)
//   → symmetry plane Y_mid = y_max + half_gap, contact plane Y_c = Y_mid − offset,
//     A_lb = 2·offset (y_max from the reference or the static configuration)
//   → Newmark steps; after each, the flow is evaluated on the new geometry and its pressure
//     is applied during the next step (explicit coupling, pressure lagged one step, p⁰ = 0).
//
// Robustness (design: "Robustness"):
//   [failure] policy = "stop": a failed step (Newton failure, non-finite residual, J ≤ 0 in a
//     cell) ends the run with the results up to the last good step (exit 3); "cut_step" redoes
//     it as two half steps, recursively down to Δt / 2^max_cuts, with the flow pressure of
//     level n, and goes on at the nominal Δt (summary key cut_steps, one log line per cut step).
//   Checkpoints (run/checkpoint.hpp) every N steps and when interrupted; a restart continues
//     bitwise as the uninterrupted run. SIGINT/SIGTERM stop after the current step (exit 4).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <vfsim/flow.hpp>

#include "drivers/newmark.hpp"
#include "fem/system.hpp"
#include "input/deck.hpp"
#include "plugins/loader.hpp"
#include "solve/newton.hpp"

namespace vfsim {

/// Exit codes of `vfsim run`.
enum ExitCode {
    exit_ok = 0,
    exit_input_error = 1,     ///< bad deck, mesh or plugin; a restart refused
    exit_usage = 2,           ///< bad command line
    exit_solver_failure = 3,  ///< the static solve, a time step or the flow failed
    exit_interrupted = 4,     ///< SIGINT/SIGTERM: stopped cleanly after a step, resumable
};

/// How run() runs.
struct RunOptions {
    bool progress = true;      ///< a progress line on stderr every 2 s
    int checkpoint_every = 0;  ///< write out_dir/checkpoint.bin every N steps (0: only when interrupted)
    /// Continue from out_dir/checkpoint.bin; without checkpoint_every the checkpoint's
    /// interval goes on. The result is bitwise the one of an uninterrupted run.
    bool restart = false;
};

/// Read `[plugins]` of a deck and load what it names (before the deck can be validated).
void load_deck_plugins(PluginManager& pm, Deck& deck);

class Simulation {
public:
    /// Validates the deck and builds the model; throws vfsim::Error with file:line:col.
    Simulation(PluginManager& plugins, Deck deck);
    ~Simulation();
    /// Solve and write the outputs into out_dir. Returns an ExitCode; throws vfsim::Error on
    /// bad input, including a checkpoint that does not belong to this deck and mesh.
    int run(const std::filesystem::path& out_dir, const RunOptions& options);
    int run(const std::filesystem::path& out_dir, bool progress);
    const Deck& deck() const { return deck_; }
    System& system() { return *system_; }

private:
    struct Impl;
    Deck deck_;
    std::unique_ptr<System> system_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace vfsim
