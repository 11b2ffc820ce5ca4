// Deliberately broken material for the conformance suite: see broken_material.hpp
// (defect: reference_stress). `vfsim conform` must fail it.
#include "broken_material.hpp"

namespace {
void register_all(vfsim::Registry& r) {
    broken::add(r, "broken_reference_stress", "SVK plus a constant stress 1e-3·E·I (deliberately broken)",
                broken::Defect::reference_stress);
}
}  // namespace

VFSIM_PLUGIN("broken_reference_stress", "0.0.1", register_all)
