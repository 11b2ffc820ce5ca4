// Plugin entry point of collision: registers the postprocessor (closed quotient, mean and
// maximum collision pressure, mean contact length over W_A; cell field of the mean contact
// pressure; physics-spec §7.7). It has no parameters.
#include <vfsim/plugin.hpp>

#include "collision.hpp"

namespace {

vfsim::ParamList collision_params() {
    vfsim::ParamList p;
    p.string("contact", "name of the contact block measured ([contact] name)").fallback(std::string("contact"));
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "collision",
        "closed quotient, collision pressure (mean, max) and contact length from the contact law, second half",
        collision_params(),
        [](const vfsim::ParamValues& v) { return std::make_unique<vfsim::post::Collision>(v.string("contact")); });
}

}  // namespace

VFSIM_PLUGIN("collision", "1.0.0", register_all)
