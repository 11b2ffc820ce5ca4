#pragma once
// FROZEN COPY of the ABI 1.0 header (vfsim 0.1.0, before TypeEntry::example): used only by
// tests/conformance/abi_v1_0 to build a plugin the way a 1.0 SDK did. Do not edit.
/// @file plugin.hpp
/// The plugin ABI. Every plugin library exports exactly one symbol, `vfsim_plugin_v1`
/// (through BOOST_DLL_ALIAS), a function returning a PluginInfo. The kernel accepts a library
/// when its ABI major equals the kernel's, its minor is ≤ the kernel's, and its build
/// fingerprint (compiler, NDEBUG, Eigen version, index width) equals the kernel's.
///
/// A plugin source ends with
///
///     static void register_all(vfsim::Registry& r) { r.add<vfsim::Material>(...); }
///     VFSIM_PLUGIN("my_plugin", "1.0.0", register_all)
#include <boost/dll/alias.hpp>

#include <vfsim/registry.hpp>

#define VFSIM_ABI_MAJOR 1
#define VFSIM_ABI_MINOR 0

#define VFSIM_STR2(x) #x
#define VFSIM_STR(x) VFSIM_STR2(x)
#if defined(NDEBUG)
#define VFSIM_BUILD_MODE "release"
#else
#define VFSIM_BUILD_MODE "debug"
#endif
/// Build fingerprint; must be identical in the kernel and in every plugin it loads.
// Not frozen: the fingerprint names the build (compiler, modes), not the 1.0 layout this copy
// keeps, and it follows the kernel's definition in kernel/include/vfsim/plugin.hpp so that this
// plugin, built by the same compiler, is refused for nothing but its layout. (Before it named
// clang as "gcc-4".)
#if defined(__clang__)
#define VFSIM_BUILD_COMPILER "clang-" VFSIM_STR(__clang_major__)
#elif defined(__GNUC__)
#define VFSIM_BUILD_COMPILER "gcc-" VFSIM_STR(__GNUC__)
#else
#define VFSIM_BUILD_COMPILER "unknown-compiler"
#endif
#if defined(_GLIBCXX_DEBUG)
#define VFSIM_BUILD_GLIBCXX_DEBUG ";glibcxx-debug"
#else
#define VFSIM_BUILD_GLIBCXX_DEBUG ""
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define VFSIM_BUILD_CXX11_ABI ";cxx11-abi-" VFSIM_STR(_GLIBCXX_USE_CXX11_ABI)
#else
#define VFSIM_BUILD_CXX11_ABI ""
#endif
#define VFSIM_BUILD_FINGERPRINT                                                                           \
    VFSIM_BUILD_COMPILER ";" VFSIM_BUILD_MODE ";eigen-" VFSIM_STR(EIGEN_WORLD_VERSION) "." VFSIM_STR(     \
        EIGEN_MAJOR_VERSION) "." VFSIM_STR(EIGEN_MINOR_VERSION) ";index-" VFSIM_STR(__SIZEOF_PTRDIFF_T__) \
        VFSIM_BUILD_GLIBCXX_DEBUG VFSIM_BUILD_CXX11_ABI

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

#define VFSIM_PLUGIN(NAME, VERSION, REGISTER_FN)                                                       \
    namespace {                                                                                        \
    const ::vfsim::PluginInfo* vfsim_plugin_info() {                                                   \
        static const ::vfsim::PluginInfo info{VFSIM_ABI_MAJOR, VFSIM_ABI_MINOR,         NAME,          \
                                              VERSION,         VFSIM_BUILD_FINGERPRINT, &REGISTER_FN}; \
        return &info;                                                                                  \
    }                                                                                                  \
    }                                                                                                  \
    BOOST_DLL_ALIAS(vfsim_plugin_info, vfsim_plugin_v1)
