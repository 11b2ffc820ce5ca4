// Swelling Saint Venant–Kirchhoff law; the physics is written out in swelling_svk.hpp:
//   Ē = v^(−2/3) E + ½(v^(−2/3) − 1) I₃,   S = c_v [λ tr(Ē) I₃ + 2μ Ē],
//   C = c_v v^(−2/3) [λ I⊗I + 2μ 𝕀],       c_v = (m̄′(v−1)+1)·v^(1/3) or v^(m̄′)·v^(1/3),
//   v → v_eff = 1 + ℓ(v − 1) under load stepping.
#include "swelling_svk.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>

#include "../common/isotropic.hpp"

namespace vfsim::laws {

namespace {

/// v^(−2/3) (1), the metric factor between the swollen and the reference configuration.
double swelling_metric(double v) {
    const double c = std::cbrt(v);
    return 1.0 / (c * c);
}

/// Ē = a E + ½(a − 1) I₃ with the metric factor a = v^(−2/3).
Mat3 swollen_green_strain_from_metric(const Mat3& E, double a) { return a * E + 0.5 * (a - 1.0) * Mat3::Identity(); }

}  // namespace

StiffnessLaw parse_stiffness_law(const std::string& name) {
    if (name == "linear") return StiffnessLaw::linear;
    if (name == "power") return StiffnessLaw::power;
    throw Error("swelling_svk: unknown stiffness_law '" + name +
                "'; valid values: linear (c_v = (m̄′(v−1)+1)·v^(1/3)), power (c_v = v^(m̄′)·v^(1/3))");
}

const char* to_string(StiffnessLaw law) { return law == StiffnessLaw::power ? "power" : "linear"; }

double effective_swelling(double v, double eigen_load) { return eigen_load == 1.0 ? v : 1.0 + eigen_load * (v - 1.0); }

double stiffness_factor(double v, double m_slope, StiffnessLaw law) {
    const double modulus_ratio = law == StiffnessLaw::power ? std::pow(v, m_slope) : m_slope * (v - 1.0) + 1.0;
    return modulus_ratio * std::cbrt(v);
}

Mat3 swollen_green_strain(const Mat3& E, double v) { return swollen_green_strain_from_metric(E, swelling_metric(v)); }

SwellingSVK::SwellingSVK(const SwellingSVKParameters& p)
    : lambda_(lame_lambda(p.E, p.nu)),
      mu_(lame_mu(p.E, p.nu)),
      rho_(p.rho),
      rho_v_(p.rho_v),
      v_(p.v),
      m_slope_(p.m_slope),
      law_(p.stiffness_law),
      metric_full_(swelling_metric(p.v)),
      stiffness_full_(stiffness_factor(p.v, p.m_slope, p.stiffness_law)) {
    std::ostringstream why;
    if (!(p.E > 0) || !std::isfinite(p.E)) why << "E = " << p.E << " Pa must be finite and > 0. ";
    if (!(p.nu > -1 && p.nu < 0.5)) why << "nu = " << p.nu << " must lie in (-1, 0.5). ";
    if (!(p.v > 0) || !std::isfinite(p.v)) why << "v = " << p.v << " must be finite and > 0. ";
    if (!std::isfinite(p.m_slope)) why << "m_slope = " << p.m_slope << " must be finite. ";
    // c_v(v_eff) is linear (or a power) in v_eff between 1 and v, so c_v > 0 at full swelling
    // implies c_v > 0 at every load step.
    if (!(stiffness_full_ > 0))
        why << "the stiffness factor c_v = " << stiffness_full_ << " at v = " << p.v << ", m_slope = " << p.m_slope
            << " (" << to_string(p.stiffness_law) << " law) must be > 0 (for the linear law m_slope*(v-1) > -1). ";
    if (!(current_density() > 0))
        why << "the swollen density rho + (v-1)*rho_v = " << current_density() << " kg/m^3 must be > 0. ";
    if (!why.str().empty()) throw Error("swelling_svk: " + why.str());
}

void SwellingSVK::factors(double eigen_load, double& a, double& c_v) const {
    const bool full = eigen_load == 1.0;
    const double v = effective_swelling(v_, eigen_load);
    a = full ? metric_full_ : swelling_metric(v);
    c_v = full ? stiffness_full_ : stiffness_factor(v, m_slope_, law_);
}

namespace {

/// S = c_v [λ tr(Ē) I + 2μ Ē] (Pa) at F (1), the 3×3 form.
Mat3 swollen_stress(const Mat3& F, double a, double c_v, double lambda, double mu) {
    const Mat3 E = tensor::green_lagrange(F);
    const Mat3 E_bar = swollen_green_strain_from_metric(E, a);
    return c_v * tensor::svk_stress(E_bar, lambda, mu);
}

/// The block tangent D(p, q) = C(pair p, pair q) (Pa) of C = c_v a [λ I⊗I + 2μ 𝕀], row-major.
template <int Dim>
void voigt_tangent(double c_v_a, double lambda, double mu, double* D) {
    constexpr int nv = voigt_size<Dim>();
    constexpr auto pair = voigt_pairs<Dim>();
    const Tensor4 C = c_v_a * isotropic_tangent(lambda, mu);
    for (int p = 0; p < nv; ++p)
        for (int q = 0; q < nv; ++q) D[nv * p + q] = C(3 * pair[p][0] + pair[p][1], 3 * pair[q][0] + pair[q][1]);
}

}  // namespace

Status SwellingSVK::stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept {
    if (!p.F.allFinite() || !std::isfinite(p.eigen_load)) return Status::inadmissible;
    if (!(p.F.determinant() > 0)) return Status::inadmissible;
    if (p.eigen_load < 0.0 || p.eigen_load > 1.0) return Status::failed;  // caller's contract

    double a, c_v;
    factors(p.eigen_load, a, c_v);
    S = swollen_stress(p.F, a, c_v, lambda_, mu_);
    if (C) *C = (c_v * a) * isotropic_tangent(lambda_, mu_);
    return Status::ok;
}

// Plane strain, in-plane block F = [[f00, f01], [f10, f11]]: FᵀF has (FᵀF)_zz = 1 and no z
// shears, so E_zz = 0, Ē_zz = ½(a − 1), and tr Ē = Ē_xx + (Ē_yy + Ē_zz), summed as Eigen's
// 3×3 trace sums it; det F = f00 f11 − f01 f10 as the 3×3 cofactor expansion gives it.
template <bool WithZZ>
Status SwellingSVK::plane_strain(const MaterialCells<2>& in, CellStresses<2>& out, double* S_zz) const noexcept {
    const double l = in.eigen_load;
    if (!std::isfinite(l)) return in.n > 0 ? Status::inadmissible : Status::ok;
    const bool in_range = l >= 0.0 && l <= 1.0;
    double a = 1, c_v = 1;
    if (in_range) factors(l, a, c_v);
    const double s = 0.5 * (a - 1.0), lt = lambda_, tm = 2.0 * mu_;
    for (int k = 0; k < in.n; ++k) {
        const double* F = in.F + 4 * k;
        const double f00 = F[0], f01 = F[1], f10 = F[2], f11 = F[3];
        if (!std::isfinite(f00) || !std::isfinite(f01) || !std::isfinite(f10) || !std::isfinite(f11))
            return Status::inadmissible;
        if (!(f00 * f11 - f01 * f10 > 0)) return Status::inadmissible;
        if (!in_range) return Status::failed;  // caller's contract
        const double E00 = 0.5 * ((f00 * f00 + f10 * f10) - 1.0);
        const double E11 = 0.5 * ((f01 * f01 + f11 * f11) - 1.0);
        const double E01 = 0.5 * (f00 * f01 + f10 * f11);
        const double B00 = a * E00 + s, B11 = a * E11 + s, B01 = a * E01, B22 = s;
        const double ltr = lt * (B00 + (B11 + B22));
        double* S = out.S + 3 * k;
        S[0] = c_v * (ltr + tm * B00);
        S[1] = c_v * (ltr + tm * B11);
        S[2] = c_v * (tm * B01);
        if constexpr (WithZZ) S_zz[k] = c_v * (ltr + tm * B22);
    }
    if (out.C && in.n > 0) {
        voigt_tangent<2>(c_v * a, lambda_, mu_, out.C);
        for (int k = 1; k < in.n; ++k) std::copy(out.C, out.C + 9, out.C + 9 * k);
    }
    return Status::ok;
}

Status SwellingSVK::stress_cells(const MaterialCells<2>& in, CellStresses<2>& out) const noexcept {
    return plane_strain<false>(in, out, nullptr);
}

Status SwellingSVK::stress_cells_zz(const MaterialCells<2>& in, CellStresses<2>& out, double* S_zz) const noexcept {
    return plane_strain<true>(in, out, S_zz);
}

Status SwellingSVK::stress_cells(const MaterialCells<3>& in, CellStresses<3>& out) const noexcept {
    const double l = in.eigen_load;
    const bool in_range = std::isfinite(l) && l >= 0.0 && l <= 1.0;
    double a = 1, c_v = 1;
    if (in_range) factors(l, a, c_v);
    for (int k = 0; k < in.n; ++k) {
        const Mat3 F = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(in.F + 9 * k);
        if (!F.allFinite() || !std::isfinite(l)) return Status::inadmissible;
        if (!(F.determinant() > 0)) return Status::inadmissible;
        if (!in_range) return Status::failed;  // caller's contract
        const Mat3 S = swollen_stress(F, a, c_v, lambda_, mu_);
        double* s = out.S + 6 * k;
        s[0] = S(0, 0), s[1] = S(1, 1), s[2] = S(2, 2), s[3] = S(0, 1), s[4] = S(1, 2), s[5] = S(0, 2);
    }
    if (out.C && in.n > 0) {
        voigt_tangent<3>(c_v * a, lambda_, mu_, out.C);
        for (int k = 1; k < in.n; ++k) std::copy(out.C, out.C + 36, out.C + 36 * k);
    }
    return Status::ok;
}

}  // namespace vfsim::laws
