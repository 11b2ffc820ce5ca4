// Test laws that fail on purpose during a run, so that tests/law_failures can check that the
// run's failure message names the law that failed (type, block, cell/facet/node) and not the
// material of the cell where the consequence shows:
//
//   test_refusing_viscosity  σ_v = η ε̇ (η in Pa·s) while |ε̇| ≤ rate_limit (1/s); above it
//                            Status::inadmissible (a law refusing a state)
//   test_nan_contact         p_c = 0 for δ ≤ 0 and NaN for δ > 0 (a law returning garbage on
//                            contact instead of a pressure)
#include <cmath>
#include <limits>

#include <vfsim/contact.hpp>
#include <vfsim/plugin.hpp>
#include <vfsim/tensor.hpp>
#include <vfsim/viscosity.hpp>

namespace {

class RefusingViscosity final : public vfsim::Viscosity {
public:
    RefusingViscosity(double eta, double limit) : eta_(eta), limit_(limit) {}
    vfsim::Status stress(const vfsim::Mat3& rate, vfsim::Mat3& sigma, vfsim::Tensor4* D) const noexcept override {
        if (!rate.allFinite() || rate.norm() > limit_) return vfsim::Status::inadmissible;
        sigma = eta_ * rate;
        if (D) *D = eta_ * vfsim::tensor::symmetric_identity();
        return vfsim::Status::ok;
    }

private:
    double eta_, limit_;
};

class NanContact final : public vfsim::Contact {
public:
    void pressure(double delta, double& p, double& dp) const noexcept override {
        p = dp = delta > 0 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    }
};

void register_all(vfsim::Registry& r) {
    vfsim::ParamList v;
    v.real("eta", "Pa*s", "viscosity η").non_negative();
    v.real("rate_limit", "1/s", "largest strain rate |ε̇| accepted").positive();
    r.add<vfsim::Viscosity>("test_refusing_viscosity", "η ε̇ that refuses rates above a limit (test law)", v,
                            [](const vfsim::ParamValues& p) {
                                return std::make_unique<RefusingViscosity>(p.real("eta"), p.real("rate_limit"));
                            });
    r.add<vfsim::Contact>("test_nan_contact", "NaN contact pressure on penetration (test law)", vfsim::ParamList{},
                          [](const vfsim::ParamValues&) { return std::make_unique<NanContact>(); });
}

}  // namespace

VFSIM_PLUGIN("test_failing_laws", "0.0.1", register_all)
