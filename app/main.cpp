// vfsim — the command line. Thin: parse the arguments and call the kernel library or a tool.
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <vfsim/error.hpp>

// The kernel (vfsim::kernel_internal) ...
#include "input/deck.hpp"
#include "input/sections.hpp"
#include "io/io_error.hpp"
#include "io/printable.hpp"
#include "plugins/loader.hpp"
#include "run/deck_check.hpp"
#include "run/simulation.hpp"
#include "version.hpp"
// ... and the tools on top of it (tools/).
#include "analysis/modal_command.hpp"
#include "analysis/onset_command.hpp"
#include "conform/conform.hpp"
#include "docs/describe.hpp"
#include "docs/schema.hpp"
#include "grow/grow.hpp"
#include "plot/plot.hpp"
#include "sweep/sweep.hpp"

namespace {

const char* usage = R"(usage: vfsim <command> [options]

commands:
  run DECK [-o DIR] [--set key=value]... [--quiet] [--checkpoint-every N] [--restart]
                      solve the deck; results go to DIR (default: results/<deck name>)
                      --checkpoint-every N  write DIR/checkpoint.bin every N time steps
                      --restart             continue from DIR/checkpoint.bin (same deck, mesh
                                            and --set options; refused otherwise); the result
                                            is bitwise that of an uninterrupted run
  check DECK [--set key=value]... [--no-deck-plugins]
                      load the plugins and validate the whole deck, then stop
                      --no-deck-plugins  do not load the libraries the deck's [plugins] names
                                         (a deck is code: they run when loaded); check what
                                         does not need them and list what was skipped
  plugins             list the loaded plugin libraries and their types
  describe NAME       print the parameters of a plugin type or a kernel section (such as
                      "mesh" or "[[region]]") as Markdown; without NAME, every section and
                      every plugin type
  conform LIB.so [--type NAME] [--seed N]
                      run the conformance checks on the types of a plugin library, at the
                      example values and over parameter sets drawn from the declared ranges
                      (exit 5 when a check fails)
  schema [-o FILE]    write a JSON Schema of the deck (kernel sections, every plugin type)
  plot DIR [DIR...] [-o OUT]
                      the paper's figures (PNG) and trends.md from sweep folders
  sweep STUDY.toml [-o DIR] [-j N]
                      run a parameter study: every case in parallel, then DIR/study.csv
  grow STUDY.toml [-o DIR]
                      a swelling-growth study: compensated voicing runs, damage-driven growth
                      and healing of a per-cell swelling field, resumable (vfsim grow -h)
  modal DECK [-n N] [-o DIR] [--set key=value]...
                      the lowest N natural modes about the deck's static state (vfsim modal -h)
  onset DECK [--p-min P] [--p-max P] [-o DIR] [--set key=value]...
                      the phonation onset pressure from linear stability (vfsim onset -h)
  help                this text
  --version           the version of this build

Plugins are searched next to the executable (../lib/vfsim/plugins), then in the folders of
VFSIM_PLUGIN_PATH, then in the deck's [plugins] paths; [plugins] load adds libraries by path.
A deck is code: its [plugins] libraries run native code when loaded, also under check.
VFSIM_NO_DECK_PLUGINS=1 forbids them for every command (check then works as --no-deck-plugins).
SIGINT or SIGTERM during the time steps stops after the current step with the results so far,
a checkpoint and the command that resumes the run (a second signal ends it at once).
Exit status: 0 success, 1 input error (also a refused restart), 2 usage error, 3 solver
failure (results up to the last good step are written), 4 interrupted by SIGINT/SIGTERM,
6 output error (a write failed, e.g. disk full; or -o is a file or a non-empty folder that
is not a vfsim run folder), 7 another run is writing into the output folder now.
)";

struct Args {
    std::string command, target, out;
    bool out_given = false;  ///< -o was given (maybe as ""), as opposed to the default folder
    bool no_deck_plugins = false;
    std::vector<std::string> overrides;
    bool quiet = false;
    int checkpoint_every = 0;
    bool restart = false;
};

int positive_int(const std::string& option, const std::string& text) {
    std::size_t used = 0;
    long v = 0;
    try {
        v = std::stol(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || v < 1 || v > 1000000000)
        throw std::invalid_argument("option " + option + " needs a whole number >= 1, got '" + text + "'");
    return static_cast<int>(v);
}

Args parse(int argc, char** argv) {
    Args a;
    if (argc < 2) throw std::invalid_argument("missing command");
    a.command = argv[1];
    for (int i = 2; i < argc; ++i) {
        std::string s = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument("option " + s + " needs a value");
            return argv[++i];
        };
        if (s == "-o" || s == "--output") {
            a.out = value();
            a.out_given = true;
            if (a.out.empty()) throw std::invalid_argument("option " + s + " needs a folder, got an empty name");
        } else if (s == "--no-deck-plugins")
            a.no_deck_plugins = true;
        else if (s == "--set")
            a.overrides.push_back(value());
        else if (s.rfind("--set=", 0) == 0)
            a.overrides.push_back(s.substr(6));
        else if (s == "--quiet" || s == "-q")
            a.quiet = true;
        else if (s == "--checkpoint-every")
            a.checkpoint_every = positive_int(s, value());
        else if (s.rfind("--checkpoint-every=", 0) == 0)
            a.checkpoint_every = positive_int("--checkpoint-every", s.substr(19));
        else if (s == "--restart")
            a.restart = true;
        else if (!s.empty() && s[0] == '-')
            throw std::invalid_argument("unknown option " + s);
        else if (a.target.empty())
            a.target = s;
        else
            throw std::invalid_argument("unexpected argument " + s);
    }
    return a;
}

int cmd_plugins(vfsim::PluginManager& pm) {
    std::cout << "plugin folders searched:\n";
    for (const auto& d : pm.searched()) std::cout << "  " << d << "\n";
    std::cout << "libraries:\n";
    for (const auto& l : pm.loaded()) std::cout << "  " << l.name << " " << l.version << "  " << l.path << "\n";
    std::cout << "types:\n";
    for (const vfsim::TypeEntry* e : pm.registry().entries())
        std::cout << "  " << vfsim::to_string(e->kind) << "  " << e->name << "  — " << e->summary << "\n";
    return 0;
}

/// The usage text with the deck's sections, from the section table. Appended piecewise: joined
/// with operator+ the strings trip GCC 12's bogus -Wrestrict at -O3.
std::string usage_text() {
    std::string u = usage;
    u += "\ndeck sections (vfsim describe NAME):";
    std::size_t width = 36;
    for (const vfsim::Section& s : vfsim::deck_sections()) {
        const std::string h = s.heading();
        if (width + 1 + h.size() > 94) {
            u += "\n ";
            width = 1;
        }
        u += ' ';
        u += h;
        width += 1 + h.size();
    }
    u += '\n';
    return u;
}

/// An error message for the terminal: the bytes of a bad file it quotes are escaped.
void print_error(const std::exception& e) { std::cerr << "vfsim: error: " << vfsim::printable(e.what(), true) << "\n"; }

int cmd_check(vfsim::PluginManager& pm, vfsim::Deck& deck, const Args& args) {
    const bool allow = !args.no_deck_plugins && !vfsim::deck_plugins_forbidden_by_environment();
    const vfsim::DeckCheck r = vfsim::check_deck(pm, deck, allow);
    if (allow) {
        std::cout << "vfsim: " << args.target << " is valid\n";
        return 0;
    }
    const char* why = args.no_deck_plugins ? "--no-deck-plugins" : "VFSIM_NO_DECK_PLUGINS is set";
    for (const std::string& e : r.not_loaded) std::cout << "vfsim: not loaded (" << why << "): [plugins] " << e << "\n";
    if (r.complete) {
        std::cout << "vfsim: " << args.target << " is valid"
                  << (r.not_loaded.empty() ? "" : " (its types are all in the default plugins)") << "\n";
        return 0;
    }
    for (const std::string& k : r.skipped)
        std::cout << "vfsim: skipped: " << vfsim::printable(k, true) << ": no loaded plugin has it\n";
    std::cout << "vfsim: " << args.target
              << ": checked without the deck's plugin libraries: the kernel sections and the mesh are valid; the "
                 "model (the skipped types and what uses them) is not checked. `vfsim check "
              << args.target << "` loads the libraries (native code) and checks everything\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc >= 2 && std::strcmp(argv[1], "conform") == 0) return vfsim::conform::conform_command(argc - 2, argv + 2);
    if (argc >= 2 && std::strcmp(argv[1], "schema") == 0) return vfsim::schema_command(argc - 2, argv + 2);
    if (argc >= 2 && std::strcmp(argv[1], "plot") == 0) return vfsim::plot_command(argc - 2, argv + 2);
    if (argc >= 2 && std::strcmp(argv[1], "grow") == 0) return vfsim::grow_command(argc - 2, argv + 2);
    if (argc >= 2 && std::strcmp(argv[1], "modal") == 0) return vfsim::analysis::modal_command(argc - 2, argv + 2);
    if (argc >= 2 && std::strcmp(argv[1], "onset") == 0) return vfsim::analysis::onset_command(argc - 2, argv + 2);
    if (argc >= 2 && std::strcmp(argv[1], "sweep") == 0) return vfsim::sweep::sweep_command(argc - 2, argv + 2);
    Args args;
    try {
        args = parse(argc, argv);
    } catch (const std::invalid_argument& e) {
        std::cerr << "vfsim: " << e.what() << "\n\n" << usage_text();
        return vfsim::exit_usage;
    }
    if (args.command == "help" || args.command == "--help" || args.command == "-h") {
        std::cout << usage_text();
        return 0;
    }
    if (args.command == "--version" || args.command == "version") {
        std::cout << "vfsim " << vfsim::version_string() << "\n";
        return 0;
    }
    try {
        vfsim::PluginManager pm;
        pm.load_default_folders();
        if (args.command == "plugins") return cmd_plugins(pm);
        if (args.command == "describe") return vfsim::describe_command(pm, args.target);
        if (args.command == "run" || args.command == "check") {
            if (args.target.empty()) throw std::invalid_argument(args.command + " needs a deck file");
            if (args.command == "check" && (args.checkpoint_every > 0 || args.restart || args.out_given))
                throw std::invalid_argument("-o, --checkpoint-every and --restart belong to 'run'");
            if (args.command == "run" && args.no_deck_plugins)
                throw std::invalid_argument("--no-deck-plugins belongs to 'check' (a run needs the deck's plugins)");
            vfsim::Deck deck = vfsim::Deck::load(args.target, args.overrides);
            if (args.command == "check") return cmd_check(pm, deck, args);
            vfsim::refuse_deck_plugins_if_forbidden(deck);
            vfsim::load_deck_plugins(pm, deck);
            vfsim::Simulation sim(pm, std::move(deck));
            std::filesystem::path out =
                args.out.empty() ? std::filesystem::path("results") / std::filesystem::path(args.target).stem()
                                 : std::filesystem::path(args.out);
            vfsim::RunOptions opt;
            opt.progress = !args.quiet;
            opt.checkpoint_every = args.checkpoint_every;
            opt.restart = args.restart;
            return sim.run(out, opt);
        }
        throw std::invalid_argument("unknown command '" + args.command + "'");
    } catch (const std::invalid_argument& e) {
        std::cerr << "vfsim: " << vfsim::printable(e.what(), true) << "\n\n" << usage_text();
        return vfsim::exit_usage;
    } catch (const vfsim::OutputBusy& e) {
        print_error(e);
        return vfsim::exit_output_busy;
    } catch (const vfsim::OutputError& e) {
        print_error(e);
        return vfsim::exit_output_error;
    } catch (const std::exception& e) {  // vfsim::Error and anything else: the input
        print_error(e);
        return vfsim::exit_input_error;
    }
}
