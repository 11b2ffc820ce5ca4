// Deliberately broken material for the conformance suite: the swelling Saint Venant–Kirchhoff
// law of materials/swelling_svk, whose block interface (ABI 2.2, vfsim/cell_block.hpp) returns
// the engineering shear 2S_xy instead of the tensor component S_xy in plane strain — a Voigt
// mix-up the per-cell interface does not have. stress() is the shipped law's, so every
// per-cell check passes; `vfsim conform` must fail "block = per cell, plane strain".
#include <vfsim/cell_block.hpp>
#include <vfsim/plugin.hpp>

#include "broken_svk.hpp"

namespace {

class BlockShear final : public vfsim::Material, public vfsim::MaterialBlock {
public:
    explicit BlockShear(const vfsim::laws::SwellingSVKParameters& p) : law_(p) {}
    vfsim::Status stress(const vfsim::StressPoint& p, vfsim::Mat3& S, vfsim::Tensor4* C) const noexcept override {
        return law_.stress(p, S, C);
    }
    vfsim::Status stress_cells(const vfsim::MaterialCells<2>& in, vfsim::CellStresses<2>& out) const noexcept override {
        const vfsim::Status s = law_.stress_cells(in, out);
        for (int k = 0; k < in.n; ++k) out.S[3 * k + 2] *= 2.0;  // the defect: 2S_xy
        return s;
    }
    vfsim::Status stress_cells(const vfsim::MaterialCells<3>& in, vfsim::CellStresses<3>& out) const noexcept override {
        return law_.stress_cells(in, out);
    }
    double reference_density() const override { return law_.reference_density(); }

private:
    vfsim::laws::SwellingSVK law_;
};

void register_all(vfsim::Registry& r) {
    broken::register_svk_material<BlockShear>(
        r, "broken_block_shear", "swelling SVK whose block interface returns 2 S_xy in 2D (deliberately broken)");
}

}  // namespace

VFSIM_PLUGIN("broken_block_shear", "1.0.0", register_all)
