// Conformance checks of a Material (hyperelastic law, total-Lagrangian).
//
// Scale: M = max|C(I)| (Pa), the largest entry of the tangent at F = I without eigenstrain
// (eigen_load = 0); for linear elasticity M = λ + 2μ. Identities that only round-off may
// break (symmetry, objectivity) are held to 1e-10·M·max(1, |F|²); the reference stress to
// 1e-12·M; the tangent to the criteria of FdStudy on P = F S:
//
//     dP = δF S + F (C : sym(Fᵀ δF))
//
// which is cubic in the step along δF even for Saint Venant–Kirchhoff, so the second-order
// test has a truncation range to measure. States: F = I, four plane-strain states R·U
// (stretches 0.8–1.25, det F ∈ [0.7, 1.3], F_zz = 1) and two general 3D states; directions:
// three in-plane and two full 3×3; eigen_load ∈ {1, 0.5} (the deck's full eigenstrain and a
// load step). SVK loses stability in strong compression: the states stay well above it.
#include <vector>

#include <Eigen/Geometry>

#include "conform/checks.hpp"

namespace vfsim::conform {

namespace {

Mat3 contract(const Tensor4& C, const Mat3& A) {
    Mat3 R = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) R(i, j) += C(3 * i + j, 3 * k + l) * A(k, l);
    return R;
}

Mat3 sym(const Mat3& A) { return 0.5 * (A + A.transpose()); }

Eigen::VectorXd flat(const Mat3& A) { return Eigen::Map<const Eigen::VectorXd>(A.data(), 9); }

Mat3 rotation_z(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix(); }

Mat3 random_rotation(std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Vec3 axis(u(g), u(g), u(g));
    if (axis.norm() < 1e-3) axis = Vec3(1, 2, 3);
    return Eigen::AngleAxisd(3.0 * u(g), axis.normalized()).toRotationMatrix();
}

/// Admissible states: I, 4 plane-strain R(θ)·U, 2 full 3D R·U.
std::vector<Mat3> states() {
    auto g = sample_generator();
    std::uniform_real_distribution<double> stretch(0.8, 1.25), angle(-3.0, 3.0);
    std::vector<Mat3> out{Mat3::Identity()};
    while (out.size() < 5) {
        const double s1 = stretch(g), s2 = stretch(g);
        if (s1 * s2 < 0.7 || s1 * s2 > 1.3) continue;
        const Mat3 V = rotation_z(angle(g));
        Mat3 D = Mat3::Identity();
        D(0, 0) = s1;
        D(1, 1) = s2;
        out.push_back(rotation_z(angle(g)) * (V * D * V.transpose()));
    }
    while (out.size() < 7) {
        const double s1 = stretch(g), s2 = stretch(g), s3 = stretch(g);
        if (s1 * s2 * s3 < 0.7 || s1 * s2 * s3 > 1.3) continue;
        const Mat3 V = random_rotation(g);
        const Mat3 D = Vec3(s1, s2, s3).asDiagonal();
        out.push_back(random_rotation(g) * (V * D * V.transpose()));
    }
    return out;
}

std::vector<Mat3> directions() {
    auto g = sample_generator();
    g.discard(1000);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Mat3> d;
    for (int k = 0; k < 5; ++k) {
        Mat3 a = Mat3::Zero();
        const int n = k < 3 ? 2 : 3;  // in-plane first, then full 3×3
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) a(i, j) = u(g);
        d.push_back(a.normalized());
    }
    return d;
}

struct Eval {
    Status status = Status::failed;
    Mat3 S = Mat3::Constant(NAN);
    Tensor4 C = Tensor4::Constant(NAN);
};

/// One evaluation; a law with history gets its initial history (and a scratch for the new).
Eval eval(const Material& m, const Mat3& F, double load, bool tangent = true) {
    Eval e;
    StressPoint p{F, load};
    std::vector<double> h(static_cast<size_t>(std::max(m.history_size(), 0))), h_new(h.size());
    if (!h.empty()) {
        m.initial_history(h.data());
        p.history = h.data();
        p.history_new = h_new.data();
    }
    e.status = m.stress(p, e.S, tangent ? &e.C : nullptr);
    return e;
}

double max_abs(const Mat3& A) { return A.cwiseAbs().maxCoeff(); }

std::string state_label(std::size_t k, double load) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", load);
    return "F#" + std::to_string(k) + " (eigen_load " + b + ")";
}

/// "F#1 = [a b c; d e f; g h i] (J = 1.05)" with 4 significant digits.
std::string state_text(std::size_t k, const Mat3& F) {
    std::string s = "F#" + std::to_string(k) + " = [";
    char b[64];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            std::snprintf(b, sizeof b, "%.4g", F(i, j));
            s += b;
            s += j < 2 ? " " : (i < 2 ? "; " : "]");
        }
    std::snprintf(b, sizeof b, " (J = %.4g)", F.determinant());
    return s + b;
}

}  // namespace

void check_material(const TypeEntry& entry, const ParamValues& v, TypeReport& r) {
    const auto law = make_instance<Material>(entry, v);
    const Material& m = *law;
    auto& out = r.checks;
    const std::vector<double> loads = {1.0, 0.5};

    // --- scale: the tangent at F = I without eigenstrain
    const Eval ref = eval(m, Mat3::Identity(), 0.0);
    const double M = ref.status == Status::ok ? ref.C.cwiseAbs().maxCoeff() : NAN;
    if (!(M > 0) || !std::isfinite(M)) {
        out.push_back(row("tangent at F = I (scale)", "finite, non-zero",
                          ref.status == Status::ok ? sci(M) : status_name(ref.status), false));
        return;
    }
    r.scale = "M = max|C(I)| = " + sci(M) + " Pa (F = I, eigen_load = 0)";

    // --- reference state
    out.push_back(row("S = 0 at F = I (eigen_load 0)", "max|S| <= 1e-12 M", sci(max_abs(ref.S) / M) + " M",
                      max_abs(ref.S) <= 1e-12 * M));

    // --- tangent: dP/dF against central differences of P = F S
    const std::vector<Mat3> Fs = states();
    const std::vector<Mat3> dFs = directions();
    {
        std::string list = "states (eigen_load 1 and 0.5 each): ";
        for (std::size_t k = 0; k < Fs.size(); ++k) list += (k ? ", " : "") + state_text(k, Fs[k]);
        r.notes.push_back(list);
    }
    FdSummary fd;
    int bad_status = 0;
    std::string first_refused;
    for (double load : loads)
        for (std::size_t k = 0; k < Fs.size(); ++k) {
            const Mat3& F = Fs[k];
            const Eval e = eval(m, F, load);
            if (e.status != Status::ok) {
                if (!bad_status++) first_refused = state_label(k, load);
                continue;
            }
            for (std::size_t d = 0; d < dFs.size(); ++d) {
                const Mat3& dF = dFs[d];
                const Mat3 exact = dF * e.S + F * contract(e.C, sym(F.transpose() * dF));
                const auto P = [&](double h) -> Eigen::VectorXd {
                    const Mat3 Fh = F + h * dF;
                    const Eval eh = eval(m, Fh, load, false);
                    if (eh.status != Status::ok) return Eigen::VectorXd::Constant(9, NAN);
                    return flat(Fh * eh.S);
                };
                fd.add(central_study(P, flat(exact), 1e-2 * F.norm(), 1e-6 * F.norm()), 1e-3 * M,
                       state_label(k, load) + ", dF#" + std::to_string(d));
            }
        }
    if (bad_status)
        out.push_back(row("admissible states evaluate", "Status::ok",
                          std::to_string(bad_status) + " refused, first " + first_refused, false));
    fd.rows("tangent dP/dF", out);

    // --- symmetry of S, symmetries of the tangent, objectivity
    double asym = 0, minor = 0, major = 0, objective = 0;
    std::string asym_at, sym_at, objective_at;
    auto g = sample_generator();
    g.discard(2000);
    for (double load : loads)
        for (std::size_t k = 0; k < Fs.size(); ++k) {
            const Mat3& F = Fs[k];
            const Eval e = eval(m, F, load);
            if (e.status != Status::ok) continue;
            const double scale = M * std::max(1.0, F.squaredNorm());
            const double sym_before = std::max(minor, major), objective_before = objective;
            const double a = max_abs(e.S - e.S.transpose()) / scale;
            if (a > asym) asym_at = state_label(k, load);
            asym = std::max(asym, a);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    for (int k = 0; k < 3; ++k)
                        for (int l = 0; l < 3; ++l) {
                            const double c = e.C(3 * i + j, 3 * k + l);
                            minor = std::max({minor, std::abs(c - e.C(3 * j + i, 3 * k + l)) / scale,
                                              std::abs(c - e.C(3 * i + j, 3 * l + k)) / scale});
                            major = std::max(major, std::abs(c - e.C(3 * k + l, 3 * i + j)) / scale);
                        }
            for (const Mat3& Q : {rotation_z(0.7), rotation_z(-2.3), random_rotation(g), random_rotation(g)}) {
                const Eval eq = eval(m, Q * F, load, false);
                objective = std::max(objective, eq.status == Status::ok ? max_abs(eq.S - e.S) / scale : INFINITY);
            }
            if (std::max(minor, major) > sym_before) sym_at = state_label(k, load);
            if (objective > objective_before) objective_at = state_label(k, load);
        }
    const auto at = [](bool ok, const std::string& where) { return ok || where.empty() ? "" : " at " + where; };
    out.push_back(
        row("S symmetric", "max|S - S^T| <= 1e-10 M|F|^2", sci(asym) + at(asym <= 1e-10, asym_at), asym <= 1e-10));
    const double sym_err = std::max(minor, major);
    out.push_back(row("tangent minor + major symmetry", "<= 1e-10 M|F|^2", sci(sym_err) + at(sym_err <= 1e-10, sym_at),
                      sym_err <= 1e-10));
    out.push_back(row("objectivity S(QF) = S(F)", "max|dS| <= 1e-10 M|F|^2",
                      sci(objective) + at(objective <= 1e-10, objective_at), objective <= 1e-10));

    // --- small-strain limit: S(I + εH) = ε C_iso : sym(H) + O(ε²) with the law's E and ν
    const double E = declared_real(entry, v, "E"), nu = declared_real(entry, v, "nu");
    if (std::isnan(E) || std::isnan(nu)) {
        out.push_back(not_applicable("small-strain limit = linear elasticity (E, nu)",
                                     "the law declares no real parameters 'E' and 'nu'"));
    } else {
        const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
        constexpr double small = 1e-6;
        double worst = 0;
        for (const Mat3& H : dFs) {
            const Mat3 lin = small * (lambda * H.trace() * Mat3::Identity() + 2 * mu * sym(H));
            const Eval e = eval(m, Mat3::Identity() + small * H, 0.0, false);
            worst = std::max(worst, e.status == Status::ok ? max_abs(e.S - lin) / max_abs(lin) : INFINITY);
        }
        out.push_back(row("small-strain limit = linear elasticity (E, nu)", "rel. error <= 1e-4 at |H| = 1e-6",
                          sci(worst), worst <= 1e-4));
    }

    // --- the block interface (ABI 2.2), if the law has it, against stress()
    check_material_block(m, Fs, M, out);

    // --- inadmissible input: a clean status, no throw (the call is noexcept)
    {
        Mat3 reflect = Mat3::Identity(), singular = Mat3::Identity(), nan_F = Mat3::Identity(),
             inf_F = Mat3::Identity();
        reflect(1, 1) = -1.0;
        singular(1, 1) = 0.0;
        nan_F(0, 1) = NAN;
        inf_F(1, 0) = INFINITY;
        int ok = 0, n = 0;
        for (const Mat3& F : {reflect, singular, nan_F, inf_F, Mat3(-Mat3::Identity())})
            for (bool tangent : {true, false}) {
                ++n;
                ok += eval(m, F, 1.0, tangent).status == Status::inadmissible;
            }
        out.push_back(row("J <= 0, NaN, inf -> Status::inadmissible", "all",
                          std::to_string(ok) + "/" + std::to_string(n), ok == n));
    }

    // --- densities
    {
        double rho0 = NAN, rho = NAN;
        try {
            rho0 = m.reference_density();
            rho = m.current_density();
        } catch (const std::exception&) {
        }
        const bool ok = std::isfinite(rho0) && rho0 > 0 && std::isfinite(rho) && rho > 0;
        out.push_back(
            row("densities finite and > 0", "reference, current", sci(rho0) + ", " + sci(rho) + " kg/m^3", ok));
    }

    // --- reentrancy
    out.push_back(reentrancy_row([&] {
        std::vector<double> all;
        for (double load : loads)
            for (const Mat3& F : Fs) {
                const Eval e = eval(m, F, load);
                all.push_back(static_cast<double>(e.status));
                all.insert(all.end(), e.S.data(), e.S.data() + 9);
                all.insert(all.end(), e.C.data(), e.C.data() + 81);
            }
        return all;
    }));
}

}  // namespace vfsim::conform
