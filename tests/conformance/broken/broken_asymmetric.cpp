// Deliberately broken material for the conformance suite: see broken_material.hpp
// (defect: asymmetric). `vfsim conform` must fail it.
#include "broken_material.hpp"

namespace {
void register_all(vfsim::Registry& r) {
    broken::add(r, "broken_asymmetric", "SVK plus a skew stress β(EA − AE) (deliberately broken)",
                broken::Defect::asymmetric);
}
}  // namespace

VFSIM_PLUGIN("broken_asymmetric", "0.0.1", register_all)
