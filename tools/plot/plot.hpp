#pragma once
// `vfsim plot DIR [DIR...] [-o OUT]`: the paper's figures from sweep folders. The figures are
// drawn by a Python 3 script with Debian's matplotlib (share/vfsim/plot_study.py next to the
// executable's prefix); this side only finds the script and hands the arguments over.
#include <filesystem>

namespace vfsim {

/// The plotting script: <exe dir>/../share/vfsim/plot_study.py (build tree and installed prefix).
std::filesystem::path plot_script_path();

/// Runs `/usr/bin/python3 -I <script> args...` in place of this process (execv); `args` are the
/// command-line words after "plot". Returns only on failure (missing arguments, script or
/// interpreter, or a failed exec), with the message printed and the exit status to use.
int plot_command(int nargs, char** args);

}  // namespace vfsim
