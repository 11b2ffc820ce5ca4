// Deliberately broken material for the conformance suite: the swelling Saint Venant–Kirchhoff
// law of materials/swelling_svk, whose plane-strain block with S_zz (ABI 2.3,
// vfsim::PlaneStrainBlock) returns the small-strain rule S_zz = ν (S_xx + S_yy) — right for an
// unswollen linear-elastic solid, wrong here, where the swelling adds Ē_zz = ½(v^(−2/3) − 1).
// Its in-plane S and C and every per-cell check are the shipped law's; `vfsim conform` must
// fail "plane-strain block S_zz = per cell S_zz".
#include <vfsim/cell_block.hpp>
#include <vfsim/plugin.hpp>

#include "broken_svk.hpp"

namespace {

class PlaneStrainZZ final : public vfsim::Material, public vfsim::MaterialBlock, public vfsim::PlaneStrainBlock {
public:
    explicit PlaneStrainZZ(const vfsim::laws::SwellingSVKParameters& p) : law_(p), nu_(p.nu) {}
    vfsim::Status stress(const vfsim::StressPoint& p, vfsim::Mat3& S, vfsim::Tensor4* C) const noexcept override {
        return law_.stress(p, S, C);
    }
    vfsim::Status stress_cells(const vfsim::MaterialCells<2>& in, vfsim::CellStresses<2>& out) const noexcept override {
        return law_.stress_cells(in, out);
    }
    vfsim::Status stress_cells(const vfsim::MaterialCells<3>& in, vfsim::CellStresses<3>& out) const noexcept override {
        return law_.stress_cells(in, out);
    }
    vfsim::Status stress_cells_zz(const vfsim::MaterialCells<2>& in, vfsim::CellStresses<2>& out,
                                  double* S_zz) const noexcept override {
        const vfsim::Status s = law_.stress_cells(in, out);
        for (int k = 0; k < in.n; ++k) S_zz[k] = nu_ * (out.S[3 * k] + out.S[3 * k + 1]);  // the defect
        return s;
    }
    double reference_density() const override { return law_.reference_density(); }

private:
    vfsim::laws::SwellingSVK law_;
    double nu_;
};

void register_all(vfsim::Registry& r) {
    broken::register_svk_material<PlaneStrainZZ>(
        r, "broken_plane_strain_zz",
        "swelling SVK whose plane-strain block returns S_zz = nu (S_xx + S_yy) (deliberately broken)");
}

}  // namespace

VFSIM_PLUGIN("broken_plane_strain_zz", "1.0.0", register_all)
