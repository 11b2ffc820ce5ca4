// Deliberately broken flow for the conformance suite: the area-ratio Bernoulli flow of
// bernoulli_separation (its pressures are right and pass every other flow check), whose
// pressure derivative (vfsim::PressureDerivative) holds the flow rate fixed: it keeps
//     ∂p_i/∂y_i = 2 D A_i'/A_i³
// and drops ∂p_i/∂y_{i_min} = −2 D A'_{i_min}/(A_{i_min} A_i²), the change of q = sqrt(2Δp/ρ) r_sep A_min
// with the narrowest width (D = ½ρq²). `vfsim conform` must fail "pressure derivative dp/dx".
#include <memory>

#include <vfsim/plugin.hpp>

#include "../../../flows/bernoulli_separation/bernoulli_separation.hpp"

namespace {

class FrozenFlowRateDerivative final : public vfsim::Coupling, public vfsim::PressureDerivative {
public:
    explicit FrozenFlowRateDerivative(const vfsim::laws::BernoulliSeparationParameters& p) : flow_(p) {}
    vfsim::SignalList signals() const override { return flow_.signals(); }
    vfsim::SignalList constants() const override { return flow_.constants(); }
    vfsim::SurfaceOrder surface_order() const override { return flow_.surface_order(); }
    void setup(const vfsim::CouplingSurface& s, vfsim::Results& r) override { flow_.setup(s, r); }
    vfsim::Status start(const vfsim::CouplingStep& in, vfsim::CouplingOutput& out) noexcept override {
        return flow_.start(in, out);
    }
    vfsim::Status evaluate(const vfsim::CouplingStep& in, vfsim::CouplingOutput& out) noexcept override {
        return flow_.evaluate(in, out);
    }
    vfsim::Status pressure_derivative(const vfsim::CouplingStep& in,
                                      std::vector<vfsim::PressureSensitivity>& out) noexcept override {
        const vfsim::Status st = flow_.pressure_derivative(in, out);
        std::erase_if(out, [](const vfsim::PressureSensitivity& e) { return e.wrt != e.node; });
        return st;
    }

private:
    vfsim::laws::BernoulliSeparation flow_;
};

void register_all(vfsim::Registry& r) {
    vfsim::ParamList p;
    p.real("p_sub", "Pa", "subglottal pressure p_sub").non_negative();
    p.real("p_sup", "Pa", "supraglottal pressure p_sup").fallback(0.0);
    p.real("rho_air", "kg/m^3", "air density ρ").fallback(1.2).positive();
    r.add<vfsim::Coupling>("broken_flow_derivative",
                           "Bernoulli flow whose pressure derivative holds q fixed (deliberately broken)", p,
                           [](const vfsim::ParamValues& v) {
                               vfsim::laws::BernoulliSeparationParameters s;
                               s.p_sub = v.real("p_sub"), s.p_sup = v.real("p_sup"), s.rho_air = v.real("rho_air");
                               return std::make_unique<FrozenFlowRateDerivative>(s);
                           },
                           {{"p_sub", 300.0}});
}

}  // namespace

VFSIM_PLUGIN("broken_flow_derivative", "0.0.1", register_all)
