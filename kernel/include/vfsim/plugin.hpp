#pragma once
/// @file plugin.hpp
/// The plugin ABI. Every plugin library exports exactly one symbol, `vfsim_plugin` (through
/// BOOST_DLL_ALIAS), a function returning a PluginInfo. The symbol's name and the first two
/// fields of PluginInfo never change between ABI majors, so the kernel can always read which
/// ABI a library was built for (a library of ABI 1 exports `vfsim_plugin_v1`, which the
/// kernel also looks for, only to refuse it by name). The kernel accepts a library
/// when its ABI major equals the kernel's, its minor is ≤ the kernel's, and its build
/// fingerprint (compiler, NDEBUG, Eigen version, index width) equals the kernel's.
///
/// A plugin source ends with
///
///     static void register_all(vfsim::Registry& r) { r.add<vfsim::Material>(...); }
///     VFSIM_PLUGIN("my_plugin", "1.0.0", register_all)
#include <boost/dll/alias.hpp>

#include <vfsim/registry.hpp>

// ABI 2.0: couplings (stateful, time-aware, chained by signals) instead of flows; signals and
// RunSetup for postprocessors; contact planes as block parameters; versionless entry point.
#define VFSIM_ABI_MAJOR 2
#define VFSIM_ABI_MINOR 0

#define VFSIM_STR2(x) #x
#define VFSIM_STR(x) VFSIM_STR2(x)
#if defined(NDEBUG)
#define VFSIM_BUILD_MODE "release"
#else
#define VFSIM_BUILD_MODE "debug"
#endif
/// Build fingerprint; must be identical in the kernel and in every plugin it loads.
#define VFSIM_BUILD_FINGERPRINT                                                            \
    "gcc-" VFSIM_STR(__GNUC__) ";" VFSIM_BUILD_MODE ";eigen-" VFSIM_STR(EIGEN_WORLD_VERSION) "." \
    VFSIM_STR(EIGEN_MAJOR_VERSION) "." VFSIM_STR(EIGEN_MINOR_VERSION) ";index-" VFSIM_STR(__SIZEOF_PTRDIFF_T__)

namespace vfsim {

struct PluginInfo {
    int abi_major;
    int abi_minor;
    const char* name;         ///< plugin name, e.g. "swelling_svk"
    const char* version;      ///< plugin version string
    const char* fingerprint;  ///< VFSIM_BUILD_FINGERPRINT at the plugin's build
    void (*register_all)(Registry&);
};

using PluginEntry = const PluginInfo*();

/// The kernel's own fingerprint, compiled into libvfsim_kernel.
const char* kernel_fingerprint();

}  // namespace vfsim

#define VFSIM_PLUGIN(NAME, VERSION, REGISTER_FN)                                            \
    namespace {                                                                             \
    const ::vfsim::PluginInfo* vfsim_plugin_info() {                                        \
        static const ::vfsim::PluginInfo info{VFSIM_ABI_MAJOR, VFSIM_ABI_MINOR, NAME, VERSION, \
                                              VFSIM_BUILD_FINGERPRINT, &REGISTER_FN};       \
        return &info;                                                                       \
    }                                                                                       \
    }                                                                                       \
    BOOST_DLL_ALIAS(vfsim_plugin_info, vfsim_plugin)
