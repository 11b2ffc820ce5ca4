// A plugin whose build fingerprint differs from the kernel's (another compiler / NDEBUG /
// Eigen / index width): refused, naming both fingerprints.
#include "abi_test_plugin.hpp"

namespace {
void register_all(vfsim::Registry& r) { vfsim_abi_test::add_dummy_material(r, "abi_fingerprint_law"); }
}  // namespace

VFSIM_TEST_PLUGIN("abi_fingerprint", VFSIM_ABI_MAJOR, VFSIM_ABI_MINOR, "gcc-0;other-mode;eigen-0.0.0;index-0",
                  register_all)
