// Deliberately broken postprocessor for the conformance suite: the mean vertical displacement
// of the nodes, plus a "jitter" from a counter shared by every instance of the process,
//
//     row = (1/N) Σ_n u_y(n) + 1e-12 m · k,   k = calls of observe() in this process so far
//
// so the same run gives other bits a second time (what a sum over an unordered container, a
// random tie-break or a static cache does in real code). `vfsim conform` must fail
// "deterministic".
#include <atomic>

#include <vfsim/plugin.hpp>

#include "broken_post.hpp"

namespace {

std::atomic<long> calls{0};

class Jitter final : public vfsim::broken::MaxOfColumn {
public:
    Jitter() : MaxOfColumn("mean_uy_m", "max_mean_uy_m") {}
    void observe(const vfsim::StepView& s, double* row) override {
        double sum = 0;
        for (int n = 0; n < s.num_nodes(); ++n) sum += s.displacement(n).y();
        record(row, sum / s.num_nodes() + 1e-12 * static_cast<double>(calls++));
    }
};

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "broken_post_nondeterministic", "mean vertical displacement with a process-wide jitter (deliberately broken)",
        vfsim::ParamList{}, [](const vfsim::ParamValues&) { return std::make_unique<Jitter>(); });
}

}  // namespace

VFSIM_PLUGIN("broken_post_nondeterministic", "0.0.1", register_all)
