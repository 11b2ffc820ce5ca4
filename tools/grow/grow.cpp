#include "grow/grow.hpp"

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

constexpr const char* grow_usage = R"(usage: vfsim grow STUDY.toml [-o DIR] [--quiet] [--neutral]
  STUDY  a growth study file (README "Growth studies"; e.g. inputs/studies/growth_2d.toml)
  DIR    the study folder (default: results/<study name>); run the same command again to
         resume an interrupted study from its last finished voicing run
  --neutral  only the linearised growth rate K* (spec B9) from three voicing runs into
             DIR/neutral/ and DIR/neutral.json
)";

}  // namespace

fs::path grow_script_path() {
    return (executable_dir() / ".." / "share" / "vfsim" / "grow" / "grow_study.py").lexically_normal();
}

int grow_command(int nargs, char** args) {
    if (nargs < 1) {
        std::cerr << "vfsim: grow needs a study file\n\n" << grow_usage;
        return exit_usage;
    }
    if (std::strcmp(args[0], "-h") == 0 || std::strcmp(args[0], "--help") == 0) {
        std::cout << grow_usage;
        return 0;
    }
    const fs::path script = grow_script_path();
    std::error_code ec;
    if (!fs::is_regular_file(script, ec)) {
        std::cerr << "vfsim: error: the growth driver is missing: " << script.string()
                  << " (it is copied there by the build and installed to share/vfsim/grow; re-run cmake "
                     "or reinstall)\n";
        return exit_input_error;
    }
    if (::access(python, X_OK) != 0) {
        std::cerr << "vfsim: error: `vfsim grow` needs " << python << " (Debian package python3)\n";
        return exit_input_error;
    }
    const std::string script_s = script.string();
    const std::string exe = (executable_dir() / "vfsim").string();
    std::vector<char*> argv = {const_cast<char*>(python), const_cast<char*>("-I"), const_cast<char*>(script_s.c_str()),
                               const_cast<char*>("--vfsim"), const_cast<char*>(exe.c_str())};
    for (int i = 0; i < nargs; ++i) argv.push_back(args[i]);
    argv.push_back(nullptr);
    std::cout.flush();
    std::cerr.flush();
    ::execv(python, argv.data());
    std::cerr << "vfsim: error: cannot run " << python << ": " << std::strerror(errno) << "\n";
    return exit_input_error;
}

}  // namespace vfsim
