// A well-formed plugin that registers the same material name twice within itself.
#include "abi_test_plugin.hpp"

namespace {
void register_all(vfsim::Registry& r) {
    vfsim_abi_test::add_dummy_material(r, "abi_twice_law");
    vfsim_abi_test::add_dummy_material(r, "abi_twice_law");
}
}  // namespace

VFSIM_PLUGIN("abi_twice", "0.0.0-test", register_all)
