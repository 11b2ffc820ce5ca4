#pragma once
// Shared by the broken materials built on the shipped swelling_svk law (broken_block_shear,
// broken_plane_strain_zz): its parameters E (Pa), ν (1), v (1) and their registration, so that
// each broken plugin states only its defect. Law is constructed from SwellingSVKParameters.
#include <memory>

#include <vfsim/plugin.hpp>

#include "../../../materials/swelling_svk/swelling_svk.hpp"

namespace broken {

template <class Law>
void register_svk_material(vfsim::Registry& r, const char* name, const char* summary) {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E").positive();
    p.real("nu", "1", "Poisson ratio ν").range(-1.0, 0.5, true, true);
    p.real("v", "1", "swelling ratio v = V/V0").fallback(1.0).positive();
    r.add<vfsim::Material>(name, summary, p,
                           [](const vfsim::ParamValues& v) {
                               vfsim::laws::SwellingSVKParameters q;
                               q.E = v.real("E");
                               q.nu = v.real("nu");
                               q.v = v.real("v");
                               return std::make_unique<Law>(q);
                           },
                           {{"E", 2.5e3}, {"nu", 0.4}, {"v", 1.3}});
}

}  // namespace broken
