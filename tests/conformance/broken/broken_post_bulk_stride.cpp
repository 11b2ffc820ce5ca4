// Deliberately broken postprocessor for the conformance suite: the mean σ_el,xx of the cells
// (Pa), read through the view's bulk store (StepView ABI 2.4) with a stride of 3 per cell, the
// in-plane Voigt size, instead of 6:
//
//     row = (1/N) Σ_c σ_xx(c)   per-cell calls (a view without the store): right
//     row = (1/N) Σ_c el[3c]    the bulk store: the wrong cell's, and the wrong component's
//
// as a plugin written for the 2D in-plane layout would do. `vfsim conform` must fail "bulk
// tensors = per-cell calls".
#include <algorithm>
#include <cstring>
#include <limits>

#include <vfsim/plugin.hpp>
#include <vfsim/postprocessor.hpp>

namespace {

class MeanSigmaXX final : public vfsim::Postprocessor {
public:
    std::vector<std::string> columns() const override { return {"mean_sigma_xx_pa"}; }
    void observe(const vfsim::StepView& s, double* row) override {
        double sum = 0;
        const double* el = s.elastic_cauchy_stresses();
        for (int c = 0; c < s.num_cells(); ++c) sum += el ? el[3 * c] : s.elastic_cauchy_stress(c)(0, 0);
        row[0] = sum / s.num_cells();
        max_ = std::max(max_, row[0]);
    }
    void finish(vfsim::Results& r) override { r.scalar("max_mean_sigma_xx_pa", max_); }
    std::string save_state() const override { return std::string(reinterpret_cast<const char*>(&max_), sizeof max_); }
    void load_state(const std::string& s) override {
        if (s.size() == sizeof max_) std::memcpy(&max_, s.data(), sizeof max_);
    }

private:
    double max_ = -std::numeric_limits<double>::infinity();
};

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "broken_post_bulk_stride", "mean elastic σ_xx read from the bulk store with stride 3 (deliberately broken)",
        vfsim::ParamList{}, [](const vfsim::ParamValues&) { return std::make_unique<MeanSigmaXX>(); });
}

}  // namespace

VFSIM_PLUGIN("broken_post_bulk_stride", "0.0.1", register_all)
