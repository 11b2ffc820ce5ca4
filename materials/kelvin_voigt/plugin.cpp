// Plugin entry point of kelvin_voigt: declares the parameters once and registers the law.
#include <vfsim/plugin.hpp>

#include "kelvin_voigt.hpp"

namespace {

vfsim::ParamList kelvin_voigt_params() {
    vfsim::ParamList p;
    p.real("eta", "Pa*s", "viscosity η in σ_v = η ε̇ (paper 5 P = 0.5 Pa·s)").non_negative();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Viscosity>(
        "kelvin_voigt", "Kelvin–Voigt viscous stress, σ_v = η ε̇ (small strain rate)", kelvin_voigt_params(),
        [](const vfsim::ParamValues& v) { return std::make_unique<vfsim::laws::KelvinVoigt>(v.real("eta")); },
        {{"eta", 0.5}});  // the M5 deck
}

}  // namespace

VFSIM_PLUGIN("kelvin_voigt", "1.0.0", register_all)
