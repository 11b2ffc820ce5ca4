// Block evaluation of the cell laws (vfsim/cell_block.hpp, ABI 2.2): the shipped laws' block
// interfaces against their per-cell ones, and the assembly with blocks against the assembly
// cell by cell (the path of a law with only the per-cell interface), both bit for bit in 2D
// and in 3D: residual, tangent, history-free laws in two interleaved regions, with and without
// eigenstrain load, and the message naming a refused cell.
#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "../../materials/kelvin_voigt/kelvin_voigt.hpp"
#include "../../materials/swelling_svk/swelling_svk.hpp"
#include "../support/structured_mesh.hpp"
#include "../support/tet_mesh.hpp"
#include "fem/system.hpp"
#include "run/contacts.hpp"
#include "run/signal_bus.hpp"
#include "run/step_view.hpp"

using namespace vfsim;

namespace {

laws::SwellingSVKParameters svk(double E, double v, double m, laws::StiffnessLaw law = laws::StiffnessLaw::linear) {
    laws::SwellingSVKParameters p;
    p.E = E;
    p.nu = 0.45;
    p.v = v;
    p.m_slope = m;
    p.stiffness_law = law;
    return p;
}

/// Random F near a rotation: R(θ)·(I + H), |H| ≤ 0.2; in-plane only when dim = 2.
Mat3 random_F(std::mt19937& g, int dim) {
    std::uniform_real_distribution<double> d(-0.2, 0.2), angle(-3.0, 3.0);
    Mat3 H = Mat3::Zero();
    for (int i = 0; i < dim; ++i)
        for (int j = 0; j < dim; ++j) H(i, j) = d(g);
    const Vec3 axis = dim == 2 ? Vec3::UnitZ() : Vec3(d(g), d(g), 1.0).normalized();
    Mat3 F = Eigen::AngleAxisd(angle(g), axis).toRotationMatrix() * (Mat3::Identity() + H);
    if (dim == 2) {  // exactly plane strain (the rotation's F_zz = (1 − cos θ) + cos θ may miss 1 by an ulp)
        F.row(2).setZero();
        F.col(2).setZero();
        F(2, 2) = 1.0;
    }
    return F;
}

/// The block of n random states against stress() point by point: every component equal (==).
template <int Dim>
void material_block_matches(const laws::SwellingSVK& law, double load) {
    constexpr int nv = voigt_size<Dim>();
    constexpr auto pr = voigt_pairs<Dim>();
    std::mt19937 g(Dim * 100 + static_cast<unsigned>(10 * load));
    const int n = 50;
    std::vector<double> F(static_cast<size_t>(n) * Dim * Dim), S(n * nv), C(n * nv * nv);
    std::vector<Mat3> Fs;
    for (int k = 0; k < n; ++k) {
        Fs.push_back(random_F(g, Dim));
        for (int i = 0; i < Dim; ++i)
            for (int J = 0; J < Dim; ++J) F[Dim * Dim * k + Dim * i + J] = Fs[k](i, J);
    }
    MaterialCells<Dim> in;
    in.n = n;
    in.eigen_load = load;
    in.F = F.data();
    CellStresses<Dim> out;
    out.S = S.data();
    out.C = C.data();
    REQUIRE(law.stress_cells(in, out) == Status::ok);
    int differ = 0;
    for (int k = 0; k < n; ++k) {
        Mat3 Sk;
        Tensor4 Ck;
        REQUIRE(law.stress(StressPoint{Fs[k], load}, Sk, &Ck) == Status::ok);
        for (int p = 0; p < nv; ++p) {
            if (S[nv * k + p] != Sk(pr[p][0], pr[p][1]))
                std::cerr << "dim " << Dim << " point " << k << " S" << p << ": " << S[nv * k + p] << " vs "
                          << Sk(pr[p][0], pr[p][1]) << "\n";
            differ += S[nv * k + p] != Sk(pr[p][0], pr[p][1]);
            for (int q = 0; q < nv; ++q) {
                if (C[nv * nv * k + nv * p + q] != Ck(3 * pr[p][0] + pr[p][1], 3 * pr[q][0] + pr[q][1]))
                    std::cerr << "dim " << Dim << " point " << k << " C" << p << q << ": "
                              << C[nv * nv * k + nv * p + q] << " vs "
                              << Ck(3 * pr[p][0] + pr[p][1], 3 * pr[q][0] + pr[q][1]) << "\n";
                differ += C[nv * nv * k + nv * p + q] != Ck(3 * pr[p][0] + pr[p][1], 3 * pr[q][0] + pr[q][1]);
            }
        }
    }
    CHECK(differ == 0);
    if constexpr (Dim == 2) {  // the plane-strain block with S_zz (ABI 2.3): the same S and C, and S_zz
        std::vector<double> Sz(S.size()), Cz(C.size()), zz(n);
        CellStresses<2> outz;
        outz.S = Sz.data(), outz.C = Cz.data();
        REQUIRE(law.stress_cells_zz(in, outz, zz.data()) == Status::ok);
        CHECK(Sz == S);
        CHECK(Cz == C);
        int differ_zz = 0;
        for (int k = 0; k < n; ++k) {
            Mat3 Sk;
            REQUIRE(law.stress(StressPoint{Fs[k], load}, Sk, nullptr) == Status::ok);
            differ_zz += zz[k] != Sk(2, 2);
        }
        CHECK(differ_zz == 0);
    }
    // A refused point: the status stress() gives it.
    F[Dim * Dim * 7] = NAN;
    CHECK(law.stress_cells(in, out) == Status::inadmissible);
    Mat3 reflected = Mat3::Identity();  // det F = -1
    reflected(0, 0) = -1.0;
    for (int i = 0; i < Dim; ++i)
        for (int J = 0; J < Dim; ++J) F[Dim * Dim * 7 + Dim * i + J] = reflected(i, J);
    Mat3 Sk;
    CHECK(law.stress(StressPoint{reflected, load}, Sk, nullptr) == Status::inadmissible);
    CHECK(law.stress_cells(in, out) == Status::inadmissible);
}

template <int Dim>
void viscosity_block_matches(const laws::KelvinVoigt& law) {
    constexpr int nv = voigt_size<Dim>();
    constexpr auto pr = voigt_pairs<Dim>();
    std::mt19937 g(7 + Dim);
    std::uniform_real_distribution<double> d(-300.0, 300.0);
    const int n = 40;
    std::vector<double> rate(n * nv), S(n * nv), D(n * nv * nv);
    for (double& r : rate) r = d(g);
    RateCells<Dim> in;
    in.n = n;
    in.rate = rate.data();
    CellStresses<Dim> out;
    out.S = S.data();
    out.C = D.data();
    REQUIRE(law.stress_cells(in, out) == Status::ok);
    int differ = 0;
    for (int k = 0; k < n; ++k) {
        Mat3 r = Mat3::Zero();
        for (int p = 0; p < nv; ++p) r(pr[p][0], pr[p][1]) = r(pr[p][1], pr[p][0]) = rate[nv * k + p];
        Mat3 s;
        Tensor4 Dk;
        REQUIRE(law.stress(r, s, &Dk) == Status::ok);
        for (int p = 0; p < nv; ++p) {
            differ += S[nv * k + p] != s(pr[p][0], pr[p][1]);
            for (int q = 0; q < nv; ++q)
                differ += D[nv * nv * k + nv * p + q] != Dk(3 * pr[p][0] + pr[p][1], 3 * pr[q][0] + pr[q][1]);
        }
    }
    CHECK(differ == 0);
    rate[5] = INFINITY;
    CHECK(law.stress_cells(in, out) == Status::inadmissible);
}

/// The same law behind the per-cell interface only (what a plugin of ABI 2.1 offers).
struct PerCellMaterial final : Material {
    std::shared_ptr<const Material> law;
    explicit PerCellMaterial(std::shared_ptr<const Material> l) : law(std::move(l)) {}
    Status stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept override { return law->stress(p, S, C); }
    double reference_density() const override { return law->reference_density(); }
};
struct PerCellViscosity final : Viscosity {
    std::shared_ptr<const Viscosity> law;
    explicit PerCellViscosity(std::shared_ptr<const Viscosity> l) : law(std::move(l)) {}
    Status stress(const Mat3& r, Mat3& s, Tensor4* D) const noexcept override { return law->stress(r, s, D); }
};

/// swelling_svk behind the interfaces of ABI 2.2 (MaterialBlock, no PlaneStrainBlock), or of
/// ABI 2.3 (both); counting the calls of each block entry point.
struct Block22Material : Material, MaterialBlock {
    std::shared_ptr<const laws::SwellingSVK> law;
    mutable int calls2 = 0, calls3 = 0;
    explicit Block22Material(std::shared_ptr<const laws::SwellingSVK> l) : law(std::move(l)) {}
    Status stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept override { return law->stress(p, S, C); }
    Status stress_cells(const MaterialCells<2>& in, CellStresses<2>& out) const noexcept override {
        ++calls2;
        return law->stress_cells(in, out);
    }
    Status stress_cells(const MaterialCells<3>& in, CellStresses<3>& out) const noexcept override {
        ++calls3;
        return law->stress_cells(in, out);
    }
    double reference_density() const override { return law->reference_density(); }
};
struct Block23Material final : Block22Material, PlaneStrainBlock {
    mutable int calls_zz = 0;
    using Block22Material::Block22Material;
    Status stress_cells_zz(const MaterialCells<2>& in, CellStresses<2>& out, double* S_zz) const noexcept override {
        ++calls_zz;
        return law->stress_cells_zz(in, out, S_zz);
    }
};

/// How the test systems offer their elastic laws.
enum class Offer { blocks, per_cell, abi22, abi23 };

/// Two interleaved regions (even and odd cells: a swollen cover and a body), Kelvin–Voigt in
/// both (in the cover only when not `body_viscous`), with the elastic laws offered as `offer`
/// says (per_cell: the viscosity too).
std::unique_ptr<System> two_region_system(Mesh mesh, Offer offer, bool body_viscous = true) {
    const bool per_cell = offer == Offer::per_cell;
    auto sys = std::make_unique<System>(std::move(mesh));
    const auto cover_law = std::make_shared<laws::SwellingSVK>(svk(2.5e3, 1.3, -0.8)),
               body_law = std::make_shared<laws::SwellingSVK>(svk(5e3, 1.0, 0.0));
    auto offered = [&](std::shared_ptr<const laws::SwellingSVK> l) -> std::shared_ptr<const Material> {
        if (offer == Offer::abi22) return std::make_shared<Block22Material>(std::move(l));
        if (offer == Offer::abi23) return std::make_shared<Block23Material>(std::move(l));
        return l;
    };
    const std::shared_ptr<const Material> cover = offered(cover_law), body = offered(body_law);
    const std::shared_ptr<const Viscosity> eta = std::make_shared<laws::KelvinVoigt>(0.5);
    for (int part = 0; part < 2; ++part) {
        Region r;
        r.name = part ? "body" : "cover";
        for (int c = part; c < sys->mesh().num_cells(); c += 2) r.cells.push_back(c);
        const auto& law = part ? body : cover;
        r.material = per_cell ? std::make_shared<PerCellMaterial>(law) : law;
        if (!part || body_viscous) {
            r.viscosity = per_cell ? std::make_shared<PerCellViscosity>(eta) : eta;
            r.viscosity_type = "kelvin_voigt";
        }
        r.material_type = "swelling_svk";
        r.density = 1000.0;
        sys->add_region(std::move(r));
    }
    sys->finalize();
    return sys;
}

std::unique_ptr<System> two_region_system(Mesh mesh, bool per_cell) {
    return two_region_system(std::move(mesh), per_cell ? Offer::per_cell : Offer::blocks);
}

/// Residual and tangent of both systems (and of the first with blocks forbidden) bit for bit.
void assemblies_match(const std::function<Mesh()>& mesh) {
    auto blocks = two_region_system(mesh(), false);
    auto cells = two_region_system(mesh(), true);
    REQUIRE(blocks->evaluates_in_blocks());
    REQUIRE_FALSE(cells->evaluates_in_blocks());
    std::mt19937 g(3);
    std::uniform_real_distribution<double> d(-1, 1);
    const int n = blocks->num_dofs();
    Vector u(n), v(n), a(n);
    for (int i = 0; i < n; ++i) u[i] = 0.02 * d(g), v[i] = d(g), a[i] = d(g);
    for (double load : {1.0, 0.5, 0.0})
        for (bool with_v : {true, false})
            for (bool tangent : {true, false}) {
                AssemblyRequest q;
                q.u = &u, q.v = with_v ? &v : nullptr, q.a = &a, q.c_v = 7.0, q.c_a = 30.0, q.load = load;
                Vector R1, R2, R3;
                SparseMatrix J1 = blocks->pattern(), J2 = cells->pattern(), J3 = blocks->pattern();
                REQUIRE(blocks->assemble(q, R1, tangent ? &J1 : nullptr).ok());
                REQUIRE(cells->assemble(q, R2, tangent ? &J2 : nullptr).ok());
                blocks->allow_block_evaluation(false);
                REQUIRE_FALSE(blocks->evaluates_in_blocks());
                REQUIRE(blocks->assemble(q, R3, tangent ? &J3 : nullptr).ok());
                blocks->allow_block_evaluation(true);
                INFO("load " << load << ", velocity " << with_v << ", tangent " << tangent);
                CHECK(R1.norm() > 0);
                CHECK((R1.array() == R2.array()).all());
                CHECK((R1.array() == R3.array()).all());
                if (tangent) {
                    const Eigen::Map<const Vector> k1(J1.valuePtr(), J1.nonZeros()), k2(J2.valuePtr(), J2.nonZeros()),
                        k3(J3.valuePtr(), J3.nonZeros());
                    CHECK((k1.array() == k2.array()).all());
                    CHECK((k1.array() == k3.array()).all());
                }
            }

    // A refused state (one cell turned inside out): the same message from both paths.
    Vector bad = u;
    const auto& cell = blocks->mesh().cells[5];
    const Vec3 x0 = blocks->mesh().nodes[cell[0]];
    for (int i = 0; i < blocks->dim(); ++i)  // move node 0 far through the opposite side
        bad[blocks->dofs().dof(cell[0], i)] =
            3.0 * (blocks->mesh().nodes[cell[1]][i] - x0[i]) + 3.0 * (blocks->mesh().nodes[cell[2]][i] - x0[i]);
    AssemblyRequest q;
    q.u = &bad, q.v = &v;
    Vector R1, R2;
    const AssemblyStatus s1 = blocks->assemble(q, R1, nullptr), s2 = cells->assemble(q, R2, nullptr);
    CHECK_FALSE(s1.ok());
    CHECK(s1.status == s2.status);
    CHECK(s1.where == s2.where);
    CHECK(s1.where.find("material swelling_svk") != std::string::npos);
}

/// The step view's stresses (evaluated per level in blocks: in 2D the plane-strain block with
/// S_zz of a 2.3 law, the 3D block of a 2.2 law; in 3D the 3D block) against the per-cell laws'
/// σ_el = F S Fᵀ / det F, σ_v and ε̇; each level is evaluated once, through the path expected.
void step_view_matches(const std::function<Mesh()>& mesh, Offer offer) {
    auto blocks = two_region_system(mesh(), offer);
    auto cells = two_region_system(mesh(), Offer::per_cell);
    SignalBus bus("signals");
    ContactBlocks contacts;
    SystemStepView vb(*blocks, bus, contacts, 10, 1e-5), vc(*cells, bus, contacts, 10, 1e-5);
    const auto& law = dynamic_cast<const Block22Material&>(blocks->material(0));
    const auto* law23 = dynamic_cast<const Block23Material*>(&law);
    const bool plane = blocks->dim() == 2;
    std::mt19937 g(5);
    std::uniform_real_distribution<double> d(-1, 1);
    const int n = blocks->num_dofs();
    for (int level = 1; level <= 2; ++level) {
        Vector u(n), v(n);
        for (int i = 0; i < n; ++i) u[i] = 0.02 * d(g), v[i] = d(g);
        vb.set_level(level, 0.0, u, v), vc.set_level(level, 0.0, u, v);
        double worst = 0, scale = 0;
        for (int c = 0; c < blocks->mesh().num_cells(); ++c) {
            const Mat3 se = vb.elastic_cauchy_stress(c), sv = vb.viscous_stress(c), r = vb.strain_rate(c);
            scale = std::max(scale, vc.elastic_cauchy_stress(c).norm());
            worst = std::max(worst, (se - vc.elastic_cauchy_stress(c)).norm());
            CHECK((sv.array() == vc.viscous_stress(c).array()).all());
            CHECK((r.array() == vc.strain_rate(c).array()).all());
            CHECK(std::abs(se(2, 2)) > 0);  // σ_zz of the swollen plane-strain state is not zero
        }
        // The bulk calls (ABI 2.4) against the laws called here directly: σ_el = F S Fᵀ / det F
        // and σ_v of the per-cell system's own law objects, in the Voigt order xx, yy, zz, xy,
        // yz, xz (exactly, through the per-cell path; to round-off through the blocks); ε̇
        // against the element's sym ∇v bit for bit.
        const int nc = blocks->mesh().num_cells();
        for (const SystemStepView* view : {&vb, &vc}) {
            const double *el = view->elastic_cauchy_stresses(), *vs = view->viscous_stresses(),
                         *er = view->strain_rates();
            REQUIRE(el != nullptr);
            REQUIRE(vs != nullptr);
            REQUIRE(er != nullptr);
            double el_worst = 0, el_scale = 0, v_worst = 0, v_scale = 0;
            int rate_mismatches = 0;
            for (int c = 0; c < nc; ++c) {
                StressPoint sp;
                sp.F = cells->deformation_gradient(c, u);
                Mat3 S;
                REQUIRE(cells->material(c).stress(sp, S, nullptr) == Status::ok);
                const Mat3 sigma = sp.F * S * sp.F.transpose() / sp.F.determinant();
                const Mat3 rate = cells->strain_rate(c, v);
                Mat3 Sv = Mat3::Zero();
                if (const auto& visc = cells->regions()[cells->cell_region()[c]].viscosity)
                    REQUIRE(visc->stress(rate, Sv, nullptr) == Status::ok);
                for (int p = 0; p < 6; ++p) {
                    const int I = voigt_pairs<3>()[p][0], J = voigt_pairs<3>()[p][1];
                    el_worst = std::max(el_worst, std::abs(el[6 * c + p] - sigma(I, J)));
                    el_scale = std::max(el_scale, std::abs(sigma(I, J)));
                    v_worst = std::max(v_worst, std::abs(vs[6 * c + p] - Sv(I, J)));
                    v_scale = std::max(v_scale, std::abs(Sv(I, J)));
                    rate_mismatches += er[6 * c + p] != rate(I, J) || er[6 * c + p] != rate(J, I);
                }
            }
            INFO("bulk σ_el off by " << el_worst << " of " << el_scale << " Pa, σ_v by " << v_worst << " of " << v_scale
                                     << " Pa");
            CHECK(el_scale > 10.0);
            CHECK(v_scale > 0.0);
            CHECK(el_worst <= (view == &vc ? 0.0 : 1e-12 * el_scale));
            CHECK(v_worst <= 1e-13 * v_scale);
            CHECK(rate_mismatches == 0);
        }
        std::vector<int> all(nc);
        for (int c = 0; c < nc; ++c) all[c] = c;
        std::vector<double> F9(9 * nc), F4(4 * nc);
        blocks->deformation_gradients(all.data(), nc, u, false, F9.data());
        if (plane) blocks->deformation_gradients(all.data(), nc, u, true, F4.data());
        int f_mismatches = 0;
        for (int c = 0; c < nc; ++c) {
            const Mat3 F = blocks->deformation_gradient(c, u);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    f_mismatches += F9[9 * c + 3 * i + j] != F(i, j);
                    if (plane && i < 2 && j < 2) f_mismatches += F4[4 * c + 2 * i + j] != F(i, j);
                }
        }
        CHECK(f_mismatches == 0);
        INFO("level " << level << ": max |σ_el,blocks − σ_el,per cell| " << worst << " Pa of " << scale);
        CHECK(scale > 10.0);
        CHECK(worst <= 1e-12 * scale);
        // One block call per level for this law's cells, through the expected entry point.
        const bool zz_path = plane && law23;
        CHECK((law23 ? law23->calls_zz : 0) == (zz_path ? level : 0));
        CHECK(law.calls3 == (zz_path ? 0 : level));
        CHECK(law.calls2 == 0);
    }

    // A cell turned inside out: the block refuses it, the group goes cell by cell, and only that
    // cell's σ_el is NaN, as on the per-cell path (the other cells keep their values).
    Vector u = Vector::Zero(n), v = Vector::Zero(n);
    const auto& cell = blocks->mesh().cells[4];  // an even cell: the swollen cover's law
    const Vec3 x0 = blocks->mesh().nodes[cell[0]];
    for (int i = 0; i < blocks->dim(); ++i)
        u[blocks->dofs().dof(cell[0], i)] =
            3.0 * (blocks->mesh().nodes[cell[1]][i] - x0[i]) + 3.0 * (blocks->mesh().nodes[cell[2]][i] - x0[i]);
    vb.set_level(3, 0.0, u, v), vc.set_level(3, 0.0, u, v);
    int nan_blocks = 0, nan_cells = 0, differ = 0;
    for (int c = 0; c < blocks->mesh().num_cells(); ++c) {
        const Mat3 se = vb.elastic_cauchy_stress(c), sc = vc.elastic_cauchy_stress(c);
        nan_blocks += se.hasNaN(), nan_cells += sc.hasNaN();
        if (!sc.hasNaN()) differ += (se - sc).norm() > 1e-12 * std::max(1.0, sc.norm());
    }
    CHECK(vb.elastic_cauchy_stress(4).hasNaN());
    CHECK(nan_cells >= 1);
    CHECK(nan_blocks == nan_cells);
    CHECK(differ == 0);
}

/// System::keep_kinematics: after an assembly at (u, v), deformation_gradients(u) and
/// strain_rates(v) copy the assembly's slots (the values computed afresh from copies of u, v,
/// bit for bit), and so does the step view; another vector, a later assembly (kept or not),
/// forget_kinematics(), an assembly without velocity or a region without a viscous law (no
/// rates in the slots) computes again. The kept vectors are changed against the contract on
/// purpose, to see which path runs.
void kept_kinematics_match(const std::function<Mesh()>& mesh, bool body_viscous) {
    auto sys = two_region_system(mesh(), Offer::blocks, body_viscous);
    REQUIRE(sys->evaluates_in_blocks());
    const int n = sys->num_dofs(), nc = sys->mesh().num_cells();
    const bool plane = sys->dim() == 2;
    std::mt19937 g(11);
    std::uniform_real_distribution<double> d(-1, 1);
    Vector u(n), v(n), a = Vector::Zero(n);
    for (int i = 0; i < n; ++i) u[i] = 0.02 * d(g), v[i] = d(g);
    std::vector<int> all(nc);
    for (int c = 0; c < nc; ++c) all[c] = c;
    struct Kin {
        std::vector<double> F, rate;  // F: 3×3 then (2D) the in-plane block; ε̇: 6 per cell
    };
    auto kinematics = [&](const Vector& uu, const Vector& vv) {
        Kin k;
        k.F.resize(13 * static_cast<size_t>(nc));
        k.rate.resize(6 * static_cast<size_t>(nc));
        sys->deformation_gradients(all.data(), nc, uu, false, k.F.data());
        if (plane) sys->deformation_gradients(all.data(), nc, uu, true, k.F.data() + 9 * nc);
        sys->strain_rates(vv, k.rate.data());
        return k;
    };
    AssemblyRequest q;
    q.u = &u, q.v = &v, q.a = &a, q.c_v = 7.0, q.c_a = 30.0;
    Vector R;
    REQUIRE(sys->assemble(q, R, nullptr).ok());
    sys->keep_kinematics(u, v);
    const Vector u0 = u, v0 = v;
    const Kin fresh = kinematics(u0, v0);  // other vectors: computed
    Kin now = kinematics(u, v);            // kept: copied, the same bits
    CHECK(now.F == fresh.F);
    CHECK(now.rate == fresh.rate);

    // The step view on the kept state gives the view's tensors on copies bit for bit.
    {
        SignalBus bus("signals");
        ContactBlocks contacts;
        SystemStepView kept(*sys, bus, contacts, 10, 1e-5), copies(*sys, bus, contacts, 10, 1e-5);
        const Vector uc = u, vc = v;
        kept.set_level(1, 0.0, u, v), copies.set_level(1, 0.0, uc, vc);
        const size_t m = 6 * static_cast<size_t>(nc);
        const double *ek = kept.elastic_cauchy_stresses(), *vk = kept.viscous_stresses(), *rk = kept.strain_rates();
        const double *ec = copies.elastic_cauchy_stresses(), *vcs = copies.viscous_stresses(),
                     *rc = copies.strain_rates();
        CHECK(std::equal(ek, ek + m, ec));
        CHECK(std::equal(vk, vk + m, vcs));
        CHECK(std::equal(rk, rk + m, rc));
    }

    // Changed values of the kept vectors are not seen while the kept kinematics stand (ε̇ is
    // computed when a region has no viscous law: the slots then hold no rate of every cell).
    u *= 1.5, v *= 1.5;
    const Kin scaled = kinematics(Vector(u), Vector(v));
    REQUIRE(scaled.F != fresh.F);
    REQUIRE(scaled.rate != fresh.rate);
    now = kinematics(u, v);
    CHECK(now.F == fresh.F);
    CHECK(now.rate == (body_viscous ? fresh : scaled).rate);

    // An assembly without velocity, kept: F of that assembly, ε̇ computed (the slots still hold
    // the rates of v0 from the first assembly, which would be wrong now).
    q.v = nullptr;
    REQUIRE(sys->assemble(q, R, nullptr).ok());
    sys->keep_kinematics(u, v);
    u *= 2.0, v *= 2.0;
    const Kin twice = kinematics(Vector(u), Vector(v));
    REQUIRE(twice.F != scaled.F);
    now = kinematics(u, v);
    CHECK(now.F == scaled.F);
    CHECK(now.rate == twice.rate);

    // An assembly without keep_kinematics() ends what was kept, and so does forget_kinematics().
    REQUIRE(sys->assemble(q, R, nullptr).ok());
    u = u0, v = v0;
    now = kinematics(u, v);
    CHECK(now.F == fresh.F);
    CHECK(now.rate == fresh.rate);
    REQUIRE(sys->assemble(q, R, nullptr).ok());  // at u0
    sys->keep_kinematics(u, v);
    sys->forget_kinematics();
    u *= 1.5;
    CHECK(kinematics(u, v).F == scaled.F);
}

}  // namespace

TEST_CASE("kept kinematics: F and ε̇ of the last assembly, bit for bit, and only while they hold", "[blocks][kernel]") {
    auto rectangle = [] { return testing::structured_rectangle(1.0, 0.5, 6, 4, 0.0, 0.2); };
    auto box = [] { return testing::structured_box(1.0, 0.5, 0.5, 3, 2, 2, 0.2, 4); };
    SECTION("2D") { kept_kinematics_match(rectangle, true); }
    SECTION("2D, a region without a viscous law") { kept_kinematics_match(rectangle, false); }
    SECTION("3D") { kept_kinematics_match(box, true); }
    SECTION("3D, a region without a viscous law") { kept_kinematics_match(box, false); }
}

TEST_CASE("step view: stresses in blocks equal the laws cell by cell", "[blocks][kernel]") {
    auto rectangle = [] { return testing::structured_rectangle(1.0, 0.5, 6, 4, 0.0, 0.2); };
    auto box = [] { return testing::structured_box(1.0, 0.5, 0.5, 3, 2, 2, 0.2, 4); };
    SECTION("2D, ABI 2.3 law (plane-strain block with S_zz)") { step_view_matches(rectangle, Offer::abi23); }
    SECTION("2D, ABI 2.2 law (3D block)") { step_view_matches(rectangle, Offer::abi22); }
    SECTION("3D, ABI 2.3 law (3D block)") { step_view_matches(box, Offer::abi23); }
}

TEST_CASE("swelling_svk: block evaluation equals stress() bit for bit", "[blocks][material]") {
    for (auto law_kind : {laws::StiffnessLaw::linear, laws::StiffnessLaw::power}) {
        const laws::SwellingSVK law(svk(2.5e3, 1.3, -0.8, law_kind));
        for (double load : {1.0, 0.5, 0.0}) {
            material_block_matches<2>(law, load);
            material_block_matches<3>(law, load);
        }
    }
    // An eigen_load outside [0, 1] is the caller's error: Status::failed, as stress() says.
    const laws::SwellingSVK law(svk(2.5e3, 1.3, -0.8));
    const double F[4] = {1.0, 0.0, 0.0, 1.0};
    double S[3];
    MaterialCells<2> in;
    in.n = 1, in.eigen_load = 1.5, in.F = F;
    CellStresses<2> out;
    out.S = S;
    Mat3 S3;
    CHECK(law.stress(StressPoint{Mat3::Identity(), 1.5}, S3, nullptr) == Status::failed);
    CHECK(law.stress_cells(in, out) == Status::failed);
}

TEST_CASE("kelvin_voigt: block evaluation equals stress() bit for bit", "[blocks][viscosity]") {
    const laws::KelvinVoigt law(0.5);
    viscosity_block_matches<2>(law);
    viscosity_block_matches<3>(law);
}

TEST_CASE("assembly in blocks equals the assembly cell by cell, 2D", "[blocks][kernel]") {
    assemblies_match([] { return testing::structured_rectangle(1.0, 0.5, 6, 4, 0.0, 0.2); });
}

TEST_CASE("assembly in blocks equals the assembly cell by cell, 3D", "[blocks][kernel][kernel3d]") {
    assemblies_match([] { return testing::structured_box(1.0, 0.5, 0.5, 3, 2, 2, 0.2, 4); });
}

TEST_CASE("all_finite: Inf and NaN anywhere in a block are found, every finite value passes", "[blocks]") {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> x = {0.0,
                             -0.0,
                             1.0,
                             -3.5e300,
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::min()};
    CHECK(vfsim::cells::all_finite(x.data(), static_cast<int>(x.size())));
    CHECK(vfsim::cells::all_finite(x.data(), 0));
    for (const double bad : {inf, -inf, nan, -nan}) {
        for (size_t at = 0; at < x.size(); ++at) {
            std::vector<double> y = x;
            y[at] = bad;
            CHECK_FALSE(vfsim::cells::all_finite(y.data(), static_cast<int>(y.size())));
        }
    }
}
