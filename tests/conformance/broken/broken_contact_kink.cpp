// Deliberately broken contact law for the conformance suite: a kink at δ = 0.
//
//     p_c(δ) = k (δ_s² max(δ,0) + max(δ,0)³),   dp_c/dδ = k (δ_s² + 3 max(δ,0)²) for δ > 0
//
// with k (Pa/m³) and δ_s = 10 µm: continuous, with a consistent tangent, but p_c′(0⁺) = k δ_s²
// ≠ 0 = p_c′(0⁻), so it is not C² (not even C¹). `vfsim conform` must fail its C² checks.
#include <vfsim/contact.hpp>
#include <vfsim/plugin.hpp>

namespace {

class Kink final : public vfsim::Contact {
public:
    explicit Kink(double k) : k_(k) {}
    void pressure(double d, double& p, double& dp) const noexcept override {
        constexpr double ds = 1e-5;  // m
        const double x = d <= 0.0 ? 0.0 : d;
        p = k_ * (ds * ds * x + x * x * x);
        dp = d <= 0.0 ? 0.0 : k_ * (ds * ds + 3 * x * x);
    }

private:
    double k_;
};

void register_all(vfsim::Registry& r) {
    vfsim::ParamList p;
    p.real("k", "Pa/m^3", "penalty stiffness k").positive();
    r.add<vfsim::Contact>(
        "broken_contact_kink", "penalty contact with a kink at zero penetration (deliberately broken)", p,
        [](const vfsim::ParamValues& v) { return std::make_unique<Kink>(v.real("k")); }, {{"k", 1e20}});
}

}  // namespace

VFSIM_PLUGIN("broken_contact_kink", "0.0.1", register_all)
