// Deliberately broken postprocessor for the conformance suite: the mean σ_el,xx of the cells
// (Pa), read through the view's bulk store (StepView ABI 2.4) with a stride of 3 per cell, the
// in-plane Voigt size, instead of 6:
//
//     row = (1/N) Σ_c σ_xx(c)   per-cell calls (a view without the store): right
//     row = (1/N) Σ_c el[3c]    the bulk store: the wrong cell's, and the wrong component's
//
// as a plugin written for the 2D in-plane layout would do. `vfsim conform` must fail "bulk
// tensors = per-cell calls".
#include <vfsim/plugin.hpp>

#include "broken_post.hpp"

namespace {

class MeanSigmaXX final : public vfsim::broken::MaxOfColumn {
public:
    MeanSigmaXX() : MaxOfColumn("mean_sigma_xx_pa", "max_mean_sigma_xx_pa") {}
    void observe(const vfsim::StepView& s, double* row) override {
        double sum = 0;
        const double* el = s.elastic_cauchy_stresses();
        for (int c = 0; c < s.num_cells(); ++c) sum += el ? el[3 * c] : s.elastic_cauchy_stress(c)(0, 0);
        record(row, sum / s.num_cells());
    }
};

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "broken_post_bulk_stride", "mean elastic σ_xx read from the bulk store with stride 3 (deliberately broken)",
        vfsim::ParamList{}, [](const vfsim::ParamValues&) { return std::make_unique<MeanSigmaXX>(); });
}

}  // namespace

VFSIM_PLUGIN("broken_post_bulk_stride", "0.0.1", register_all)
