#pragma once
// The version of this build of vfsim, for `vfsim --version`, run.log and summary.json.
#include <string>

namespace vfsim {

/// "0.1.0" (the CMake project version), followed by " (git <describe>)" when the tree is a git
/// checkout: `git describe --always --dirty` at the time of the build.
std::string version_string();

}  // namespace vfsim
