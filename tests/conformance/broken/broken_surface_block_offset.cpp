// Deliberately broken surface law: the epithelium membrane of materials/epithelium_membrane,
// whose block interface (ABI 2.5, vfsim::SurfaceBlock) advances r and K facet by facet but not
// u, so every facet gets the first facet's displacements (reads stay inside the block's
// arrays). Its per-facet checks are the shipped law's; `vfsim conform` must fail "block
// facet_forces() = facet_force() per facet".
#include <memory>

#include <vfsim/plugin.hpp>

#include "../../../materials/epithelium_membrane/epithelium_membrane.hpp"

namespace {

class FirstFacetBlock final : public vfsim::SurfaceLaw, public vfsim::SurfaceBlock {
public:
    FirstFacetBlock(double E, double nu, double d) : law_(E, nu, d) {}
    vfsim::Status facet_force(const vfsim::Facet& f, const vfsim::FacetVector& u, vfsim::FacetVector& r,
                              vfsim::FacetMatrix* K) const noexcept override {
        return law_.facet_force(f, u, r, K);
    }
    vfsim::Status facet_forces(int n, const vfsim::Facet* f, const double* u, double* r,
                               double* K) const noexcept override {
        for (int k = 0; k < n; ++k) {
            const int s = f[k].size();
            // the defect: u instead of u + s k
            const vfsim::Status st = law_.facet_forces(1, f + k, u, r + s * k, K ? K + s * s * k : nullptr);
            if (st != vfsim::Status::ok) return st;
        }
        return vfsim::Status::ok;
    }

private:
    vfsim::laws::EpitheliumMembrane law_;
};

void register_all(vfsim::Registry& r) {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E of the epithelium").positive();
    p.real("nu", "1", "Poisson ratio").fallback(0.4).range(-1.0, 0.5, true, true);
    p.real("thickness", "m", "thickness d").positive();
    r.add<vfsim::SurfaceLaw>(
        "broken_surface_block_offset",
        "epithelium membrane whose block gives every facet the first facet's u (deliberately broken)", p,
        [](const vfsim::ParamValues& v) {
            return std::make_unique<FirstFacetBlock>(v.real("E"), v.real("nu"), v.real("thickness"));
        },
        {{"E", 50e3}, {"nu", 0.4}, {"thickness", 50e-6}});
}

}  // namespace

VFSIM_PLUGIN("broken_surface_block_offset", "0.0.1", register_all)
