#include "analysis/analysis_args.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "io/io_error.hpp"
#include "run/simulation.hpp"

namespace vfsim::analysis {

AnalysisArgs parse_analysis_args(int argc, char** argv, const std::vector<std::string>& options) {
    AnalysisArgs a;
    for (int i = 0; i < argc; ++i) {
        const std::string s = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument("option " + s + " needs a value");
            return argv[++i];
        };
        const auto eq = s.find('=');
        const std::string name = s.rfind("--", 0) == 0 && eq != std::string::npos ? s.substr(0, eq) : s;
        const bool inline_value = name.size() != s.size();
        if (s == "-h" || s == "--help")
            a.help = true;
        else if (name == "-o" || name == "--output")
            a.out = inline_value ? s.substr(eq + 1) : value();
        else if (name == "--set")
            a.overrides.push_back(inline_value ? s.substr(eq + 1) : value());
        else if (s == "--quiet" || s == "-q")
            a.quiet = true;
        else if (std::find(options.begin(), options.end(), name) != options.end())
            a.values[name] = inline_value ? s.substr(eq + 1) : value();
        else if (!s.empty() && s[0] == '-')
            throw std::invalid_argument("unknown option " + s);
        else if (a.deck.empty())
            a.deck = s;
        else
            throw std::invalid_argument("unexpected argument " + s);
    }
    if (a.deck.empty() && !a.help) throw std::invalid_argument("missing the deck file");
    return a;
}

int positive_count(const std::string& option, const std::string& text) {
    std::size_t used = 0;
    long v = 0;
    try {
        v = std::stol(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || v < 1 || v > 100000)
        throw std::invalid_argument("option " + option + " needs a whole number >= 1, got '" + text + "'");
    return static_cast<int>(v);
}

double real_value(const std::string& option, const std::string& text) {
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(v))
        throw std::invalid_argument("option " + option + " needs a number, got '" + text + "'");
    return v;
}

int with_run_exit_statuses(const std::function<int()>& analysis) {
    try {
        return analysis();
    } catch (const OutputBusy& e) {
        std::cerr << "vfsim: error: " << e.what() << "\n";
        return exit_output_busy;
    } catch (const OutputError& e) {
        std::cerr << "vfsim: error: " << e.what() << "\n";
        return exit_output_error;
    } catch (const std::exception& e) {
        std::cerr << "vfsim: error: " << e.what() << "\n";
        return exit_input_error;
    }
}

}  // namespace vfsim::analysis
