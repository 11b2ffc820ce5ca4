#pragma once
/// @file plugin.hpp
/// The plugin ABI. Every plugin library exports exactly one symbol, `vfsim_plugin` (through
/// BOOST_DLL_ALIAS), a function returning a PluginInfo. The symbol's name and the first two
/// fields of PluginInfo never change between ABI majors, so the kernel can always read which
/// ABI a library was built for (a library of ABI 1 exports `vfsim_plugin_v1`, which the
/// kernel also looks for, only to refuse it by name). The kernel accepts a library
/// when its ABI major equals the kernel's, its minor is ≤ the kernel's, and its build
/// fingerprint (compiler and major version, NDEBUG, Eigen version, index width, libstdc++'s
/// debug mode and string ABI) equals the kernel's.
///
/// A plugin source ends with
///
///     static void register_all(vfsim::Registry& r) { r.add<vfsim::Material>(...); }
///     VFSIM_PLUGIN("my_plugin", "1.0.0", register_all)
#include <boost/dll/alias.hpp>

#include <vfsim/registry.hpp>

// ABI 2.0: couplings (stateful, time-aware, chained by signals) instead of flows; signals and
// RunSetup for postprocessors; contact planes as block parameters; versionless entry point.
// ABI 2.1: the optional PressureDerivative interface of a coupling (coupling.hpp). A 2.0
// library loads unchanged (its couplings do not have it); a 2.1 library is refused by a 2.0
// kernel, which lacks the interface's type info. Also in 2.1: CouplingSurface::dt (the run's Δt
// at setup) and Results::output_folder() (a file of a postprocessor's own in the run folder),
// both appended; the body-law kind (vfsim/body_law.hpp, `[[region]] body = {...}`).
// ABI 2.2: the optional block interfaces MaterialBlock and ViscosityBlock (cell_block.hpp): a
// law evaluates a block of cells per call. StepView::pressure_power() (appended, non-pure:
// views built elsewhere keep compiling) and the optional TimeStepCheck interface of a coupling
// (coupling.hpp), found with dynamic_cast. A 2.1 library loads unchanged (its laws are
// evaluated cell by cell, as before); a 2.2 library is refused by a 2.1 kernel.
// ABI 2.3: the optional PlaneStrainBlock interface (cell_block.hpp), a plane-strain block that
// also returns S_zz for the postprocessing, found with dynamic_cast. A 2.2 library loads
// unchanged (its σ_zz comes from its 3D block, or from stress() per cell); a 2.3 library is
// refused by a 2.2 kernel.
// ABI 2.4: StepView::elastic_cauchy_stresses(), viscous_stresses() and strain_rates(), every
// cell's tensors in one call (appended, non-pure, null by default). A 2.3 library loads
// unchanged; a 2.4 library is refused by a 2.3 kernel.
// ABI 2.5: the optional SurfaceBlock interface (surface_law.hpp), a surface law's facets in one
// call, found with dynamic_cast. A 2.4 library loads unchanged (its facets are evaluated one by
// one, as before); a 2.5 library is refused by a 2.4 kernel.
#define VFSIM_ABI_MAJOR 2
#define VFSIM_ABI_MINOR 5

#define VFSIM_STR2(x) #x
#define VFSIM_STR(x) VFSIM_STR2(x)
#if defined(NDEBUG)
#define VFSIM_BUILD_MODE "release"
#else
#define VFSIM_BUILD_MODE "debug"
#endif
// The compiler and its major version. clang first: it defines __GNUC__ = 4 too, which read as
// "gcc-4" and let a clang plugin pass for a GCC 4 build.
#if defined(__clang__)
#define VFSIM_BUILD_COMPILER "clang-" VFSIM_STR(__clang_major__)
#elif defined(__GNUC__)
#define VFSIM_BUILD_COMPILER "gcc-" VFSIM_STR(__GNUC__)
#else
#define VFSIM_BUILD_COMPILER "unknown-compiler"
#endif
// libstdc++ settings that change the layout of std types across the boundary: the debug mode
// (_GLIBCXX_DEBUG: other std::vector, std::map, ...) and the std::string/std::list ABI
// (_GLIBCXX_USE_CXX11_ABI, set by <bits/c++config.h>, which the includes above bring in).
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
/// Build fingerprint, e.g. "gcc-12;release;eigen-3.4.0;index-8;cxx11-abi-1"; must be identical
/// in the kernel and in every plugin it loads.
#define VFSIM_BUILD_FINGERPRINT                                                                           \
    VFSIM_BUILD_COMPILER ";" VFSIM_BUILD_MODE ";eigen-" VFSIM_STR(EIGEN_WORLD_VERSION) "." VFSIM_STR(     \
        EIGEN_MAJOR_VERSION) "." VFSIM_STR(EIGEN_MINOR_VERSION) ";index-" VFSIM_STR(__SIZEOF_PTRDIFF_T__) \
        VFSIM_BUILD_GLIBCXX_DEBUG VFSIM_BUILD_CXX11_ABI

namespace vfsim {

struct PluginInfo {
    int abi_major;
    int abi_minor;
    const char* name;         ///< plugin name, e.g. "neo_hookean"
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
    BOOST_DLL_ALIAS(vfsim_plugin_info, vfsim_plugin)
