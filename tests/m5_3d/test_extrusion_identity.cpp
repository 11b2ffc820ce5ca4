// Check C3 of physics-spec-3d-growth.md: the extrusion identity, term by term, no solve.
//
// Our 2D M5 mesh (inputs/m5/m5_ga3_cl1.00.msh) extruded in NZ equal layers of thickness h,
// every prism split into 3 tetrahedra the same way in every layer (by the order of the
// section's node numbers, as gmsh does). Any 2D state (u, u̇, ü, nodal pressure) copied onto
// every plane with u_z = 0 gives, on every node of an interior plane, a 3D residual equal to
// h times the 2D plane-strain residual in x and y and zero in z, to round-off: the node's hat
// functions of the two layers sum to its 2D hat function, the z stresses cancel. Each term is
// checked alone (inertia, power-law swelling SVK, Kelvin–Voigt, membrane, follower pressure,
// contact), then all together. End-plane nodes do not satisfy it (one layer touches them).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "../../contacts/cubic_penalty/cubic_penalty.hpp"
#include "../../materials/epithelium_membrane/epithelium_membrane.hpp"
#include "../../materials/kelvin_voigt/kelvin_voigt.hpp"
#include "../../materials/swelling_svk/swelling_svk.hpp"
#include "fem/system.hpp"
#include "mesh/gmsh_reader.hpp"
#include "solve/klu_solver.hpp"
#include "solve/newton.hpp"

using namespace vfsim;

namespace {

constexpr int NZ = 4;
constexpr double h = 1e-3;  // m

/// The 2D mesh extruded in NZ layers: node n of the section becomes n + j·N on plane j.
Mesh extrude(const Mesh& flat) {
    Mesh m;
    m.source = "<extruded " + flat.source + ">";
    m.dim = 3;
    const int N = static_cast<int>(flat.nodes.size());
    for (int j = 0; j <= NZ; ++j)
        for (const Vec3& x : flat.nodes) m.nodes.emplace_back(x.x(), x.y(), j * h);
    for (int j = 0; j < NZ; ++j) {
        const int o = j * N;
        for (size_t c = 0; c < flat.cells.size(); ++c) {
            std::array<int, 3> v{flat.cells[c][0], flat.cells[c][1], flat.cells[c][2]};
            std::sort(v.begin(), v.end());
            const int b0 = v[0] + o, b1 = v[1] + o, b2 = v[2] + o, t0 = b0 + N, t1 = b1 + N, t2 = b2 + N;
            for (std::array<int, 4> t : {std::array<int, 4>{b0, b1, b2, t0}, std::array<int, 4>{b1, b2, t0, t1},
                                         std::array<int, 4>{b2, t0, t1, t2}}) {
                const Vec3 e1 = m.nodes[t[1]] - m.nodes[t[0]], e2 = m.nodes[t[2]] - m.nodes[t[0]],
                           e3 = m.nodes[t[3]] - m.nodes[t[0]];
                if (e1.dot(e2.cross(e3)) < 0) std::swap(t[1], t[2]);
                m.cells.push_back(t);
                m.cell_tag.push_back(flat.cell_tag[c]);
            }
        }
        // The side face over line (p, q), p < q, cut by the diagonal the tetrahedra use.
        for (size_t f = 0; f < flat.facets.size(); ++f) {
            const int p = std::min(flat.facets[f][0], flat.facets[f][1]) + o,
                      q = std::max(flat.facets[f][0], flat.facets[f][1]) + o;
            m.facets.push_back({p, q, p + N}), m.facet_tag.push_back(flat.facet_tag[f]);
            m.facets.push_back({q, p + N, q + N}), m.facet_tag.push_back(flat.facet_tag[f]);
        }
    }
    for (const PhysicalGroup& g : flat.groups)
        if (g.dim > 0) m.groups.push_back({g.name, g.dim + 1, g.tag});
    m.orient_cells();
    return m;
}

enum class Term { inertia, elastic, viscous, membrane, pressure, contact, all };

/// The M5 model restricted to one term (or all of them) on `mesh`.
std::unique_ptr<System> build(const Mesh& mesh, Term term, const std::vector<double>& p_node, double y_c,
                              const std::function<void(System&)>& constrain = {}) {
    auto sys = std::make_unique<System>(mesh);
    const bool all = term == Term::all;
    for (const std::string region : {"cover", "body"}) {
        laws::SwellingSVKParameters p;
        p.E = region == "cover" ? 2.5e3 : 5e3;
        p.nu = 0.45;
        p.v = region == "cover" ? 1.3 : 1.0;
        p.m_slope = region == "cover" ? -0.8 : 0.0;
        p.stiffness_law = laws::StiffnessLaw::power;
        Region r;
        r.name = region;
        r.cells = sys->mesh().cells_of(region);
        // A region needs its elastic law, so every run has it; the elastic run's residual is
        // subtracted from the single-term runs to isolate their term.
        r.material = std::make_shared<laws::SwellingSVK>(p);
        r.density = (term == Term::inertia || all) ? 1000.0 + (p.v - 1) * 1000.0 : 0.0;
        if (term == Term::viscous || all) r.viscosity = std::make_shared<laws::KelvinVoigt>(0.5);
        sys->add_region(std::move(r));
    }
    if (term == Term::membrane || all) {
        SurfaceTerm s;
        s.name = "pressure";
        s.facets = sys->facet_group("pressure");
        s.law = std::make_shared<laws::EpitheliumMembrane>(50e3, 0.4, 50e-6);
        sys->add_surface(std::move(s));
    }
    if (term == Term::pressure || all) {
        PressureTerm pt;
        pt.name = "pressure";
        pt.facets = sys->facet_group("pressure");
        pt.nodal_pressure = p_node;
        sys->add_pressure(std::move(pt));
    }
    if (term == Term::contact || all) {
        ContactTerm c;
        c.name = "contact";
        c.facets = sys->facet_group("pressure");
        c.nodes = sys->mesh().nodes_of("pressure", sys->dim() - 1);
        c.law = std::make_shared<laws::CubicPenalty>(1e20);
        c.nodal_pressure.assign(sys->mesh().nodes.size(), 0.0);
        c.nodal_dp.assign(sys->mesh().nodes.size(), 0.0);
        sys->add_contact(std::move(c));
        sys->contacts().back().plane = y_c;
    }
    if (constrain) constrain(*sys);
    sys->finalize();
    return sys;
}

}  // namespace

TEST_CASE("C3: the extruded M5 residual is h times the 2D residual on interior planes, term by term",
          "[m5_3d][extrusion]") {
    const Mesh flat = read_gmsh(VFSIM_SOURCE_DIR "/inputs/m5/m5_ga3_cl1.00.msh");
    const Mesh solid = extrude(flat);
    const int N = static_cast<int>(flat.nodes.size());

    // A 2D state: smooth in space plus noise, O(10 µm) displacements.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    Vector u2(2 * N), v2(2 * N), a2(2 * N);
    std::vector<double> p2(N, 0.0);
    for (int n = 0; n < N; ++n) {
        const Vec3& X = flat.nodes[n];
        u2[2 * n] = 2e-5 * std::sin(700 * X.x()) + 3e-6 * d(rng);
        u2[2 * n + 1] = 1.5e-5 * std::cos(500 * X.y()) * X.y() / 5e-3 + 3e-6 * d(rng);
        v2[2 * n] = 0.02 * d(rng), v2[2 * n + 1] = 0.03 * d(rng);
        a2[2 * n] = 50 * d(rng), a2[2 * n + 1] = 80 * d(rng);
    }
    for (int n : flat.nodes_of("pressure", 1)) p2[n] = 400 * d(rng);
    // Contact plane just below the highest current surface node: a few nodes penetrate.
    double y_top = -1;
    for (int n : flat.nodes_of("pressure", 1)) y_top = std::max(y_top, flat.nodes[n].y() + u2[2 * n + 1]);
    const double y_c = y_top - 2e-6;

    Vector u3 = Vector::Zero(3 * N * (NZ + 1)), v3 = u3, a3 = u3;
    std::vector<double> p3(N * (NZ + 1));
    for (int j = 0; j <= NZ; ++j)
        for (int n = 0; n < N; ++n) {
            for (int i = 0; i < 2; ++i) {
                u3[3 * (n + j * N) + i] = u2[2 * n + i];
                v3[3 * (n + j * N) + i] = v2[2 * n + i];
                a3[3 * (n + j * N) + i] = a2[2 * n + i];
            }
            p3[n + j * N] = p2[n];
        }

    const double c_v = 2 / 5e-5, c_a = 4 / (5e-5 * 5e-5);
    const std::pair<Term, const char*> terms[] = {{Term::elastic, "elastic"},
                                                  {Term::inertia, "inertia"},
                                                  {Term::viscous, "viscous"},
                                                  {Term::membrane, "membrane"},
                                                  {Term::pressure, "pressure"},
                                                  {Term::contact, "contact"},
                                                  {Term::all, "all"}};
    Vector elastic2, elastic3;  // the elastic part, subtracted from the other single-term runs
    for (const auto& [term, name] : terms) {
        auto s2 = build(flat, term, p2, y_c);
        auto s3 = build(solid, term, p3, y_c);
        Vector R2 = Vector::Zero(s2->num_dofs()), R3 = Vector::Zero(s3->num_dofs());
        AssemblyRequest q2{&u2, &v2, &a2, c_v, c_a}, q3{&u3, &v3, &a3, c_v, c_a};
        REQUIRE(s2->assemble(q2, R2, nullptr).ok());
        REQUIRE(s3->assemble(q3, R3, nullptr).ok());
        // Round-off is relative to the largest assembled entry (the elastic part included).
        const double scale = h * R2.cwiseAbs().maxCoeff();
        if (term == Term::elastic) elastic2 = R2, elastic3 = R3;
        if (term != Term::elastic && term != Term::all) R2 -= elastic2, R3 -= elastic3;
        const double term_size = h * R2.cwiseAbs().maxCoeff();
        CHECK(term_size > 1e-6 * scale);  // the term is present, not lost in the elastic part
        REQUIRE(scale > 0);
        double worst_xy = 0, worst_z = 0, end_mismatch = 0;
        for (int j = 0; j <= NZ; ++j)
            for (int n = 0; n < N; ++n) {
                const int k = n + j * N;
                for (int i = 0; i < 2; ++i) {
                    const double e = std::abs(R3[3 * k + i] - h * R2[2 * n + i]);
                    if (j == 0 || j == NZ)
                        end_mismatch = std::max(end_mismatch, std::abs(R3[3 * k + i] - 0.5 * h * R2[2 * n + i]));
                    else
                        worst_xy = std::max(worst_xy, e);
                }
                if (j > 0 && j < NZ) worst_z = std::max(worst_z, std::abs(R3[3 * k + 2]));
            }
        INFO(name << ": scale h·max|R2| = " << scale << ", term alone " << term_size << ", interior xy mismatch "
                  << worst_xy << ", z " << worst_z << ", end planes vs h/2·R2 " << end_mismatch);
        CHECK(worst_xy <= 1e-12 * scale);
        CHECK(worst_z <= 1e-12 * scale);
        // The end planes are no identity (one layer): the check above is not vacuous.
        if (term == Term::elastic || term == Term::all) CHECK(end_mismatch > 1e-6 * scale);
    }
}

TEST_CASE("C4: with end planes prescribed from a 2D solution, the static swollen 3D state is the extruded 2D one",
          "[m5_3d][extrusion]") {
    // The 2D static swollen state (power law, membrane, y = 0 clamped) at each load level; the
    // 3D model with y = 0 clamped, u_z = 0 nowhere imposed inside, and the two end planes
    // fixed at the extruded 2D displacement of that level (u_z = 0). A constrained unknown
    // keeps its initial value in Newton (its residual row is zeroed, its J row the identity),
    // which prescribes the end planes. The 3D Newton starts from u = 0 inside.
    const Mesh flat = read_gmsh(VFSIM_SOURCE_DIR "/inputs/m5/m5_ga3_cl1.00.msh");
    const Mesh solid = extrude(flat);
    const int N = static_cast<int>(flat.nodes.size());
    std::vector<int> ends;
    for (int n = 0; n < N; ++n) ends.push_back(n), ends.push_back(n + NZ * N);
    auto s2 = build(flat, Term::membrane, {}, 0.0, [&](System& s) {
        s.constrain(flat.nodes_of("fixed", 1), {true, true, false});
    });
    auto s3 = build(solid, Term::membrane, {}, 0.0, [&](System& s) {
        s.constrain(solid.nodes_of("fixed", 2), {true, true, true});
        s.constrain(ends, {true, true, true});
    });

    NewtonSettings ns;
    ns.abs_tol = 1e-16;  // N/m resp. N: far below the 1e-11 of the decks
    ns.rel_tol = 1e-12;
    ns.max_iterations = 30;
    Vector u2 = Vector::Zero(s2->num_dofs()), u3 = Vector::Zero(s3->num_dofs());
    SparseMatrix J2 = s2->pattern(), J3 = s3->pattern();
    KluSolver k2, k3;
    const int levels = 30;
    for (int k = 1; k <= levels; ++k) {
        AssemblyRequest q;
        q.load = static_cast<double>(k) / levels;
        q.with_pressure = q.with_contact = false;
        auto solve = [&](System& sys, Vector& u, SparseMatrix& J, KluSolver& ks) {
            return newton_solve(
                [&](const Vector& x, Vector& R, SparseMatrix* Jp) {
                    q.u = &x;
                    const AssemblyStatus st = sys.assemble(q, R, Jp);
                    return st.ok() ? std::string() : st.where;
                },
                u, J, ks, ns);
        };
        REQUIRE(solve(*s2, u2, J2, k2).converged);
        for (int n = 0; n < N; ++n)
            for (int j : {0, NZ})
                for (int i = 0; i < 2; ++i) u3[3 * (n + j * N) + i] = u2[2 * n + i];
        REQUIRE(solve(*s3, u3, J3, k3).converged);
    }
    double worst = 0, worst_z = 0, size = 0;
    for (int j = 0; j <= NZ; ++j)
        for (int n = 0; n < N; ++n) {
            for (int i = 0; i < 2; ++i) worst = std::max(worst, std::abs(u3[3 * (n + j * N) + i] - u2[2 * n + i]));
            worst_z = std::max(worst_z, std::abs(u3[3 * (n + j * N) + 2]));
            size = std::max(size, std::abs(u2[2 * n + 1]));
        }
    INFO("max |u3 - u2| = " << worst << " m, max |u3_z| = " << worst_z << " m, max |u2_y| = " << size << " m");
    REQUIRE(size > 1e-5);  // the swelling moved the surface by tens of µm
    CHECK(worst <= 1e-10 * size);
    CHECK(worst_z <= 1e-10 * size);
}
