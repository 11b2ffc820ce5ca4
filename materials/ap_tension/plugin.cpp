// Plugin entry point of ap_tension: declares the parameters once and registers the body law.
#include <vfsim/plugin.hpp>

#include "ap_tension.hpp"

namespace {

vfsim::ParamList ap_tension_params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E of the AP shear modulus μ = E/(2(1+ν)) (the region material's)").positive();
    p.real("nu", "1", "Poisson ratio ν of μ").fallback(0.45).range(-1.0, 0.5, /*hi_open=*/true, /*lo_open=*/true);
    p.real("muscle_stress", "Pa", "anterior–posterior fibre prestress σ_m (> −μ)").fallback(0.0);
    p.real("length", "m", "spacing ℓ of the neighbour slices (clamped) along the fold's length").positive();
    p.real("eta", "Pa*s", "Kelvin–Voigt viscosity η of the region (σ_v = η ε̇): AP damping η/ℓ²")
        .fallback(0.0)
        .non_negative();
    p.boolean("reference_sign",
              "the reference code's sign (negative stiffness and damping, destabilising): regression use only")
        .fallback(false);
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::BodyLaw>("ap_tension",
                          "2.5D anterior–posterior tension, body force −(2(μ+σ_m)u + ηu̇)/ℓ² (clamped neighbour slices)",
                          ap_tension_params(),
                          [](const vfsim::ParamValues& v) {
                              vfsim::laws::APTensionParameters p;
                              p.E = v.real("E");
                              p.nu = v.real("nu");
                              p.muscle_stress = v.real("muscle_stress");
                              p.length = v.real("length");
                              p.eta = v.real("eta");
                              p.reference_sign = v.boolean("reference_sign");
                              return std::make_unique<vfsim::laws::APTension>(p);
                          },
                          // the reference's example script in SI: ℓ = 1.5 cm, E = 10 kPa, ν = 0.45, η = 5 P
                          {{"E", 10e3}, {"nu", 0.45}, {"muscle_stress", 0.0}, {"length", 1.5e-2}, {"eta", 0.5}});
}

}  // namespace

VFSIM_PLUGIN("ap_tension", "1.0.0", register_all)
