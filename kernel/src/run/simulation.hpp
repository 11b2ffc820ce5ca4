#pragma once
// One simulation: the Model built from a validated deck (run/model.hpp) and its run into an
// output folder. The run is in parts, each in its own unit:
//
//   model       run/model.*       deck → System, couplings, contacts, probes, postprocessors
//   static      drivers/static_solve.*   equilibrium by load stepping (no coupling, no contact)
//   coupling    run/couplings.*   set up on the static state; staggered, one step lagged
//   time steps  run/time_loop.*   Newmark with the failure policy and the coupling
//   outputs     run/outputs.*     run.log, timeseries.csv, fields, postprocessors
//   control     run/restart.*, run/checkpoint.*, run/interrupt.*, here: restart,
//               checkpoints, signals (SIGINT/SIGTERM finish the step, exit 4), progress, timing
#include <filesystem>
#include <memory>
#include <string>

#include "input/deck.hpp"
#include "plugins/loader.hpp"
#include "run/model.hpp"

namespace vfsim {

/// Exit codes of `vfsim run`.
enum ExitCode {
    exit_ok = 0,
    exit_input_error = 1,     ///< bad deck, mesh or plugin; a restart refused
    exit_usage = 2,           ///< bad command line
    exit_solver_failure = 3,  ///< the static solve, a time step or a coupling failed
    exit_interrupted = 4,     ///< SIGINT/SIGTERM: stopped cleanly after a step, resumable
    // 5 is `vfsim conform`'s: a conformance check failed (tools/conform/conform.hpp).
    exit_output_error = 6,  ///< a write failed (disk full, file too large), or the output folder
                            ///< cannot be used (a file, not a vfsim run folder): OutputError
    exit_output_busy = 7,   ///< another run is writing into the output folder now: OutputBusy
};

/// How run() runs.
struct RunOptions {
    bool progress = true;      ///< a progress line on stderr every 2 s
    int checkpoint_every = 0;  ///< write out_dir/checkpoint.bin every N steps (0: only when interrupted)
    /// Continue from out_dir/checkpoint.bin; without checkpoint_every the checkpoint's
    /// interval goes on. The result is bitwise the one of an uninterrupted run.
    bool restart = false;
};

class Simulation {
public:
    /// Validates the deck and builds the model; throws vfsim::Error with file:line:col.
    Simulation(PluginManager& plugins, Deck deck);
    ~Simulation();
    /// Solve and write the outputs into out_dir. Returns an ExitCode; throws vfsim::Error on
    /// bad input, including a checkpoint that does not belong to this deck and mesh, and
    /// OutputError / OutputBusy (io/io_error.hpp) when out_dir cannot be claimed (run/run_folder.hpp)
    /// or a write fails. "completed" is written only after every result is.
    int run(const std::filesystem::path& out_dir, const RunOptions& options);
    int run(const std::filesystem::path& out_dir, bool progress);
    const Deck& deck() const { return deck_; }
    System& system() { return *model_.system; }
    const Model& model() const { return model_; }
    /// The model itself, for tools that drive its parts (bench/floor_kernel.cpp).
    Model& model() { return model_; }

private:
    Deck deck_;
    Model model_;
};

}  // namespace vfsim
