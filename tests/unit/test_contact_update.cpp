// [newton] contact_update = "woodbury" (fem/contact_update.hpp): a factorisation J₀ of the
// state x₀, corrected at x₁, solves with J₀ − K_c(x₀) + K_c(x₁) (the contact stiffness of x₁)
// to round-off, in 2D and in 3D with a tilted plane, as the contact set changes between them.
#include <catch2/catch.hpp>
#include <random>

#include <Eigen/Dense>

#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../support/cubic_contact.hpp"
#include "../support/structured_mesh.hpp"
#include "../support/tet_mesh.hpp"
#include "fem/contact_update.hpp"
#include "fem/system.hpp"
#include "solve/klu_solver.hpp"

using namespace vfsim;

namespace {

/// One linear-elastic region over the whole mesh (geometrically nonlinear: SVK).
void add_solid(System& sys) {
    Region r;
    r.name = "solid";
    r.cells = sys.mesh().cells_of("solid");
    r.material = std::make_shared<laws::LinearElastic>(1e3, 0.4, 1000.0);
    r.density = 1000.0;
    sys.add_region(std::move(r));
}

/// The check on a system whose one contact term is on `face` (plane at `plane`), between two states
/// that lift that face by 0.01 and 0.012 (each node ±100 %), so the contact set changes.
void check_correction(System& sys, const std::string& face, int dim, double plane, unsigned seed) {
    const int nd = sys.num_dofs();
    const DofMap& dofs = sys.dofs();
    ContactTerm& term = sys.contacts()[0];
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1, 1);
    const auto top = sys.mesh().nodes_of(face, dim - 1);
    auto state = [&](double lift) {
        Vector u(nd);
        for (int i = 0; i < nd; ++i) u[i] = 1e-3 * d(rng);
        for (int n : top) u[dofs.dof(n, 1)] = lift * (1 + d(rng));  // some nodes in contact, some not
        for (int i = 0; i < nd; ++i)
            if (sys.constrained()[i]) u[i] = 0;
        return u;
    };
    const Vector u0 = state(0.01), u1 = state(0.012);
    const Vector zero = Vector::Zero(nd);
    SparseMatrix J = sys.pattern();
    Vector R;
    auto assemble = [&](const Vector& u, bool contact, SparseMatrix* Jp) {
        term.plane = contact ? plane : INFINITY;
        AssemblyRequest q;
        q.u = &u, q.v = &zero, q.a = &zero, q.c_v = 5.0, q.c_a = 40.0;
        REQUIRE(sys.assemble(q, R, Jp).ok());
        return Jp ? Eigen::MatrixXd(*Jp) : Eigen::MatrixXd();
    };
    const Eigen::MatrixXd Kc0 = assemble(u0, true, &J) - assemble(u0, false, &J);
    const Eigen::MatrixXd Kc1 = assemble(u1, true, &J) - assemble(u1, false, &J);
    REQUIRE(Kc0.norm() > 0);
    REQUIRE((Kc1 - Kc0).norm() > 1e-2 * Kc1.norm());  // the contact stiffness did change

    ContactUpdate update(sys);
    KluSolver solver;
    const Eigen::MatrixXd J0 = assemble(u0, true, &J);  // J₀ with the slopes of x₀
    REQUIRE(solver.factor(J));
    update.factorised();
    assemble(u1, true, nullptr);  // the residual at x₁: the slopes of x₁
    const Vector R1 = R;
    Vector y = R1;
    solver.solve(y);
    Vector corrected = y;
    update.correct(solver, corrected);
    const Vector expected = (J0 - Kc0 + Kc1).lu().solve(R1);
    const double err = (corrected - expected).norm() / expected.norm();
    const double stale = (y - expected).norm() / expected.norm();
    INFO("corrected " << err << ", J₀ alone " << stale);
    CHECK(err < 1e-10);
    CHECK(stale > 1e-4);  // J₀ alone is measurably wrong: the check can fail
    // Constrained dofs stay zero.
    for (int i = 0; i < nd; ++i)
        if (sys.constrained()[i]) CHECK(corrected[i] == 0);
    // A second correction at the same state reuses the columns and gives the same answer.
    Vector again = y;
    update.correct(solver, again);
    CHECK(again == corrected);
    // Back at x₀ the correction is the identity.
    assemble(u0, true, nullptr);
    Vector at0 = R;
    solver.solve(at0);
    Vector at0c = at0;
    update.correct(solver, at0c);
    CHECK(at0c == at0);
}

}  // namespace

TEST_CASE("the Woodbury contact correction solves with the current contact stiffness (2D)", "[kernel][contact]") {
    System sys(testing::structured_rectangle(1.0, 0.5, 6, 3, 0.0, 0.2));
    add_solid(sys);
    sys.constrain(sys.mesh().nodes_of("bottom", 1), {true, true});
    ContactTerm c;
    c.name = "top";
    c.facets = sys.facet_group("top");
    c.law = std::make_shared<testing::CubicContact>();
    sys.add_contact(std::move(c));
    sys.finalize();
    check_correction(sys, "top", 2, 0.5, 7);
}

TEST_CASE("the Woodbury contact correction solves with the current contact stiffness (3D, tilted plane)",
          "[kernel][contact][kernel3d]") {
    System sys(testing::structured_box(1.0, 0.5, 0.5, 3, 2, 2, 0.2, 4));
    add_solid(sys);
    sys.constrain(sys.mesh().nodes_of("y0", 2), {true, true, true});
    ContactTerm c;
    c.name = "y1";
    c.facets = sys.facet_group("y1");
    c.law = std::make_shared<testing::CubicContact>();
    c.normal = Vec3(0.3, 0.9, -0.2).normalized();
    sys.add_contact(std::move(c));
    sys.finalize();
    // The plane through the undeformed face's mean position along the tilted normal.
    double plane = 0;
    const auto top = sys.mesh().nodes_of("y1", 2);
    for (int n : top) plane += sys.mesh().nodes[n].dot(sys.contacts()[0].normal) / top.size();
    check_correction(sys, "y1", 3, plane, 11);
}
