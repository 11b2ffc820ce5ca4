#pragma once
// `vfsim grow STUDY.toml [-o DIR] [--quiet]`: a swelling-growth ("vicious cycle") study,
// physics-spec-3d-growth.md Part B. The driver is a Python 3 script of the standard library
// (share/vfsim/grow/grow_study.py next to the executable's prefix) that runs every voicing run
// as a child `vfsim run` of this executable; this side finds the script and hands over.
#include <filesystem>

namespace vfsim {

/// The driver: <exe dir>/../share/vfsim/grow/grow_study.py (build tree and installed prefix).
std::filesystem::path grow_script_path();

/// Runs `/usr/bin/python3 -I <script> --vfsim <this executable> args...` in place of this
/// process (execv); `args` are the command-line words after "grow". Returns only on failure
/// (missing arguments, script or interpreter, or a failed exec) with the exit status to use.
int grow_command(int nargs, char** args);

}  // namespace vfsim
