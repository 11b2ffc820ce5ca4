// A test material with per-cell history (kernel-2: materials may keep history): Saint
// Venant–Kirchhoff plus a "memory" of the strain of the last accepted solve,
//
//     S = λ tr(E) I + 2μ E + β (E − E_h),      E = ½(FᵀF − I),     history h = E_h (9 values)
//
// with h_new = E at every evaluation. The kernel commits h after every accepted solve (static
// load level or time step), so E_h is the strain of the previous solved level and β (E − E_h)
// acts like a viscous stress of a backward-Euler rate. The tangent at fixed h is
// C = λ I⊗I + (2μ + β) 𝕀 (symmetric). A restart that lost the history would restart with
// E_h of its initial value (0) and no longer be bitwise equal: check_stateful_coupling.py runs
// memory_material.toml through a restart and an interrupt.
#include <vfsim/error.hpp>
#include <vfsim/material.hpp>
#include <vfsim/plugin.hpp>

namespace {

class MemorySvk final : public vfsim::Material {
public:
    MemorySvk(double E, double nu, double rho, double beta)
        : lambda_(E * nu / ((1 + nu) * (1 - 2 * nu))), mu_(E / (2 * (1 + nu))), rho_(rho), beta_(beta) {}

    int history_size() const override { return 9; }

    vfsim::Status stress(const vfsim::StressPoint& p, vfsim::Mat3& S, vfsim::Tensor4* C) const noexcept override {
        using vfsim::Mat3;
        if (!p.F.allFinite() || !(p.F.determinant() > 0)) return vfsim::Status::inadmissible;
        if (!p.history || !p.history_new) return vfsim::Status::failed;  // the kernel always passes both
        const Mat3 E = 0.5 * (p.F.transpose() * p.F - Mat3::Identity());
        const Eigen::Map<const Eigen::Matrix<double, 3, 3>> Eh(p.history);
        S = lambda_ * E.trace() * Mat3::Identity() + 2 * mu_ * E + beta_ * (E - Eh);
        Eigen::Map<Eigen::Matrix<double, 3, 3>>(p.history_new) = E;
        if (C) {
            C->setZero();
            const double m = mu_ + 0.5 * beta_;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    (*C)(3 * i + i, 3 * j + j) += lambda_;
                    (*C)(3 * i + j, 3 * i + j) += m;
                    (*C)(3 * i + j, 3 * j + i) += m;
                }
        }
        return vfsim::Status::ok;
    }
    double reference_density() const override { return rho_; }

private:
    double lambda_, mu_, rho_, beta_;
};

vfsim::ParamList params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E").positive();
    p.real("nu", "1", "Poisson ratio ν").range(-1.0, 0.5, /*hi_open=*/true, /*lo_open=*/true);
    p.real("rho", "kg/m^3", "mass density").positive();
    p.real("beta", "Pa", "memory modulus β of the strain since the last accepted solve").non_negative();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Material>("test_memory_svk", "SVK with a memory of the last solved strain (test law with history)",
                           params(), [](const vfsim::ParamValues& v) {
                               return std::make_unique<MemorySvk>(v.real("E"), v.real("nu"), v.real("rho"),
                                                                  v.real("beta"));
                           });
}

}  // namespace

VFSIM_PLUGIN("test_memory_svk", "1.0.0", register_all)
