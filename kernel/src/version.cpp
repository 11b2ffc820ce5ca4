#include "version.hpp"

#include "vfsim_git_describe.h"  // generated at build time: VFSIM_GIT_DESCRIBE

namespace vfsim {

std::string version_string() {
    std::string v = VFSIM_VERSION;
    const std::string git = VFSIM_GIT_DESCRIBE;
    if (!git.empty()) v += " (git " + git + ")";
    return v;
}

}  // namespace vfsim
