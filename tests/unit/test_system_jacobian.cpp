// The assembled tangent of every kernel term (elastic with geometric stiffness, viscous,
// inertia, follower pressure, rigid-plane contact, surface law) against central finite
// differences of the assembled residual, in a strained, loaded, contacting state.
#include <catch2/catch.hpp>
#include <random>

#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../support/fd_jacobian.hpp"
#include "../support/structured_mesh.hpp"
#include "fem/system.hpp"

using namespace vfsim;

namespace {

// Test laws: a cubic penalty, a linear viscosity and a membrane-like bar.
struct TestContact final : Contact {
    void pressure(double d, double& p, double& dp) const noexcept override {
        p = d > 0 ? 1e9 * d * d * d : 0.0;
        dp = d > 0 ? 3e9 * d * d : 0.0;
    }
};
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
            K->block<2, 2>(0, 0) = tt, K->block<2, 2>(2, 2) = tt, K->block<2, 2>(0, 2) = -tt, K->block<2, 2>(2, 0) = -tt;
        }
        return Status::ok;
    }
    bool handles_dimension(int dim) const noexcept override { return dim == 2; }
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
    c.law = std::make_shared<TestContact>();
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

