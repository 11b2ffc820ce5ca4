#include "plot/plot.hpp"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "plugins/loader.hpp"
#include "run/simulation.hpp"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

constexpr const char* python = "/usr/bin/python3";

constexpr const char* plot_usage = R"(usage: vfsim plot DIR [DIR...] [-o OUT]
  DIR   a folder written by `vfsim sweep` (study.csv and cases/<case>/); give the main grid,
        the isolation study and the independence study together to get every figure; a sweep
        of `vfsim onset` (command = "onset") gives fig_onset.png (onset pressure and frequency)
  OUT   where the PNGs and trends.md go (default: the first DIR/figures)
)";

}  // namespace

fs::path plot_script_path() {
    return (executable_dir() / ".." / "share" / "vfsim" / "plot_study.py").lexically_normal();
}

int plot_command(int nargs, char** args) {
    if (nargs < 1) {
        std::cerr << "vfsim: plot needs at least one sweep folder\n\n" << plot_usage;
        return exit_usage;
    }
    const fs::path script = plot_script_path();
    std::error_code ec;
    if (!fs::is_regular_file(script, ec)) {
        std::cerr << "vfsim: error: the plotting script is missing: " << script.string()
                  << " (it is copied there by the build and installed to share/vfsim; re-run cmake "
                     "or reinstall)\n";
        return exit_input_error;
    }
    if (::access(python, X_OK) != 0) {
        std::cerr << "vfsim: error: `vfsim plot` needs " << python
                  << " with matplotlib; install the Debian packages python3 and python3-matplotlib "
                     "(apt-get install python3-matplotlib)\n";
        return exit_input_error;
    }
    // -I: Debian's own modules only (no PYTHONPATH, no user site-packages shadowing them).
    const std::string script_s = script.string();
    std::vector<char*> argv = {const_cast<char*>(python), const_cast<char*>("-I"), const_cast<char*>(script_s.c_str())};
    for (int i = 0; i < nargs; ++i) argv.push_back(args[i]);
    argv.push_back(nullptr);
    std::cout.flush();
    std::cerr.flush();
    ::execv(python, argv.data());
    std::cerr << "vfsim: error: cannot run " << python << ": " << std::strerror(errno) << "\n";
    return exit_input_error;
}

}  // namespace vfsim
