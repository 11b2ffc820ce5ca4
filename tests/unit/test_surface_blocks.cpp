// Surface laws in blocks (vfsim::SurfaceBlock, ABI 2.5) through System::assemble: the assembly
// of the epithelium membrane's block against the same law seen without its block interface
// (one facet_force() per facet), bit for bit in residual and tangent, in 2D and 3D; and a
// refused facet named as before (the block call falls back to the per-facet calls).
#include <catch2/catch.hpp>

#include <limits>
#include <memory>
#include <random>

#include "../../materials/epithelium_membrane/epithelium_membrane.hpp"
#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../support/structured_mesh.hpp"
#include "../support/tet_mesh.hpp"
#include "fem/system.hpp"

using namespace vfsim;

namespace {

/// The membrane without its block interface: what a law of ABI 2.4 looks like to the kernel.
class PerFacet final : public SurfaceLaw {
public:
    explicit PerFacet(std::shared_ptr<const laws::EpitheliumMembrane> m) : m_(std::move(m)) {}
    Status facet_force(const Facet& f, const FacetVector& u, FacetVector& r, FacetMatrix* K) const noexcept override {
        return m_->facet_force(f, u, r, K);
    }

private:
    std::shared_ptr<const laws::EpitheliumMembrane> m_;
};

/// A material that is no material (S = 0 for any F, NaN included): so a NaN displacement reaches
/// the membrane, not a cell law first.
class Inert final : public Material {
public:
    Status stress(const StressPoint&, Mat3& S, Tensor4* C) const noexcept override {
        S.setZero();
        if (C) C->setZero();
        return Status::ok;
    }
    double reference_density() const override { return 1000.0; }
};

std::unique_ptr<System> membrane_system(Mesh mesh, const char* group, std::shared_ptr<const SurfaceLaw> law,
                                        bool cells = true) {
    auto sys = std::make_unique<System>(std::move(mesh));
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    if (cells)
        r.material = std::make_shared<laws::LinearElastic>(1e3, 0.4, 1000.0);
    else
        r.material = std::make_shared<Inert>();
    r.density = 1000.0;
    sys->add_region(std::move(r));
    SurfaceTerm s;
    s.name = group;
    s.facets = sys->facet_group(group);
    s.law = std::move(law);
    s.law_type = "epithelium_membrane";
    sys->add_surface(std::move(s));
    sys->finalize();
    return sys;
}

void same_assembly(const Mesh& mesh, const char* group) {
    auto membrane = std::make_shared<laws::EpitheliumMembrane>(50e3, 0.4, 50e-6);
    auto with_block = membrane_system(mesh, group, membrane);
    auto per_facet = membrane_system(mesh, group, std::make_shared<PerFacet>(membrane));
    REQUIRE(with_block->surfaces()[0].block != nullptr);
    REQUIRE(per_facet->surfaces()[0].block == nullptr);
    std::mt19937 g(5);
    std::uniform_real_distribution<double> d(-1, 1);
    const int n = with_block->num_dofs();
    Vector u(n);
    for (int i = 0; i < n; ++i) u[i] = 1e-5 * d(g);
    AssemblyRequest q;
    q.u = &u;
    Vector Ra, Rb;
    SparseMatrix Ja = with_block->pattern(), Jb = per_facet->pattern();
    REQUIRE(with_block->assemble(q, Ra, &Ja).ok());
    REQUIRE(per_facet->assemble(q, Rb, &Jb).ok());
    int differ = 0;
    for (int i = 0; i < n; ++i) differ += Ra[i] != Rb[i];
    for (int k = 0; k < Ja.nonZeros(); ++k) differ += Ja.valuePtr()[k] != Jb.valuePtr()[k];
    CHECK(differ == 0);
    REQUIRE(with_block->assemble(q, Ra, nullptr).ok());  // the residual alone, as a reused Jacobian's iterations
    for (int i = 0; i < n; ++i) differ += Ra[i] != Rb[i];
    CHECK(differ == 0);
    CHECK(Ra.lpNorm<Eigen::Infinity>() > 0);  // the membrane loads the state at all

    // A NaN on a node of the group's fourth facet, in systems whose cells are inert (a cell law would
    // refuse the NaN first): the block refuses, the per-facet calls name the facet.
    auto block_only = membrane_system(mesh, group, membrane, false);
    auto facet_only = membrane_system(mesh, group, std::make_shared<PerFacet>(membrane), false);
    const int node = block_only->facets()[block_only->surfaces()[0].facets[3]].b;
    u[block_only->dofs().dof(node, 0)] = std::numeric_limits<double>::quiet_NaN();
    int bad = -1;  // the first facet of the group, in its order, that holds the node
    for (int f : block_only->surfaces()[0].facets) {
        const auto nodes = block_only->facets()[f].nodes();
        for (int a = 0; a < block_only->dim() && bad < 0; ++a)
            if (nodes[a] == node) bad = f;
    }
    const AssemblyStatus sa = block_only->assemble(q, Ra, nullptr), sb = facet_only->assemble(q, Rb, nullptr);
    CHECK(sa.status == Status::inadmissible);
    CHECK(sa.where == sb.where);
    CHECK(sa.where == "facet " + std::to_string(bad + 1) + " (surface " + group +
                          ", law epithelium_membrane): " + to_string(Status::inadmissible));
}

}  // namespace

TEST_CASE("surface block: the membrane's block assembles what its per-facet calls do, 2D", "[surface_block]") {
    same_assembly(testing::structured_rectangle(1e-2, 5e-3, 6, 3, 0.0, 0.2), "top");
}

TEST_CASE("surface block: the membrane's block assembles what its per-facet calls do, 3D", "[surface_block]") {
    same_assembly(testing::structured_box(1e-2, 5e-3, 4e-3, 3, 2, 2, 0.2), "y1");
}
