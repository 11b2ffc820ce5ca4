#pragma once
// Finds and loads plugin libraries with Boost.DLL and owns them until exit.
//
// Search order (design.md §3): the plugin folder next to the executable
// (<exe>/../lib/vfsim/plugins, the same in the build tree and in an installed prefix), then
// each folder of VFSIM_PLUGIN_PATH (':'-separated), then the deck's `[plugins] paths`; every
// `libvfsim_*.so` found there is loaded. `[plugins] load = [...]` adds libraries by path.
// A library is accepted when its ABI major equals the kernel's, its minor is ≤ the kernel's
// and its build fingerprint is identical; otherwise the error names its path and both
// versions. Libraries are opened with RTLD_NOW (missing symbols fail at load time) and are
// never unloaded while the registry or any object made by a plugin is alive.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <vfsim/registry.hpp>

namespace vfsim {

struct LoadedPlugin {
    std::string path, name, version;
};

class PluginManager {
public:
    PluginManager();
    ~PluginManager();
    /// Load every libvfsim_*.so of a folder (non-existent folders are skipped).
    void load_folder(const std::filesystem::path& dir);
    /// Load one library by path; throws vfsim::Error with the path on any failure.
    void load_library(const std::filesystem::path& file);
    /// The default folders: next to the executable, then VFSIM_PLUGIN_PATH.
    void load_default_folders();
    /// Folders searched so far, in order (for messages).
    const std::vector<std::string>& searched() const { return searched_; }
    const std::vector<LoadedPlugin>& loaded() const { return loaded_; }
    Registry& registry() { return *registry_; }
    const Registry& registry() const { return *registry_; }

private:
    struct Libraries;
    std::unique_ptr<Libraries> libs_;     // destroyed last
    std::unique_ptr<Registry> registry_;  // holds plugin code: destroyed before the libraries
    std::vector<LoadedPlugin> loaded_;
    std::vector<std::string> searched_;
};

/// Directory of the running executable.
std::filesystem::path executable_dir();

}  // namespace vfsim
