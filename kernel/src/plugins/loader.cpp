#include "plugins/loader.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <vfsim/error.hpp>
#include <vfsim/plugin.hpp>

namespace vfsim {

namespace fs = std::filesystem;

struct PluginManager::Libraries {
    std::vector<boost::dll::shared_library> libs;
    std::set<std::string> paths;  // canonical paths already loaded
};

PluginManager::PluginManager() : libs_(new Libraries), registry_(new Registry) {}

PluginManager::~PluginManager() {
    // Objects made by plugins live in the registry's factories: drop them before unloading.
    registry_.reset();
    libs_.reset();
}

fs::path executable_dir() { return fs::path(boost::dll::program_location().parent_path().string()); }

void PluginManager::load_default_folders() {
    load_folder(executable_dir() / ".." / VFSIM_PLUGIN_SUBDIR);
    if (const char* env = std::getenv("VFSIM_PLUGIN_PATH")) {
        std::stringstream ss(env);
        std::string dir;
        while (std::getline(ss, dir, ':'))
            if (!dir.empty()) load_folder(dir);
    }
}

void PluginManager::load_folder(const fs::path& dir) {
    std::error_code ec;
    fs::path canon = fs::weakly_canonical(dir, ec);
    searched_.push_back((ec ? dir : canon).string());
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && name.rfind("libvfsim_", 0) == 0 && e.path().extension() == ".so")
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // deterministic order
    for (const auto& f : files) load_library(f);
}

namespace {

/// Refuses a library that is no vfsim plugin, or one of another ABI or build fingerprint,
/// reading only its entry point (loaded with lazy binding, unloaded again).
// A folder or a text file handed to dlopen gives only "Bad file descriptor" or an "invalid ELF
// header": say what the path is instead, before dlopen sees it.
void require_shared_library(const fs::path& given, const fs::path& canon) {
    std::error_code ec;
    const std::string name = "cannot load plugin library '" + given.string() + "'";
    if (fs::is_directory(canon, ec))
        throw Error(name + ": it is a directory, not a shared library (.so); [plugins] load takes library files, " +
                    "[plugins] paths takes folders");
    if (!fs::is_regular_file(canon, ec)) throw Error(name + ": it is not a regular file, not a shared library (.so)");
    std::ifstream in(canon, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    if (!in || magic[0] != 0x7f || magic[1] != 'E' || magic[2] != 'L' || magic[3] != 'F')
        throw Error(name + ": it is not a shared library (.so): the file does not start with an ELF header " +
                    "(a text file or a script?)");
}

void check_library(const fs::path& canon) {
    boost::dll::shared_library lib;
    boost::system::error_code bec;
    lib.load(boost::dll::fs::path(canon.string()), boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local,
             bec);
    if (bec) {
        // Lazy binding defers functions only: a library whose data refers to a kernel type that
        // no longer exists (an ABI-1 flow derives from vfsim::Flow) fails here already.
        const std::string why = bec.message();
        const bool kernel_symbol = why.find("undefined symbol: _ZTIN5vfsim") != std::string::npos ||
                                   why.find("undefined symbol: _ZN5vfsim") != std::string::npos ||
                                   why.find("undefined symbol: _ZTVN5vfsim") != std::string::npos;
        throw Error("cannot load plugin library '" + canon.string() + "': " + why +
                    (kernel_symbol ? "; the library needs a vfsim kernel symbol that this kernel (plugin ABI " +
                                         std::to_string(VFSIM_ABI_MAJOR) + "." + std::to_string(VFSIM_ABI_MINOR) +
                                         ") does not have: it was built for another plugin ABI (ABI 1 had "
                                         "vfsim::Flow); rebuild the plugin against this vfsim"
                                   : std::string()));
    }
    // The entry point of ABI ≥ 2, or the one of ABI 1 (read only to refuse the library).
    const char* entry_name = lib.has("vfsim_plugin")      ? "vfsim_plugin"
                             : lib.has("vfsim_plugin_v1") ? "vfsim_plugin_v1"
                                                          : nullptr;
    if (!entry_name)
        throw Error("'" + canon.string() + "' is not a vfsim plugin: it exports no entry point 'vfsim_plugin'");
    const PluginInfo* info = lib.get_alias<PluginEntry>(entry_name)();
    const std::string kver = std::to_string(VFSIM_ABI_MAJOR) + "." + std::to_string(VFSIM_ABI_MINOR);
    const std::string pver = std::to_string(info->abi_major) + "." + std::to_string(info->abi_minor);
    if (info->abi_major != VFSIM_ABI_MAJOR || info->abi_minor > VFSIM_ABI_MINOR)
        throw Error("plugin library '" + canon.string() + "' (" + info->name + ") was built for vfsim plugin ABI " +
                    pver + ", but this kernel has ABI " + kver +
                    " (the major must match and the plugin's minor must not be newer); rebuild the plugin "
                    "against this vfsim");
    if (std::string(info->fingerprint) != kernel_fingerprint())
        throw Error("plugin library '" + canon.string() + "' (" + info->name + ") was built with '" +
                    info->fingerprint + "' but the kernel with '" + kernel_fingerprint() +
                    "' (compiler and its major version, NDEBUG, Eigen version, index width, libstdc++ debug mode "
                    "and string ABI must match); rebuild the plugin");
}

}  // namespace

void PluginManager::load_library(const fs::path& file) {
    std::error_code ec;
    const fs::path canon = fs::canonical(file, ec);
    if (ec) throw Error("cannot load plugin library '" + file.string() + "': file not found");
    if (libs_->paths.count(canon.string())) return;
    require_shared_library(file, canon);

    // Two passes. First the entry point alone, bound lazily, so that a library of another ABI
    // (whose undefined symbols may no longer exist in this kernel) is refused by its version
    // rather than by a missing symbol; then, accepted, the library bound with rtld_now so that
    // any missing symbol fails here and never in the middle of a run.
    check_library(canon);
    boost::dll::shared_library lib;
    boost::system::error_code bec;
    lib.load(boost::dll::fs::path(canon.string()), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local,
             bec);
    if (bec) throw Error("cannot load plugin library '" + canon.string() + "': " + bec.message());
    const PluginInfo* info = lib.get_alias<PluginEntry>("vfsim_plugin")();
    registry_->set_current_library(canon.string());
    try {
        info->register_all(*registry_);
    } catch (...) {  // any exception: entries made before the throw reference the library's code
        registry_->set_current_library("<kernel>");
        libs_->libs.push_back(std::move(lib));
        throw;
    }
    registry_->set_current_library("<kernel>");
    loaded_.push_back({canon.string(), info->name, info->version});
    libs_->paths.insert(canon.string());
    libs_->libs.push_back(std::move(lib));
}

}  // namespace vfsim
