#pragma once
// A surface law for 2D and 3D facets, for the conformance suite's 3D checks (no shipped law
// handles 3D facets yet): linear bars of axial stiffness k/ℓ (k in N/m in 3D, N/m² in 2D) along
// the facet's edges, one in 2D (a→b), three in 3D (a→b, b→c, c→a),
//   r_a −= N t,  r_b += N t,  N = (k/ℓ) t·(u_b − u_a),  K = (k/ℓ) [[t⊗t, −t⊗t], [−t⊗t, t⊗t]].
// `flip_3d_tangent` returns −K on 3D facets (a deliberately broken variant).
#include <cmath>

#include <vfsim/plugin.hpp>

namespace edge_bars {

class EdgeBars final : public vfsim::SurfaceLaw {
public:
    EdgeBars(double k, bool flip_3d_tangent) : k_(k), flip_(flip_3d_tangent) {}
    vfsim::Status facet_force(const vfsim::Facet& f, const vfsim::FacetVector& u, vfsim::FacetVector& r,
                              vfsim::FacetMatrix* K) const noexcept override {
        const int d = f.dim, n = f.size();
        if (d != 2 && d != 3) return vfsim::Status::failed;
        if (!u.head(n).allFinite()) return vfsim::Status::inadmissible;
        r.head(n).setZero();
        if (K) K->topLeftCorner(n, n).setZero();
        const int edges = d == 2 ? 1 : 3;
        for (int e = 0; e < edges; ++e) {
            const int a = e, b = (e + 1) % d;
            const vfsim::Vec3 edge = f.X[b] - f.X[a];
            const double len = edge.norm();
            if (!(len > 0)) return vfsim::Status::failed;
            const vfsim::Vec3 t = edge / len;
            const double s = k_ / len;
            const double N = s * t.head(d).dot(u.segment(d * b, d) - u.segment(d * a, d));
            r.segment(d * a, d) -= N * t.head(d);
            r.segment(d * b, d) += N * t.head(d);
            if (K) {
                const double sign = flip_ && d == 3 ? -1.0 : 1.0;
                const Eigen::MatrixXd tt = sign * s * t.head(d) * t.head(d).transpose();
                K->block(d * a, d * a, d, d) += tt, K->block(d * b, d * b, d, d) += tt;
                K->block(d * a, d * b, d, d) -= tt, K->block(d * b, d * a, d, d) -= tt;
            }
        }
        return vfsim::Status::ok;
    }

private:
    double k_;
    bool flip_;
};

inline void add(vfsim::Registry& r, const char* name, const char* doc, bool flip) {
    vfsim::ParamList p;
    p.real("k", "N/m", "bar stiffness times length").positive();
    r.add<vfsim::SurfaceLaw>(
        name, doc, p, [flip](const vfsim::ParamValues& v) { return std::make_unique<EdgeBars>(v.real("k"), flip); },
        {{"k", 3.0}});
}

}  // namespace edge_bars
