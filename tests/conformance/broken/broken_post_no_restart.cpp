// Deliberately broken postprocessor for the conformance suite: the peak vertical velocity of
// the run, max over the levels of max_n |u̇_y(n)| (m/s), whose running maximum does not travel
// in the checkpoint (no save_state/load_state), so a restarted run reports the peak of the
// steps after the restart only. `vfsim conform` must fail "restart".
#include <algorithm>
#include <cmath>

#include <vfsim/plugin.hpp>
#include <vfsim/postprocessor.hpp>

namespace {

class PeakVelocity final : public vfsim::Postprocessor {
public:
    void observe(const vfsim::StepView& s, double*) override {
        for (int n = 0; n < s.num_nodes(); ++n) peak_ = std::max(peak_, std::abs(s.velocity(n).y()));
    }
    void finish(vfsim::Results& r) override { r.scalar("peak_velocity_y_m_s", peak_); }

private:
    double peak_ = 0;  // the defect: kept between observe() calls, not saved
};

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "broken_post_no_restart",
        "peak vertical velocity whose running maximum is not checkpointed (deliberately broken)", vfsim::ParamList{},
        [](const vfsim::ParamValues&) { return std::make_unique<PeakVelocity>(); });
}

}  // namespace

VFSIM_PLUGIN("broken_post_no_restart", "0.0.1", register_all)
