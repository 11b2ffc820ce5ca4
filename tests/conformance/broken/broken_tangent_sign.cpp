// Deliberately broken material for the conformance suite: see broken_material.hpp
// (defect: tangent_sign). `vfsim conform` must fail it.
#include "broken_material.hpp"

namespace {
void register_all(vfsim::Registry& r) {
    broken::add(r, "broken_tangent_sign", "SVK whose tangent has the wrong sign in C_xxxx (deliberately broken)",
                broken::Defect::tangent_sign);
}
}  // namespace

VFSIM_PLUGIN("broken_tangent_sign", "0.0.1", register_all)
