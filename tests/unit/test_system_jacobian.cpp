// The assembled tangent of every kernel term (elastic with geometric stiffness, viscous,
// inertia, follower pressure, rigid-plane contact, surface law) against central finite
// differences of the assembled residual, in a strained, loaded, contacting state.
#include <catch2/catch.hpp>
#include <random>

#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../support/cubic_contact.hpp"
#include "../support/fd_jacobian.hpp"
#include "../support/structured_mesh.hpp"
#include "../support/tet_mesh.hpp"
#include "fem/system.hpp"

using namespace vfsim;

namespace {

// Test laws: a linear viscosity and a membrane-like bar (the contact law is testing::CubicContact).
struct TestViscosity final : Viscosity {
    Status stress(const Mat3& e, Mat3& s, Tensor4* D) const noexcept override {
        s = 3.0 * e;
        if (D) {
            D->setZero();
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) (*D)(3 * i + j, 3 * i + j) += 1.5, (*D)(3 * i + j, 3 * j + i) += 1.5;
        }
        return Status::ok;
    }
};
struct TestBar final : SurfaceLaw {
    Status facet_force(const Facet& f, const FacetVector& u, FacetVector& r, FacetMatrix* K) const noexcept override {
        const Vec2 d = (f.X[1] - f.X[0]).head<2>();
        const double L = d.norm();
        const Vec2 t = d / L;
        const double N = 50.0 * t.dot(u.segment<2>(2) - u.segment<2>(0)) / L;
        r.head<4>() << -N * t, N * t;
        if (K) {
            const Mat2 tt = 50.0 / L * t * t.transpose();
            K->block<2, 2>(0, 0) = tt, K->block<2, 2>(2, 2) = tt, K->block<2, 2>(0, 2) = -tt,
                              K->block<2, 2>(2, 0) = -tt;
        }
        return Status::ok;
    }
    bool handles_dimension(int dim) const noexcept override { return dim == 2; }
};
/// Linear bars (stiffness k, N/m) along the three edges of a 3D triangle facet; it checks
/// what the kernel hands it (a 3-node facet with a unit normal perpendicular to its edges).
struct TestEdgeBars final : SurfaceLaw {
    Status facet_force(const Facet& f, const FacetVector& u, FacetVector& r, FacetMatrix* K) const noexcept override {
        if (f.dim != 3 || std::abs(f.normal.norm() - 1) > 1e-12 || std::abs(f.normal.dot(f.X[1] - f.X[0])) > 1e-12 ||
            std::abs(f.normal.dot(f.X[2] - f.X[0])) > 1e-12)
            return Status::failed;
        r.head<9>().setZero();
        if (K) K->topLeftCorner<9, 9>().setZero();
        for (int e = 0; e < 3; ++e) {
            const int a = e, b = (e + 1) % 3;
            const Vec3 t = (f.X[b] - f.X[a]).normalized();
            const double k = 20.0 / (f.X[b] - f.X[a]).norm();
            const double N = k * t.dot(u.segment<3>(3 * b) - u.segment<3>(3 * a));
            r.segment<3>(3 * a) -= N * t;
            r.segment<3>(3 * b) += N * t;
            if (K) {
                const Mat3 tt = k * t * t.transpose();
                K->block<3, 3>(3 * a, 3 * a) += tt, K->block<3, 3>(3 * b, 3 * b) += tt;
                K->block<3, 3>(3 * a, 3 * b) -= tt, K->block<3, 3>(3 * b, 3 * a) -= tt;
            }
        }
        return Status::ok;
    }
};

}  // namespace

TEST_CASE("assembled Jacobian matches central differences of the residual", "[kernel][jacobian]") {
    auto sys = std::make_unique<System>(testing::structured_rectangle(1.0, 0.5, 4, 3, 0.0, 0.2));
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = std::make_shared<laws::LinearElastic>(1e3, 0.4, 1000.0);
    r.viscosity = std::make_shared<TestViscosity>();
    r.density = 1000.0;
    sys->add_region(std::move(r));
    sys->constrain(sys->mesh().nodes_of("bottom", 1), {true, true});
    SurfaceTerm s;
    s.name = "top";
    s.facets = sys->facet_group("top");
    s.law = std::make_shared<TestBar>();
    sys->add_surface(std::move(s));
    PressureTerm p;
    p.name = "top";
    p.facets = sys->facet_group("top");
    sys->add_pressure(std::move(p));
    ContactTerm c;
    c.name = "top";
    c.facets = sys->facet_group("top");
    c.law = std::make_shared<testing::CubicContact>();
    c.plane = 0.5;  // the undeformed top: lifted nodes penetrate
    sys->add_contact(std::move(c));
    sys->finalize();

    // Nodal pressures varying along the top; a random strained state lifting the top.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-1, 1);
    auto& pr = sys->pressures()[0].nodal_pressure;
    for (int n : sys->mesh().nodes_of("top", 1)) pr[n] = 40.0 + 20.0 * d(rng);
    const int nd = sys->num_dofs();
    Vector u(nd), v(nd), a(nd);
    for (int i = 0; i < nd; ++i) u[i] = 0.03 * d(rng), v[i] = d(rng), a[i] = d(rng);
    for (int n : sys->mesh().nodes_of("top", 1)) u[sys->dofs().dof(n, 1)] = 0.01 + 0.01 * std::abs(d(rng));
    for (int i = 0; i < nd; ++i)
        if (sys->constrained()[i]) u[i] = v[i] = 0;

    // The integrator couples v and a to u: v = v0 + c_v (u − u0), a = a0 + c_a (u − u0).
    const double c_v = 7.0, c_a = 30.0;
    auto residual = [&](const Vector& uu, Vector& R, SparseMatrix* J) {
        Vector vv = v + c_v * (uu - u), aa = a + c_a * (uu - u);
        AssemblyRequest q;
        q.u = &uu, q.v = &vv, q.a = &aa, q.c_v = c_v, q.c_a = c_a;
        REQUIRE(sys->assemble(q, R, J).ok());
    };
    SparseMatrix J = sys->pattern();
    Vector R0;
    residual(u, R0, &J);
    REQUIRE(sys->contacts()[0].nodal_pressure != std::vector<double>(sys->mesh().nodes.size(), 0.0));

    const Eigen::MatrixXd Jd = Eigen::MatrixXd(J);
    const Eigen::MatrixXd Jfd = testing::fd_jacobian([&](const Vector& x, Vector& R) { residual(x, R, nullptr); }, u,
                                                     1e-6, Jd, sys->constrained());
    const double rel = (Jd - Jfd).norm() / Jd.norm();
    INFO("relative Frobenius error " << rel);
    CHECK(rel < 1e-7);
    // The follower load makes the tangent non-symmetric: this is not a symmetric test case.
    CHECK((Jd - Jd.transpose()).norm() > 1e-6 * Jd.norm());
}

TEST_CASE("assembled Jacobian on a tetrahedron mesh matches central differences", "[kernel][jacobian][kernel3d]") {
    // Every term on P1 tetrahedra: elastic with geometric stiffness, viscous, inertia, a surface
    // law on the triangle facets of the top face y = 0.5, follower pressure there and contact
    // against a tilted rigid plane (an arbitrary unit normal).
    auto sys = std::make_unique<System>(testing::structured_box(1.0, 0.5, 0.5, 3, 2, 2, 0.2, 4));
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = std::make_shared<laws::LinearElastic>(1e3, 0.4, 1000.0);
    r.viscosity = std::make_shared<TestViscosity>();
    r.density = 1000.0;
    sys->add_region(std::move(r));
    sys->constrain(sys->mesh().nodes_of("y0", 2), {true, true, true});
    SurfaceTerm s;
    s.name = "y1";
    s.facets = sys->facet_group("y1");
    s.law = std::make_shared<TestEdgeBars>();
    sys->add_surface(std::move(s));
    PressureTerm p;
    p.name = "y1";
    p.facets = sys->facet_group("y1");
    sys->add_pressure(std::move(p));
    ContactTerm c;
    c.name = "y1";
    c.facets = sys->facet_group("y1");
    c.law = std::make_shared<testing::CubicContact>();
    c.normal = Vec3(0.3, 0.9, -0.2).normalized();
    sys->add_contact(std::move(c));
    sys->finalize();
    // The facets of y1 point out of the block (+y).
    for (int f : sys->facet_group("y1")) CHECK(sys->facets()[f].normal.isApprox(Vec3(0, 1, 0), 1e-12));

    std::mt19937 rng(11);
    std::uniform_real_distribution<double> d(-1, 1);
    const DofMap& dofs = sys->dofs();
    const auto top = sys->mesh().nodes_of("y1", 2);
    auto& pr = sys->pressures()[0].nodal_pressure;
    for (int n : top) pr[n] = 40.0 + 20.0 * d(rng);
    const int nd = sys->num_dofs();
    Vector u(nd), v(nd), a(nd);
    for (int i = 0; i < nd; ++i) u[i] = 0.03 * d(rng), v[i] = d(rng), a[i] = d(rng);
    for (int n : top) u[dofs.dof(n, 1)] = 0.01 + 0.01 * std::abs(d(rng));
    for (int i = 0; i < nd; ++i)
        if (sys->constrained()[i]) u[i] = v[i] = 0;
    // The plane through the median of the top nodes along its normal: half of them penetrate.
    std::vector<double> xn;
    for (int n : top) xn.push_back((sys->mesh().nodes[n] + dofs.node_vector(u, n)).dot(sys->contacts()[0].normal));
    std::nth_element(xn.begin(), xn.begin() + static_cast<long>(xn.size() / 2), xn.end());
    sys->contacts()[0].plane = xn[xn.size() / 2];

    const double c_v = 7.0, c_a = 30.0;
    auto residual = [&](const Vector& uu, Vector& R, SparseMatrix* J) {
        Vector vv = v + c_v * (uu - u), aa = a + c_a * (uu - u);
        AssemblyRequest q;
        q.u = &uu, q.v = &vv, q.a = &aa, q.c_v = c_v, q.c_a = c_a;
        REQUIRE(sys->assemble(q, R, J).ok());
    };
    SparseMatrix J = sys->pattern();
    Vector R0;
    residual(u, R0, &J);
    int pressed = 0;
    for (int n : top) pressed += sys->contacts()[0].nodal_pressure[n] > 0;
    REQUIRE(pressed > 0);
    REQUIRE(pressed < static_cast<int>(top.size()));

    const Eigen::MatrixXd Jd = Eigen::MatrixXd(J);
    const Eigen::MatrixXd Jfd = testing::fd_jacobian([&](const Vector& x, Vector& R) { residual(x, R, nullptr); }, u,
                                                     1e-6, Jd, sys->constrained());
    const double rel = (Jd - Jfd).norm() / Jd.norm();
    INFO("relative Frobenius error " << rel);
    CHECK(rel < 1e-7);
    // Term by term: the pressure alone (its tangent is small next to the rest).
    for (auto& t : sys->contacts()) t.plane = INFINITY;
    auto pressure_only = [&](const Vector& uu, Vector& R, SparseMatrix* Jp, bool with) {
        AssemblyRequest q;
        q.u = &uu;
        q.with_pressure = with;
        REQUIRE(sys->assemble(q, R, Jp).ok());
    };
    SparseMatrix Jp = sys->pattern(), Jn = sys->pattern();
    Vector Rp, Rn;
    pressure_only(u, Rp, &Jp, true);
    pressure_only(u, Rn, &Jn, false);
    const Eigen::MatrixXd Kp = Eigen::MatrixXd(Jp) - Eigen::MatrixXd(Jn);
    const Eigen::MatrixXd Kp_fd = testing::fd_jacobian(
        [&](const Vector& x, Vector& R) {
            Vector Rw, Ro;
            pressure_only(x, Rw, nullptr, true);
            pressure_only(x, Ro, nullptr, false);
            R = Rw - Ro;
        },
        u, 1e-6, Kp, sys->constrained());
    const double rel_p = (Kp - Kp_fd).norm() / Kp.norm();
    INFO("pressure tangent: relative Frobenius error " << rel_p);
    WARN("tet mesh: Jacobian vs central differences, relative Frobenius error " << rel << " (all terms), " << rel_p
                                                                                << " (follower pressure alone)");
    CHECK(Kp.norm() > 0);
    CHECK(rel_p < 1e-7);
}
