#pragma once
// Helpers for the deliberately broken plugins of tests/abi: an entry point written by hand
// (the same shape as VFSIM_PLUGIN, but with ABI numbers and fingerprint chosen by the test),
// and a material factory that is never called (the loader refuses these libraries first).
#include <memory>

#include <vfsim/plugin.hpp>

#define VFSIM_TEST_PLUGIN(NAME, MAJOR, MINOR, FINGERPRINT, REGISTER_FN)                                     \
    namespace {                                                                                             \
    const ::vfsim::PluginInfo* vfsim_test_plugin_info() {                                                   \
        static const ::vfsim::PluginInfo info{MAJOR, MINOR, NAME, "0.0.0-test", FINGERPRINT, &REGISTER_FN}; \
        return &info;                                                                                       \
    }                                                                                                       \
    }                                                                                                       \
    BOOST_DLL_ALIAS(vfsim_test_plugin_info, vfsim_plugin)

namespace vfsim_abi_test {

/// Registers a Material `name` whose factory must never run.
inline void add_dummy_material(vfsim::Registry& r, const char* name) {
    r.add<vfsim::Material>(name, "test-only material (never instantiated)", vfsim::ParamList{},
                           [](const vfsim::ParamValues&) -> std::unique_ptr<vfsim::Material> { return nullptr; });
}

}  // namespace vfsim_abi_test
