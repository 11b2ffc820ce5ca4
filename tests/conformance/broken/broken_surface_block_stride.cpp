// Deliberately broken surface law: the epithelium membrane of materials/epithelium_membrane,
// whose block interface (ABI 2.5, vfsim::SurfaceBlock) reads each facet's displacements at the
// stride 9 of the per-facet FacetVector instead of the block's dim·dim (4 on 2D lines), so the
// 2D facets after the first get another facet's displacements. Its per-facet checks are the
// shipped law's; `vfsim conform` must fail "block facet_forces() = facet_force() per facet".
#include <memory>

#include <vfsim/plugin.hpp>

#include "../../../materials/epithelium_membrane/epithelium_membrane.hpp"

namespace {

class StrideBlock final : public vfsim::SurfaceLaw, public vfsim::SurfaceBlock {
public:
    StrideBlock(double E, double nu, double d) : law_(E, nu, d) {}
    vfsim::Status facet_force(const vfsim::Facet& f, const vfsim::FacetVector& u, vfsim::FacetVector& r,
                              vfsim::FacetMatrix* K) const noexcept override {
        return law_.facet_force(f, u, r, K);
    }
    vfsim::Status facet_forces(int n, const vfsim::Facet* f, const double* u, double* r,
                               double* K) const noexcept override {
        for (int k = 0; k < n; ++k) {
            const int s = f[k].size();
            // the defect: u + 9 k (a FacetVector's capacity) instead of u + s k
            const vfsim::Status st = law_.facet_forces(1, f + k, u + 9 * k, r + s * k, K ? K + s * s * k : nullptr);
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
    r.add<vfsim::SurfaceLaw>("broken_surface_block_stride",
                             "epithelium membrane whose block reads u at stride 9 (deliberately broken)", p,
                             [](const vfsim::ParamValues& v) {
                                 return std::make_unique<StrideBlock>(v.real("E"), v.real("nu"), v.real("thickness"));
                             },
                             {{"E", 50e3}, {"nu", 0.4}, {"thickness", 50e-6}});
}

}  // namespace

VFSIM_PLUGIN("broken_surface_block_stride", "0.0.1", register_all)
