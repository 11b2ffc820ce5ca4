// The 3D kernel (P1 tetrahedra) against analytic answers: a constant-strain patch test on a
// distorted mesh, pure bending of a block converging to the Saint-Venant solution at O(h²),
// a one-layer extruded slab with u_z = 0 reproducing the 2D plane-strain answer, and energy
// conservation of the average-acceleration Newmark rule.
#include <catch2/catch.hpp>
#include <cmath>

#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../support/structured_mesh.hpp"
#include "../support/tet_mesh.hpp"
#include "drivers/newmark.hpp"
#include "drivers/static_solve.hpp"
#include "fem/system.hpp"

using namespace vfsim;

namespace {

std::unique_ptr<System> make_system(Mesh mesh, double E, double nu, double rho = 1000.0) {
    auto sys = std::make_unique<System>(std::move(mesh));
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = std::make_shared<laws::LinearElastic>(E, nu, rho);
    r.density = rho;
    sys->add_region(std::move(r));
    return sys;
}

/// Dead traction on facet group `face`, given per node by traction(X) (Pa).
template <class Fn>
void load_face(System& sys, const std::string& face, Fn traction) {
    TractionTerm t;
    t.name = face;
    t.facets = sys.facet_group(face);
    t.nodal_traction.assign(sys.mesh().nodes.size(), Vec3::Zero());
    for (int n : sys.mesh().nodes_of(face, sys.dim() - 1)) t.nodal_traction[n] = traction(sys.mesh().nodes[n]);
    sys.add_traction(std::move(t));
}

/// Newton with a relative criterion only (see the bending tests: strains ~1e-6).
NewtonSettings relative_newton() {
    NewtonSettings ns;
    ns.abs_tol = 1e-30;
    ns.rel_tol = 1e-8;
    return ns;
}

/// Saint Venant–Kirchhoff strain energy density ψ = λ/2 (tr E)² + μ E:E (Pa) of LinearElastic.
double svk_energy(const Mat3& F, double E, double nu) {
    const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    const Mat3 G = 0.5 * (F.transpose() * F - Mat3::Identity());
    return 0.5 * lambda * G.trace() * G.trace() + mu * (G.array() * G.array()).sum();
}

}  // namespace

TEST_CASE("3D constant-strain patch test on a distorted tetrahedron mesh is exact to round-off", "[kernel3d][patch]") {
    // Every boundary node gets u = H X for a constant, non-symmetric H (a few % strain: finite
    // deformation); the homogeneous deformation F = I + H has constant P, so it is the exact
    // solution for any hyperelastic law and P1 represents it: the interior nodes must land on it.
    const double E = 1e4, nu = 0.3;
    auto sys = make_system(testing::structured_box(1.0, 1.0, 1.0, 4, 4, 4, 0.3), E, nu);
    const Mesh& m = sys->mesh();
    std::vector<int> boundary;
    for (const char* face : {"x0", "x1", "y0", "y1", "z0", "z1"}) {
        const auto nodes = m.nodes_of(face, 2);
        boundary.insert(boundary.end(), nodes.begin(), nodes.end());
    }
    sys->constrain(boundary, {true, true, true});
    sys->finalize();
    Mat3 H;
    H << 0.04, 0.01, -0.02, 0.015, -0.03, 0.005, 0.02, -0.01, 0.025;
    Vector u = Vector::Zero(sys->num_dofs());
    for (int n : boundary)
        for (int i = 0; i < 3; ++i) u[sys->dofs().dof(n, i)] = H.row(i).dot(m.nodes[n]);

    SparseMatrix J = sys->pattern();
    KluSolver solver;
    NewtonSettings ns;
    ns.abs_tol = 1e-10;
    AssemblyRequest q;
    const NewtonRecord rec = newton_solve(
        [&](const Vector& x, Vector& R, SparseMatrix* Jp) {
            q.u = &x;
            AssemblyStatus st = sys->assemble(q, R, Jp);
            return st.ok() ? std::string() : st.where;
        },
        u, J, solver, ns);
    REQUIRE(rec.converged);

    double worst_node = 0;
    for (int n = 0; n < static_cast<int>(m.nodes.size()); ++n)
        worst_node = std::max(worst_node, (sys->dofs().node_vector(u, n) - H * m.nodes[n]).norm());
    const Mat3 F0 = Mat3::Identity() + H;
    laws::LinearElastic law(E, nu, 1000.0);
    Mat3 S0;
    REQUIRE(law.stress({F0, 1.0}, S0, nullptr) == Status::ok);
    const Mat3 P0 = F0 * S0;
    double worst_F = 0, worst_P = 0;
    for (int c = 0; c < m.num_cells(); ++c) {
        const Mat3 F = sys->deformation_gradient(c, u);
        Mat3 S;
        REQUIRE(law.stress({F, 1.0}, S, nullptr) == Status::ok);
        worst_F = std::max(worst_F, (F - F0).cwiseAbs().maxCoeff());
        worst_P = std::max(worst_P, (F * S - P0).cwiseAbs().maxCoeff() / P0.cwiseAbs().maxCoeff());
    }
    INFO("max |u - H X| = " << worst_node << " m, max |F - F0| = " << worst_F << ", max |P - P0| / |P0| = " << worst_P);
    CHECK(worst_node < 1e-13);
    CHECK(worst_F < 1e-12);
    CHECK(worst_P < 1e-10);
}

TEST_CASE("pure bending of a 3D block converges to the Saint-Venant solution at O(h^2)", "[kernel3d][bending]") {
    // Block [0, L] × [−H/2, H/2] × [−W/2, W/2], moment M about z through the dead traction
    // t_x = −M y / I on x = L (I = W H³/12). The linear-elasticity solution is
    //   u_x = −κ x y,  u_y = κ/2 (x² + ν (y² − z²)),  u_z = κ ν y z,  κ = M/(E I),
    // so with u_x = 0 on x = 0, u_y = u_z = 0 at the origin and u_z = 0 at (0, H/2, 0) (all
    // true of it) the deflection of the axis at x = L is κ L²/2. Strains ~1e-6: geometric
    // nonlinearity is far below the discretisation error.
    const double L = 1.0, H = 1.0, W = 1.0, E = 1e5, nu = 0.3, M = 1e-2;
    const double I = W * H * H * H / 12.0, kappa = M / (E * I);
    const double exact = kappa * L * L / 2;
    std::vector<double> err;
    const std::vector<int> cubes = {4, 6, 8, 12};  // across the section (even: the axis is a mesh line)
    for (const int n : cubes) {
        auto sys = make_system(testing::structured_box(L, H, W, n, n, n, 0.0, 1, 0.0, -H / 2, -W / 2), E, nu);
        sys->constrain(sys->mesh().nodes_of("x0", 2), {true, false, false});
        sys->constrain(sys->mesh().nodes_of("origin", 0), {false, true, true});
        sys->constrain(sys->mesh().nodes_of("lift", 0), {false, false, true});
        load_face(*sys, "x1", [&](const Vec3& X) { return Vec3(-M * X.y() / I, 0.0, 0.0); });
        sys->finalize();
        Vector u;
        SparseMatrix J = sys->pattern();
        KluSolver solver;
        StaticResult res = solve_static(*sys, u, 1, J, solver, relative_newton());
        REQUIRE(res.converged);
        const int tip = sys->mesh().nodes_of("tip", 0).front();
        const double uy = u[sys->dofs().dof(tip, 1)];
        err.push_back(std::abs(uy - exact) / exact);
        INFO("n = " << n << ": u_y(L,0,0) = " << uy << ", exact " << exact << ", rel. error " << err.back());
        CHECK(uy > 0);
        WARN("3D bending, " << n << " cubes across: rel. error of the tip deflection " << err.back());
    }
    // Second order: the error falls by ≈ 4 per halving of h once asymptotic. The coarse pairs
    // are pre-asymptotic (P1 tetrahedra are stiff in bending), so the rate climbs towards 2.
    std::vector<double> rate;
    for (size_t k = 1; k < err.size(); ++k)
        rate.push_back(std::log(err[k - 1] / err[k]) / std::log(static_cast<double>(cubes[k]) / cubes[k - 1]));
    std::string rates;
    for (double r : rate) rates += (rates.empty() ? "" : ", ") + std::to_string(r);
    INFO("observed rates " << rates);
    WARN("3D bending: observed convergence rates " << rates);
    for (size_t k = 1; k < rate.size(); ++k) CHECK(rate[k] > rate[k - 1]);
    CHECK(rate.back() > 1.8);
    CHECK(rate.back() < 2.2);
    CHECK(err.back() < 0.04);
}

TEST_CASE("a one-layer extruded slab with u_z = 0 reproduces the 2D plane-strain answer", "[kernel3d][slab]") {
    // The 2D pure-bending beam of test_kernel_analytic (plane strain, per unit depth) and the
    // same triangles extruded by one layer, each prism split into 3 tetrahedra, u_z = 0 on every
    // node: the 3D model is then plane strain too, with a different (but equally accurate) P1
    // discretisation of the same problem. Their tip deflections must agree to well within the
    // discretisation error, and the agreement must improve with refinement.
    const double L = 4.0, H = 1.0, E = 1e5, nu = 0.3, M = 1e-2;
    const double I = H * H * H / 12.0, Ep = E / (1 - nu * nu);
    const double exact = M * L * L / (2 * Ep * I);
    std::vector<double> diff, err2d;
    for (int level = 0; level < 3; ++level) {
        const int ny = 2 << level, nx = 4 * ny;
        const Mesh flat = testing::structured_rectangle(L, H, nx, ny, -H / 2, 0.15, 3);

        auto s2 = make_system(flat, E, nu);
        s2->constrain(s2->mesh().nodes_of("left", 1), {true, false});
        s2->constrain(s2->mesh().nodes_of("origin", 0), {false, true});
        load_face(*s2, "right", [&](const Vec3& X) { return Vec3(-M * X.y() / I, 0.0, 0.0); });
        s2->finalize();

        auto s3 = make_system(testing::extruded_slab(flat, H / ny), E, nu);
        const int N = static_cast<int>(flat.nodes.size());
        std::vector<int> all(2 * N), origin = s3->mesh().nodes_of("origin", 0);
        for (int n = 0; n < 2 * N; ++n) all[n] = n;
        origin.push_back(origin.front() + N);  // the origin's line through the layer
        s3->constrain(all, {false, false, true});
        s3->constrain(s3->mesh().nodes_of("left", 2), {true, false, false});
        s3->constrain(origin, {false, true, false});
        load_face(*s3, "right", [&](const Vec3& X) { return Vec3(-M * X.y() / I, 0.0, 0.0); });
        s3->finalize();

        Vector u2, u3;
        for (auto* sys : {s2.get(), s3.get()}) {
            SparseMatrix J = sys->pattern();
            KluSolver solver;
            REQUIRE(solve_static(*sys, sys == s2.get() ? u2 : u3, 1, J, solver, relative_newton()).converged);
        }
        const int tip = flat.nodes_of("tip", 0).front();
        const double y2 = u2[s2->dofs().dof(tip, 1)];
        // Both layers of the slab: their mean (the slab's split is not symmetric in z).
        const double y3 = 0.5 * (u3[s3->dofs().dof(tip, 1)] + u3[s3->dofs().dof(tip + N, 1)]);
        diff.push_back(std::abs(y3 - y2) / std::abs(y2));
        err2d.push_back(std::abs(y2 - exact) / exact);
        double z_layers = 0, nodal = 0, scale = 0;
        for (int n = 0; n < N; ++n) {
            const Vec3 a = s3->dofs().node_vector(u3, n), b = s3->dofs().node_vector(u3, n + N);
            z_layers = std::max(z_layers, (a - b).norm());
            nodal = std::max(nodal, (0.5 * (a + b) - s2->dofs().node_vector(u2, n)).norm());
            scale = std::max(scale, s2->dofs().node_vector(u2, n).norm());
        }
        WARN("slab vs 2D, ny = " << ny << ": tip |u3 - u2|/|u2| = " << diff.back()
                                 << ", max nodal |u3 - u2| / max|u2| = " << nodal / scale << ", between the layers "
                                 << z_layers / scale << "; 2D error vs closed form " << err2d.back());
        CHECK(diff.back() < 0.5 * err2d.back());
        CHECK(nodal / scale < err2d.back());
    }
    CHECK(diff[2] < diff[1]);
    CHECK(diff[1] < diff[0]);
}

TEST_CASE("the consistent tetrahedron mass carries the block's mass in every direction", "[kernel3d][mass]") {
    // M_e = ρV/20 (1 + δ_ab) ⊗ I₃: the entries of one component's rows and columns sum to ρ V.
    const double rho = 1200.0;
    auto sys = make_system(testing::structured_box(0.3, 0.2, 0.1, 3, 2, 2, 0.25, 9), 1e4, 0.3, rho);
    sys->finalize();
    double V = 0;
    for (int c = 0; c < sys->mesh().num_cells(); ++c) V += sys->cell_measure(c);
    CHECK(V == Approx(0.3 * 0.2 * 0.1).epsilon(1e-12));
    const DofMap& dofs = sys->dofs();
    for (int i = 0; i < 3; ++i) {
        Vector e = Vector::Zero(sys->num_dofs());
        for (int n = 0; n < dofs.num_nodes(); ++n) e[dofs.dof(n, i)] = 1.0;
        CHECK(e.dot(sys->mass() * e) == Approx(rho * V).epsilon(1e-12));
        Vector other = Vector::Ones(sys->num_dofs()) - e;
        CHECK(std::abs(other.dot(sys->mass() * e)) < 1e-12 * rho * V);  // no coupling across components
    }
}

TEST_CASE("Newmark average acceleration conserves the total energy of a 3D block", "[kernel3d][newmark]") {
    // A block clamped on x = 0, set swinging from u = 0 by an initial velocity (so ü⁰ = 0 is
    // consistent), no viscosity: kinetic ½ u̇ᵀ M u̇ plus strain energy Σ V ψ(F) must stay
    // constant. For a linear system the trapezoidal rule conserves it exactly; the law is
    // Saint Venant–Kirchhoff at strains ~1e-5, so the drift must be tiny.
    const double E = 1e4, nu = 0.3, rho = 1000.0, L = 2.0;
    auto sys = make_system(testing::structured_box(L, 0.5, 0.5, 8, 2, 2, 0.2, 5), E, nu, rho);
    sys->constrain(sys->mesh().nodes_of("x0", 2), {true, true, true});
    sys->finalize();
    const DofMap& dofs = sys->dofs();

    auto energy = [&](const DynamicState& s) {
        double W = 0;
        for (int c = 0; c < sys->mesh().num_cells(); ++c)
            W += sys->cell_measure(c) * svk_energy(sys->deformation_gradient(c, s.u), E, nu);
        return 0.5 * s.v.dot(sys->mass() * s.v) + W;
    };
    DynamicState s;
    s.u.setZero(sys->num_dofs());
    s.a.setZero(sys->num_dofs());
    s.v.setZero(sys->num_dofs());
    for (int n = 0; n < dofs.num_nodes(); ++n) {
        const double xi = sys->mesh().nodes[n].x() / L;
        s.v[dofs.dof(n, 1)] = 1e-4 * xi * xi;  // m/s: bending in y, and a little twist-free z
        s.v[dofs.dof(n, 2)] = 0.3e-4 * xi * xi;
    }
    for (int d = 0; d < sys->num_dofs(); ++d)
        if (sys->constrained()[d]) s.v[d] = 0;
    const double E0 = energy(s);
    REQUIRE(E0 > 0);
    // About 25 steps per period of the first bending mode (≈ 1 Hz for this block), 10 periods.
    const double dt = 0.04;
    Newmark nm(0.5, 0.25);
    SparseMatrix J = sys->pattern();
    KluSolver solver;
    NewtonSettings ns;
    ns.abs_tol = 1e-30;
    ns.rel_tol = 1e-9;
    double drift = 0, u_min = INFINITY, u_max = -INFINITY;
    const int tip = sys->mesh().nodes_of("tip", 0).front();
    AssemblyRequest q;
    DynamicAssemble assemble = [&](const Vector& uu, const Vector& vv, const Vector& aa, double c_v, double c_a,
                                   Vector& R, SparseMatrix* Jp) {
        q.u = &uu, q.v = &vv, q.a = &aa, q.c_v = c_v, q.c_a = c_a;
        AssemblyStatus as = sys->assemble(q, R, Jp);
        return as.ok() ? std::string() : as.where;
    };
    for (int n = 0; n < 250; ++n) {
        const NewtonRecord rec = nm.step(assemble, s, dt, J, solver, ns);
        INFO("step " << n + 1 << ": " << rec.failure << " after " << rec.iterations << " iterations");
        REQUIRE(rec.converged);
        drift = std::max(drift, std::abs(energy(s) - E0) / E0);
        u_min = std::min(u_min, s.u[dofs.dof(tip, 1)]);
        u_max = std::max(u_max, s.u[dofs.dof(tip, 1)]);
    }
    WARN("3D Newmark: 250 steps, tip u_y in [" << u_min << ", " << u_max << "] m, max |E - E0| / E0 = " << drift
                                               << " (E0 = " << E0 << " J)");
    CHECK(u_min < -0.5 * u_max);  // it did swing both ways
    CHECK(drift < 1e-6);
}
