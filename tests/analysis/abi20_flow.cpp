// A flow as a plugin of ABI 2.0 has it: the area-ratio Bernoulli flow of bernoulli_separation
// behind a plain vfsim::Coupling, without the optional vfsim::PressureDerivative of ABI 2.1,
// in a library that declares ABI minor 0. The Coupling vtable is the same in 2.0 and 2.1 (the
// derivative is a separate interface), so this is what an old library looks like to the
// kernel: it must load, and the analyses must fall back to differencing it
// (tests/analysis/test_coupled_static.cpp).
#include <memory>

#include "../../flows/bernoulli_separation/bernoulli_separation.hpp"
#include "../abi/abi_test_plugin.hpp"

namespace {

class Abi20Flow final : public vfsim::Coupling {
public:
    explicit Abi20Flow(const vfsim::laws::BernoulliSeparationParameters& p) : flow_(p) {}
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

private:
    vfsim::laws::BernoulliSeparation flow_;
};

void register_all(vfsim::Registry& r) {
    vfsim::ParamList p;
    p.real("p_sub", "Pa", "subglottal pressure p_sub").non_negative();
    p.real("p_sup", "Pa", "supraglottal pressure p_sup").fallback(0.0);
    p.real("r_sep", "1", "separation area ratio").fallback(1.2).at_least(1.0);
    p.real("rho_air", "kg/m^3", "air density ρ").fallback(1.2).positive();
    vfsim::laws::declare_channel_params(p);
    r.add<vfsim::Coupling>("abi20_bernoulli_separation",
                           "bernoulli_separation without the pressure derivative (ABI 2.0 test plugin)", p,
                           [](const vfsim::ParamValues& v) {
                               vfsim::laws::BernoulliSeparationParameters s;
                               s.p_sub = v.real("p_sub"), s.p_sup = v.real("p_sup"), s.r_sep = v.real("r_sep");
                               s.rho_air = v.real("rho_air"), s.channel = vfsim::laws::read_channel_params(v);
                               return std::make_unique<Abi20Flow>(s);
                           },
                           {{"p_sub", 300.0}});
}

}  // namespace

VFSIM_TEST_PLUGIN("abi20_flow", VFSIM_ABI_MAJOR, 0, VFSIM_BUILD_FINGERPRINT, register_all)
