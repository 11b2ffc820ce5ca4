#pragma once
// A Saint Venant–Kirchhoff law with one deliberate defect, shared by the broken material
// plugins of tests/conformance/broken (each defect is one plugin, so `vfsim conform` must name
// the check it violates):
//
//     E = ½(FᵀF − I),   S = λ tr(E) I + 2μ E + defect,   C = λ I⊗I + 2μ 𝕀 (+ defect)
//     λ = Eν/((1+ν)(1−2ν)),   μ = E/(2(1+ν))          (Pa; E Young's modulus, ν Poisson ratio)
#include <vfsim/material.hpp>
#include <vfsim/plugin.hpp>

namespace broken {

enum class Defect {
    tangent_sign,      ///< C(0,0) = ∂S_xx/∂E_xx returned with the wrong sign
    asymmetric,        ///< S += β (E A − A E), skew, with a consistent tangent
    reference_stress,  ///< S += s₀ I with s₀ = 1e-3·E: not stress free at F = I
};

class Law final : public vfsim::Material {
public:
    Law(double E, double nu, Defect d)
        : lambda_(E * nu / ((1 + nu) * (1 - 2 * nu))), mu_(E / (2 * (1 + nu))), E_(E), defect_(d) {}

    vfsim::Status stress(const vfsim::StressPoint& p, vfsim::Mat3& S, vfsim::Tensor4* C) const noexcept override {
        using vfsim::Mat3;
        if (!p.F.allFinite() || !(p.F.determinant() > 0)) return vfsim::Status::inadmissible;
        const Mat3 E = 0.5 * (p.F.transpose() * p.F - Mat3::Identity());
        S = lambda_ * E.trace() * Mat3::Identity() + 2 * mu_ * E;
        const Mat3 A = vfsim::Vec3(1.0, 2.0, 3.0).asDiagonal();
        const double beta = 0.1 * mu_;
        if (defect_ == Defect::asymmetric) S += beta * (E * A - A * E);
        if (defect_ == Defect::reference_stress) S += 1e-3 * E_ * Mat3::Identity();
        if (C) {
            C->setZero();
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    (*C)(3 * i + i, 3 * j + j) += lambda_;
                    (*C)(3 * i + j, 3 * i + j) += mu_;
                    (*C)(3 * i + j, 3 * j + i) += mu_;
                }
            if (defect_ == Defect::asymmetric)
                // ∂(E A − A E)_ij/∂E_kl = δ_ik A_lj − A_ik δ_lj, symmetrised in kl
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        for (int k = 0; k < 3; ++k)
                            for (int l = 0; l < 3; ++l) {
                                const double d1 = (i == k ? A(l, j) : 0.0) - (l == j ? A(i, k) : 0.0);
                                const double d2 = (i == l ? A(k, j) : 0.0) - (k == j ? A(i, l) : 0.0);
                                (*C)(3 * i + j, 3 * k + l) += 0.5 * beta * (d1 + d2);
                            }
            if (defect_ == Defect::tangent_sign) (*C)(0, 0) = -(*C)(0, 0);
        }
        return vfsim::Status::ok;
    }
    double reference_density() const override { return 1000.0; }

private:
    double lambda_, mu_, E_;
    Defect defect_;
};

inline vfsim::ParamList params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E").positive();
    p.real("nu", "1", "Poisson ratio ν").range(-1.0, 0.5, true, true);
    return p;
}

inline void add(vfsim::Registry& r, const char* name, const char* summary, Defect d) {
    r.add<vfsim::Material>(
        name, summary, params(),
        [d](const vfsim::ParamValues& v) { return std::make_unique<Law>(v.real("E"), v.real("nu"), d); },
        {{"E", 2.5e3}, {"nu", 0.4}});
}

}  // namespace broken
