#include "analysis/modal_command.hpp"

#include <chrono>
#include <iostream>

#include <vfsim/error.hpp>

#include "analysis/analysis_args.hpp"
#include "analysis/analysis_record.hpp"
#include "analysis/modal_outputs.hpp"

namespace vfsim::analysis {

namespace fs = std::filesystem;
using Clock = AnalysisRecord::Clock;

namespace {

const char* usage = R"(usage: vfsim modal DECK [-n N] [-o DIR] [--set key=value]... [--quiet]

The lowest N (default 10) natural modes K φ = ω² M φ of the solid linearised about the deck's
static state (the swollen equilibrium `vfsim run` starts from; no flow, no contact), by
shift-invert Lanczos. Writes DIR (default results/<deck name>-modal): summary.json
(mode_<k>_frequency_hz, …), modes.csv, modes.pvd + modes/mode_NNN.vtu (ParaView; the time
slider steps through the modes), deck.resolved.toml, timing.json, run.log.
Exit status: 0 success, 1 input error, 2 usage error, 3 solver failure.
)";

int run_modal(const AnalysisArgs& args, int modes) {
    const auto t0 = Clock::now();
    PluginManager pm;
    pm.load_default_folders();
    Deck deck = Deck::load(args.deck, args.overrides);
    load_deck_plugins(pm, deck);
    BuildOptions free_bodies;
    free_bodies.require_supports = false;  // a free body's rigid modes are modes at 0 Hz
    Model m = build_model(pm.registry(), deck, free_bodies);
    System& sys = *m.system;
    AnalysisRecord rec(analysis_folder(args, "-modal"), deck, "modal", remove_previous_modal_results, t0);
    const fs::path& out = rec.folder();
    Summary& summary = rec.summary;
    Summary& timing = rec.timing;

    const StaticState st = rec.solve_static(m);
    if (!st.converged) return rec.finish("failed", exit_solver_failure);

    const auto t_modes = Clock::now();
    const ReducedSolid rs = linearise_solid(sys, st.u);
    ModalSettings ms;
    ms.modes = modes;
    const ModalResult r = solve_modes(rs, ms);
    timing.set("modal_s", seconds_since(t_modes));
    summary.set("free_dofs", static_cast<std::int64_t>(rs.free_dofs.size()));
    summary.set("stiffness_asymmetry", rs.asymmetry);
    summary.set("shift_rad2_s2", r.shift);
    summary.set("lanczos_restarts", r.restarts);
    summary.set("operator_applications", r.operations);
    if (!r.converged) return rec.fail("modal analysis failed: " + r.failure, exit_solver_failure);
    summary.set("modes", static_cast<std::int64_t>(r.eigenvalues.size()));
    for (int k = 0; k < r.eigenvalues.size(); ++k)
        summary.set("mode_" + std::to_string(k + 1) + "_frequency_hz", frequency_hz(r.eigenvalues[k]));
    const auto t_out = Clock::now();
    write_modes_csv(out / "modes.csv", sys, rs, r);
    write_mode_shapes(out, sys, rs, r, st.u);
    timing.set("output_s", seconds_since(t_out));
    rec.log.line("vfsim: " + std::to_string(r.eigenvalues.size()) +
                 " modes, f1 = " + std::to_string(frequency_hz(r.eigenvalues[0])) + " Hz (" +
                 std::to_string(r.restarts) + " Lanczos restarts)");
    return rec.finish("completed", exit_ok);
}

}  // namespace

int modal_command(int argc, char** argv) {
    AnalysisArgs args;
    int modes = 10;
    try {
        args = parse_analysis_args(argc, argv, {"-n", "--modes"});
        if (args.values.count("-n")) modes = positive_count("-n", args.values["-n"]);
        if (args.values.count("--modes")) modes = positive_count("--modes", args.values["--modes"]);
    } catch (const std::invalid_argument& e) {
        std::cerr << "vfsim: " << e.what() << "\n\n" << usage;
        return exit_usage;
    }
    if (args.help) {
        std::cout << usage;
        return exit_ok;
    }
    return with_run_exit_statuses([&] { return run_modal(args, modes); });
}

}  // namespace vfsim::analysis
