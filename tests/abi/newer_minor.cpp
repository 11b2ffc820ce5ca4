// A plugin built against a newer ABI minor than the kernel's: refused (it may use additions
// this kernel does not have).
#include "abi_test_plugin.hpp"

namespace {
void register_all(vfsim::Registry& r) { vfsim_abi_test::add_dummy_material(r, "abi_newer_minor_law"); }
}  // namespace

VFSIM_TEST_PLUGIN("abi_newer_minor", VFSIM_ABI_MAJOR, VFSIM_ABI_MINOR + 1, VFSIM_BUILD_FINGERPRINT, register_all)
