// A plugin built against the frozen ABI 1.0 headers of this folder (entry point
// vfsim_plugin_v1, TypeEntry without `example`, Registry::add calling the 1.0 insert()). The
// ABI-2 kernel must refuse it at load time with a message naming both majors (test
// conform_abi_v1_0_refused), without registering anything (its static initialisers and the
// entry point are all that runs). An ABI-1 *flow* cannot even be mapped lazily (its typeinfo
// refers to vfsim::Flow, which ABI 2 does not have); the loader's message then says so.
//
//     S = λ tr(E) I + 2μ E,   E = ½(FᵀF − I),   C = λ I⊗I + 2μ 𝕀   (Pa; E, ν from the defaults)
#include <vfsim/plugin.hpp>

namespace {

class Svk final : public vfsim::Material {
public:
    Svk(double E, double nu) : lambda_(E * nu / ((1 + nu) * (1 - 2 * nu))), mu_(E / (2 * (1 + nu))) {}
    vfsim::Status stress(const vfsim::StressPoint& p, vfsim::Mat3& S, vfsim::Tensor4* C) const noexcept override {
        using vfsim::Mat3;
        if (!p.F.allFinite() || !(p.F.determinant() > 0)) return vfsim::Status::inadmissible;
        const Mat3 E = 0.5 * (p.F.transpose() * p.F - Mat3::Identity());
        S = lambda_ * E.trace() * Mat3::Identity() + 2 * mu_ * E;
        if (C) {
            C->setZero();
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    (*C)(3 * i + i, 3 * j + j) += lambda_;
                    (*C)(3 * i + j, 3 * i + j) += mu_;
                    (*C)(3 * i + j, 3 * j + i) += mu_;
                }
        }
        return vfsim::Status::ok;
    }
    double reference_density() const override { return 1000.0; }

private:
    double lambda_, mu_;
};

void register_all(vfsim::Registry& r) {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E").fallback(2.5e3).positive();
    p.real("nu", "1", "Poisson ratio ν").fallback(0.4).range(-1.0, 0.5, true, true);
    r.add<vfsim::Material>(
        "abi_v1_0_svk", "Saint Venant–Kirchhoff built against the ABI 1.0 headers", p,
        [](const vfsim::ParamValues& v) { return std::make_unique<Svk>(v.real("E"), v.real("nu")); });
}

}  // namespace

VFSIM_PLUGIN("abi_v1_0_svk", "1.0.0", register_all)
