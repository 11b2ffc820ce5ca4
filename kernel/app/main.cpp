// vfsim — the command line. Thin: parse the arguments and call the kernel library.
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <vfsim/error.hpp>

#include "input/deck.hpp"
#include "plugins/loader.hpp"
#include "run/describe.hpp"
#include "run/kernel_sections.hpp"
#include "run/simulation.hpp"

namespace {

const char* usage = R"(usage: vfsim <command> [options]

commands:
  run DECK [-o DIR] [--set key=value]... [--quiet]
                      solve the deck; results go to DIR (default: results/<deck name>)
  check DECK [--set key=value]...
                      load the plugins and validate the whole deck, then stop
  plugins             list the loaded plugin libraries and their types
  describe TYPE       print the parameters of a plugin type (or a kernel section such as
                      "[mesh]") as Markdown
  help                this text

Plugins are searched next to the executable (../lib/vfsim/plugins), then in the folders of
VFSIM_PLUGIN_PATH, then in the deck's [plugins] paths; [plugins] load adds libraries by path.
Exit status: 0 success, 1 input error, 2 usage error, 3 solver failure.
)";

struct Args {
    std::string command, target, out;
    std::vector<std::string> overrides;
    bool quiet = false;
};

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
        if (s == "-o" || s == "--output")
            a.out = value();
        else if (s == "--set")
            a.overrides.push_back(value());
        else if (s.rfind("--set=", 0) == 0)
            a.overrides.push_back(s.substr(6));
        else if (s == "--quiet" || s == "-q")
            a.quiet = true;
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

int cmd_describe(vfsim::PluginManager& pm, const std::string& name) {
    namespace sec = vfsim::sections;
    const std::vector<std::pair<std::string, vfsim::ParamList (*)()>> kernel = {
        {"[mesh]", sec::mesh},         {"[time]", sec::time},         {"[newmark]", sec::newmark},
        {"[newton]", sec::newton},     {"[static]", sec::statics},    {"[[dirichlet]]", sec::dirichlet},
        {"[[region]]", sec::region},   {"[[surface]]", sec::surface}, {"[[traction]]", sec::traction},
        {"[glottis]", sec::glottis},   {"[model]", sec::model},       {"[output]", sec::output}};
    bool found = false;
    for (const auto& [n, fn] : kernel)
        if (n == name || n == "[" + name + "]" || n == "[[" + name + "]]") {
            std::cout << "## `" << n << "` (kernel section)\n\n" << vfsim::params_markdown(fn());
            found = true;
        }
    for (const vfsim::TypeEntry* e : pm.registry().entries())
        if (name.empty() || e->name == name) {
            std::cout << vfsim::describe_markdown(*e) << "\n";
            found = true;
        }
    if (!found) {
        std::string valid;
        for (const vfsim::TypeEntry* e : pm.registry().entries()) valid += (valid.empty() ? "" : ", ") + e->name;
        throw vfsim::Error("unknown type '" + name + "'; known types: " + valid);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Args args;
    try {
        args = parse(argc, argv);
    } catch (const std::invalid_argument& e) {
        std::cerr << "vfsim: " << e.what() << "\n\n" << usage;
        return vfsim::exit_usage;
    }
    if (args.command == "help" || args.command == "--help" || args.command == "-h") {
        std::cout << usage;
        return 0;
    }
    try {
        vfsim::PluginManager pm;
        pm.load_default_folders();
        if (args.command == "plugins") return cmd_plugins(pm);
        if (args.command == "describe") return cmd_describe(pm, args.target);
        if (args.command == "run" || args.command == "check") {
            if (args.target.empty()) throw std::invalid_argument(args.command + " needs a deck file");
            vfsim::Deck deck = vfsim::Deck::load(args.target, args.overrides);
            vfsim::load_deck_plugins(pm, deck);
            vfsim::Simulation sim(pm, std::move(deck));
            if (args.command == "check") {
                std::cout << "vfsim: " << args.target << " is valid\n";
                return 0;
            }
            std::filesystem::path out =
                args.out.empty() ? std::filesystem::path("results") / std::filesystem::path(args.target).stem()
                                 : std::filesystem::path(args.out);
            return sim.run(out, !args.quiet);
        }
        throw std::invalid_argument("unknown command '" + args.command + "'");
    } catch (const std::invalid_argument& e) {
        std::cerr << "vfsim: " << e.what() << "\n\n" << usage;
        return vfsim::exit_usage;
    } catch (const vfsim::Error& e) {
        std::cerr << "vfsim: error: " << e.what() << "\n";
        return vfsim::exit_input_error;
    } catch (const std::exception& e) {
        std::cerr << "vfsim: error: " << e.what() << "\n";
        return vfsim::exit_input_error;
    }
}
