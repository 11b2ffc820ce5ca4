// Deliberately broken material for the conformance suite: a swelling Saint Venant–Kirchhoff
// law whose tangent is right only without swelling (v = 1).
//
//     a = v_eff^(−2/3),  v_eff = 1 + ℓ(v − 1),  Ē = a E + ½(a − 1) I,  S = λ tr(Ē) I + 2μ Ē
//     true tangent  C = ∂S/∂E = a (λ I⊗I + 2μ 𝕀);   returned: λ I⊗I + 2μ 𝕀 (the factor a is lost)
//
// Its example leaves v at the default 1 (a = 1), where everything is right: the checks at
// the example pass, and only the parameter spread (v drawn around 1) sees the wrong tangent.
// `vfsim conform` must fail "tangent dP/dF vs central differences" in the spread.
#include <cmath>

#include <vfsim/material.hpp>
#include <vfsim/plugin.hpp>
#include <vfsim/tensor.hpp>

namespace {

using namespace vfsim::tensor;

class SwollenTangent final : public vfsim::Material {
public:
    SwollenTangent(double E, double nu, double v) : lambda_(lame_lambda(E, nu)), mu_(lame_mu(E, nu)), v_(v) {}

    vfsim::Status stress(const vfsim::StressPoint& p, vfsim::Mat3& S, vfsim::Tensor4* C) const noexcept override {
        if (!p.F.allFinite() || !(p.F.determinant() > 0) || !std::isfinite(p.eigen_load))
            return vfsim::Status::inadmissible;
        const double v = 1.0 + p.eigen_load * (v_ - 1.0);
        const double a = 1.0 / std::cbrt(v * v);
        const vfsim::Mat3 E_bar = a * green_lagrange(p.F) + 0.5 * (a - 1.0) * vfsim::Mat3::Identity();
        S = svk_stress(E_bar, lambda_, mu_);
        if (C) *C = isotropic_tangent(lambda_, mu_);  // the defect: should be a · isotropic_tangent
        return vfsim::Status::ok;
    }
    double reference_density() const override { return 1000.0; }

private:
    double lambda_, mu_, v_;
};

void register_all(vfsim::Registry& r) {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E").positive();
    p.real("nu", "1", "Poisson ratio ν").range(-1.0, 0.5, true, true);
    p.real("v", "1", "swelling ratio v = V/V0").fallback(1.0).positive();
    r.add<vfsim::Material>("broken_swollen_tangent",
                           "swelling SVK whose tangent misses the factor v^(-2/3) (deliberately broken)", p,
                           [](const vfsim::ParamValues& v) {
                               return std::make_unique<SwollenTangent>(v.real("E"), v.real("nu"), v.real("v"));
                           },
                           {{"E", 2.5e3}, {"nu", 0.4}});  // v = 1: right at the example
}

}  // namespace

VFSIM_PLUGIN("broken_swollen_tangent", "0.0.1", register_all)
