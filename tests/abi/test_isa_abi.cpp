// The SDK's types do not depend on the instruction set: a surface law built with -mavx2 -mfma
// (Eigen then uses 32-byte packets and would over-align 16- and 32-byte fixed-size types that
// are not Eigen::DontAlign) is loaded by this kernel, built without, and called through the
// plugin interface with FacetVector / FacetMatrix; it must give the numbers of the same law
// built here (up to the FMA contractions of the AVX2 build).
#include <catch2/catch.hpp>

#include <vfsim/surface_law.hpp>

#include "../../materials/epithelium_membrane/epithelium_membrane.hpp"
#include "plugins/loader.hpp"

using namespace vfsim;

static_assert(alignof(Vec2) == alignof(double) && alignof(Mat2) == alignof(double), "Vec2, Mat2 unaligned");
static_assert(alignof(FacetVector) == alignof(double) && alignof(FacetMatrix) == alignof(double),
              "facet storage unaligned");

TEST_CASE("a surface law built with -mavx2 runs in a kernel built without", "[abi][isa]") {
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
        WARN("skipped: this CPU has no AVX2/FMA");
        return;
    }
    PluginManager pm;
    pm.load_library(VFSIM_AVX2_PLUGIN);
    ParamValues v;
    v.set("E", 50e3);
    v.set("nu", 0.4);
    v.set("thickness", 50e-6);
    const auto avx2 = pm.registry().create<SurfaceLaw>("epithelium_membrane", v);
    const laws::EpitheliumMembrane here(50e3, 0.4, 50e-6);

    Facet f;
    f.dim = 2;
    f.X[0] = Vec3(1.2e-3, 4.1e-3, 0.0);
    f.X[1] = Vec3(1.4e-3, 4.0e-3, 0.0);
    f.normal = Vec3(-0.4472135954999579, -0.8944271909999159, 0.0);
    FacetVector u = FacetVector::Zero();
    u.head<4>() << 1e-6, -2e-6, 3e-6, 0.5e-6;
    FacetVector r1 = FacetVector::Constant(NAN), r2 = FacetVector::Constant(NAN);
    FacetMatrix K1 = FacetMatrix::Constant(NAN), K2 = FacetMatrix::Constant(NAN);
    REQUIRE(avx2->facet_force(f, u, r1, &K1) == Status::ok);
    REQUIRE(here.facet_force(f, u, r2, &K2) == Status::ok);
    CHECK(avx2->handles_dimension(2));
    CHECK(avx2->handles_dimension(3));  // the membrane triangle of a 3D model (issue 12)
    const double rs = r2.head<4>().cwiseAbs().maxCoeff(), ks = K2.topLeftCorner<4, 4>().cwiseAbs().maxCoeff();
    CHECK(rs > 0);
    CHECK((r1.head<4>() - r2.head<4>()).cwiseAbs().maxCoeff() <= 1e-14 * rs);
    CHECK((K1.topLeftCorner<4, 4>() - K2.topLeftCorner<4, 4>()).cwiseAbs().maxCoeff() <= 1e-14 * ks);
}
