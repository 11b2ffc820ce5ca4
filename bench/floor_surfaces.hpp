#pragma once
// The facet terms of the floor kernel (bench/floor_kernel.cpp), written out for the dimension
// like its cells: the deck's surface laws (the epithelium membrane: linear, so each facet's
// stiffness is the law's tangent at u = 0, asked for once at set-up), the flow's follower
// pressure on the current facets (the nodal pressures the flow put on the system) and the
// cubic-penalty contact against the deck's plane. The same formulas as
// kernel/src/fem/facet_terms.hpp and the contact plugin; floor_kernel.cpp checks the sum against
// vfsim's assembly of the whole system to round-off. Units: m, Pa, N/m (2D) or N (3D).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <vfsim/error.hpp>

#include "fem/system.hpp"
#include "input/deck.hpp"

namespace floor_bench {

using vfsim::Vec3;
using vfsim::Vector;

/// The tables of a deck key given as [key] or [[key]].
inline std::vector<const toml::table*> deck_tables(const vfsim::Deck& deck, const char* key) {
    std::vector<const toml::table*> out;
    const toml::node_view<const toml::node> v = deck.root()[key];
    if (const toml::table* t = v.as_table()) out.push_back(t);
    if (const toml::array* a = v.as_array())
        for (const toml::node& n : *a)
            if (const toml::table* t = n.as_table()) out.push_back(t);
    return out;
}

template <int Dim>
struct FloorSurfaces {
    static constexpr int fd = Dim * Dim;  ///< unknowns of a facet (Dim nodes of Dim components)
    using VecD = Eigen::Matrix<double, Dim, 1>;
    using FacetMatrix = Eigen::Matrix<double, fd, fd>;
    struct FacetMap {
        std::array<int, Dim> node;
        std::array<int, fd> dof, rdof;  ///< gather / scatter (constrained → n)
        std::array<int, fd * fd> nz;    ///< values of J (constrained rows → nnz)
        double measure = 0;             ///< reference length or area
    };
    const vfsim::Mesh* mesh = nullptr;
    std::vector<FacetMap> membrane;
    std::vector<FacetMatrix> membrane_K;  ///< constant: the law's tangent at u = 0 (a linear law)
    std::vector<FacetMap> pressure;
    const std::vector<double>* nodal_pressure = nullptr;  ///< Pa per mesh node (the flow's)
    std::vector<FacetMap> contact;
    std::vector<int> contact_node;
    std::vector<std::array<int, Dim>> contact_dof;
    VecD normal = VecD::Zero();
    double plane = INFINITY, k = 0;       ///< m; Pa/m³
    mutable std::vector<double> pc, dpc;  ///< per mesh node: p_c (Pa), dp_c/dδ (Pa/m)

    /// index(row, col): position of J's value (row, col) in the pattern.
    template <class Index>
    void build(const vfsim::System& sys, const vfsim::Deck& deck, int n, int nnz, const Index& index) {
        mesh = &sys.mesh();
        const auto& fixed = sys.constrained();
        auto facet_map = [&](int fi) {
            const vfsim::OrientedFacet& of = sys.facets()[fi];
            FacetMap m;
            const auto nodes = of.nodes();
            for (int a = 0; a < Dim; ++a) {
                m.node[a] = nodes[a];
                for (int i = 0; i < Dim; ++i) m.dof[Dim * a + i] = sys.dofs().dof(nodes[a], i);
            }
            for (int p = 0; p < fd; ++p) m.rdof[p] = fixed[m.dof[p]] ? n : m.dof[p];
            for (int p = 0; p < fd; ++p)
                for (int q = 0; q < fd; ++q) m.nz[fd * p + q] = fixed[m.dof[p]] ? nnz : index(m.dof[p], m.dof[q]);
            m.measure = of.measure;
            return m;
        };
        // The surface laws are linear (the membrane): each facet's stiffness, the law's own
        // tangent at u = 0, is taken once here, outside the timings; r = K u after. A law that is
        // not linear would make the comparison with vfsim fail.
        for (const vfsim::SurfaceTerm& t : sys.surfaces())
            for (int fi : t.facets) {
                vfsim::FacetVector r;
                vfsim::FacetMatrix K;
                if (t.law->facet_force(sys.facet_geometry()[fi], vfsim::FacetVector::Zero(), r, &K) !=
                    vfsim::Status::ok)
                    throw vfsim::Error("bench_floor_kernel: surface " + t.name + ": the law refused u = 0 on facet " +
                                       std::to_string(fi + 1));
                membrane.push_back(facet_map(fi));
                membrane_K.push_back(K.topLeftCorner<fd, fd>());
            }
        for (const vfsim::PressureTerm& t : sys.pressures()) {
            if (nodal_pressure && nodal_pressure != &t.nodal_pressure)
                throw vfsim::Error("bench_floor_kernel: the floor knows one pressure surface only");
            nodal_pressure = &t.nodal_pressure;
            for (int fi : t.facets) pressure.push_back(facet_map(fi));
        }
        const auto contacts = deck_tables(deck, "contact");
        if (contacts.size() > 1 || sys.contacts().size() != contacts.size())
            throw vfsim::Error("bench_floor_kernel: the floor knows one [contact] block only");
        if (!contacts.empty()) {
            const toml::table& c = *contacts[0];
            if (c["type"].value_or(std::string()) != "cubic_penalty")
                throw vfsim::Error("bench_floor_kernel: the floor knows the contact law cubic_penalty only");
            k = c["k"].value_or(0.0);
            const vfsim::ContactTerm& t = sys.contacts()[0];
            normal = t.normal.head<Dim>();
            for (int fi : t.facets) contact.push_back(facet_map(fi));
            for (int node : t.nodes) {
                contact_node.push_back(node);
                std::array<int, Dim> d;
                for (int i = 0; i < Dim; ++i) d[i] = sys.dofs().dof(node, i);
                contact_dof.push_back(d);
            }
        }
        pc.assign(mesh->nodes.size(), 0.0);
        dpc.assign(mesh->nodes.size(), 0.0);
    }

    /// The membrane's constant stiffness into the constant part of J (size nnz + 1).
    void add_constant(std::vector<double>& base) const {
        for (size_t f = 0; f < membrane.size(); ++f)
            for (int k2 = 0; k2 < fd * fd; ++k2) base[membrane[f].nz[k2]] += membrane_K[f](k2 / fd, k2 % fd);
    }

    /// The facet terms of displacement u into R (size n + 1) and, if K, the values of J.
    void add(const Vector& u, Vector& R, double* K) const {
        for (size_t f = 0; f < membrane.size(); ++f) {
            const FacetMap& m = membrane[f];
            Eigen::Matrix<double, fd, 1> uf;
            for (int p = 0; p < fd; ++p) uf[p] = u[m.dof[p]];
            const Eigen::Matrix<double, fd, 1> r = membrane_K[f] * uf;
            for (int p = 0; p < fd; ++p) R[m.rdof[p]] += r[p];
        }
        if (nodal_pressure) add_pressure(u, R, K);
        if (std::isfinite(plane)) add_contact(u, R, K);
    }

private:
    VecD current(const FacetMap& m, int a, const Vector& u) const {
        VecD x;
        for (int i = 0; i < Dim; ++i) x[i] = mesh->nodes[m.node[a]][i] + u[m.dof[Dim * a + i]];
        return x;
    }

    void add_pressure(const Vector& u, Vector& R, double* K) const {
        const std::vector<double>& np = *nodal_pressure;
        for (const FacetMap& m : pressure) {
            if constexpr (Dim == 2) {
                const double pa = np[m.node[0]], pb = np[m.node[1]];
                if (pa == 0 && pb == 0) continue;
                const Eigen::Vector2d d = current(m, 1, u) - current(m, 0, u);
                const double wa = (2 * pa + pb) / 6.0, wb = (pa + 2 * pb) / 6.0;
                R[m.rdof[0]] += wa * d.y(), R[m.rdof[1]] -= wa * d.x();
                R[m.rdof[2]] += wb * d.y(), R[m.rdof[3]] -= wb * d.x();
                if (!K) continue;
                const double w[2] = {wa, wb};
                for (int r = 0; r < 2; ++r)
                    for (int s = 0; s < 2; ++s) {
                        const double sw = (s == 1 ? 1.0 : -1.0) * w[r];
                        K[m.nz[4 * (2 * r) + 2 * s + 1]] += sw;
                        K[m.nz[4 * (2 * r + 1) + 2 * s]] -= sw;
                    }
            } else {
                const double p[3] = {np[m.node[0]], np[m.node[1]], np[m.node[2]]};
                if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
                const Vec3 x[3] = {current(m, 0, u), current(m, 1, u), current(m, 2, u)};
                const Vec3 area = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]);
                const double ps = p[0] + p[1] + p[2];
                double w[3];
                for (int j = 0; j < 3; ++j) w[j] = (ps + p[j]) / 12.0;
                for (int r = 0; r < 3; ++r)
                    for (int i = 0; i < 3; ++i) R[m.rdof[3 * r + i]] += w[r] * area[i];
                if (!K) continue;
                for (int s = 0; s < 3; ++s) {
                    const Vec3 e = 0.5 * (x[(s + 2) % 3] - x[(s + 1) % 3]);  // ∂area/∂x_s = skew(e)
                    const double W[3][3] = {{0, -e.z(), e.y()}, {e.z(), 0, -e.x()}, {-e.y(), e.x(), 0}};
                    for (int r = 0; r < 3; ++r)
                        for (int i = 0; i < 3; ++i)
                            for (int k2 = 0; k2 < 3; ++k2) K[m.nz[9 * (3 * r + i) + 3 * s + k2]] += w[r] * W[i][k2];
                }
            }
        }
    }

    void add_contact(const Vector& u, Vector& R, double* K) const {
        for (size_t j = 0; j < contact_node.size(); ++j) {
            const int node = contact_node[j];
            double xn = 0;
            for (int i = 0; i < Dim; ++i) xn += (mesh->nodes[node][i] + u[contact_dof[j][i]]) * normal[i];
            const double d = std::max(xn - plane, 0.0);
            pc[node] = k * d * d * d;
            dpc[node] = 3 * k * d * d;
        }
        constexpr double self = Dim == 2 ? 1.0 / 3.0 : 1.0 / 6.0, other = Dim == 2 ? 1.0 / 6.0 : 1.0 / 12.0;
        for (const FacetMap& m : contact) {
            double p[Dim], dp[Dim], ps = 0;
            bool any = false;
            for (int a = 0; a < Dim; ++a) {
                p[a] = pc[m.node[a]], dp[a] = dpc[m.node[a]], ps += p[a];
                any = any || p[a] != 0 || dp[a] != 0;
            }
            if (!any) continue;
            for (int a = 0; a < Dim; ++a) {
                const double share = m.measure * (ps + p[a]) * other;  // Σ_b M_ab p_b
                for (int i = 0; i < Dim; ++i) R[m.rdof[Dim * a + i]] += share * normal[i];
            }
            if (!K) continue;
            for (int a = 0; a < Dim; ++a)
                for (int b = 0; b < Dim; ++b) {
                    const double w = m.measure * (a == b ? self : other) * dp[b];
                    for (int i = 0; i < Dim; ++i)
                        for (int k2 = 0; k2 < Dim; ++k2)
                            K[m.nz[fd * (Dim * a + i) + Dim * b + k2]] += w * normal[i] * normal[k2];
                }
        }
    }
};

}  // namespace floor_bench
