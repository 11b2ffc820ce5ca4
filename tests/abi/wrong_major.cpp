// A plugin built "for" the next ABI major: the kernel must refuse it, naming both versions.
#include "abi_test_plugin.hpp"

namespace {
void register_all(vfsim::Registry& r) { vfsim_abi_test::add_dummy_material(r, "abi_wrong_major_law"); }
}  // namespace

VFSIM_TEST_PLUGIN("abi_wrong_major", VFSIM_ABI_MAJOR + 1, VFSIM_ABI_MINOR, VFSIM_BUILD_FINGERPRINT, register_all)
