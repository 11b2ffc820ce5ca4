// Set-up of the system (facets, pattern, element → nonzero maps, mass) and the assembly of the
// residual and the exact tangent of every term (see system.hpp), dispatched once per call to
// the element kernels of the mesh's dimension.
#include "fem/system.hpp"

#include <algorithm>
#include <map>

#include <vfsim/error.hpp>

#include "fem/cell_terms.hpp"
#include "fem/facet_terms.hpp"

namespace vfsim {

System::System(Mesh mesh) : mesh_(std::move(mesh)), dofs_(mesh_.dim, static_cast<int>(mesh_.nodes.size())) {
    cell_region_.assign(mesh_.cells.size(), -1);
    cell_material_.assign(mesh_.cells.size(), nullptr);
    cell_density_.assign(mesh_.cells.size(), 0.0);
    if (mesh_.dim == 3)
        tet_.build_cells(mesh_, dofs_);
    else
        tri_.build_cells(mesh_, dofs_);
    constrained_.assign(num_dofs(), 0);
    build_facets();
}

void System::build_facets() {
    facets_.resize(mesh_.facets.size());
    if (mesh_.dim == 2) {
        // Every boundary line of the file becomes a facet oriented with the solid on its left:
        // in a counter-clockwise triangle each edge i→i+1 has the interior on its left.
        std::map<std::pair<int, int>, std::pair<int, int>> edge_owner;  // (i→j) → (cell, local)
        for (int c = 0; c < mesh_.num_cells(); ++c)
            for (int k = 0; k < 3; ++k) edge_owner[{mesh_.cells[c][k], mesh_.cells[c][(k + 1) % 3]}] = {c, k};
        for (int f = 0; f < static_cast<int>(mesh_.facets.size()); ++f) {
            int p = mesh_.facets[f][0], q = mesh_.facets[f][1];
            OrientedFacet of;
            if (auto it = edge_owner.find({p, q}); it != edge_owner.end()) {
                of.a = p, of.b = q, of.cell = it->second.first;
            } else if (auto jt = edge_owner.find({q, p}); jt != edge_owner.end()) {
                of.a = q, of.b = p, of.cell = jt->second.first;
            } else {
                throw Error("mesh " + mesh_.source + ": line " + std::to_string(f + 1) + " (nodes " +
                            std::to_string(p + 1) + ", " + std::to_string(q + 1) + ") is not an edge of any triangle");
            }
            const Vec2 d = (mesh_.nodes[of.b] - mesh_.nodes[of.a]).head<2>();
            of.measure = d.norm();
            const Vec2 t = d / of.measure;
            of.normal = Vec3(t.y(), -t.x(), 0.0);  // right of a→b = outward
            facets_[f] = of;
        }
    } else {
        // A positively oriented tetrahedron's faces with outward normals: the face opposite each
        // node, ordered so that (x_b − x_a) × (x_c − x_a) points away from that node.
        static constexpr int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
        auto sorted = [](std::array<int, 3> v) {
            std::sort(v.begin(), v.end());
            return v;
        };
        // sorted face → (cell, outward face nodes); an interior face has two owners.
        std::map<std::array<int, 3>, std::vector<std::pair<int, std::array<int, 3>>>> owner;
        for (int c = 0; c < mesh_.num_cells(); ++c)
            for (const auto& fl : face) {
                const auto& t = mesh_.cells[c];
                const std::array<int, 3> v{t[fl[0]], t[fl[1]], t[fl[2]]};
                owner[sorted(v)].emplace_back(c, v);
            }
        // Same cyclic order as v (an even permutation).
        auto same_turn = [](const std::array<int, 3>& v, const std::array<int, 3>& w) {
            for (int r = 0; r < 3; ++r)
                if (v[0] == w[r] && v[1] == w[(r + 1) % 3] && v[2] == w[(r + 2) % 3]) return true;
            return false;
        };
        for (int f = 0; f < static_cast<int>(mesh_.facets.size()); ++f) {
            const std::array<int, 3> file{mesh_.facets[f][0], mesh_.facets[f][1], mesh_.facets[f][2]};
            auto it = owner.find(sorted(file));
            if (it == owner.end())
                throw Error("mesh " + mesh_.source + ": triangle facet " + std::to_string(f + 1) + " (nodes " +
                            mesh_.node_label(file[0]) + ", " + mesh_.node_label(file[1]) + ", " +
                            mesh_.node_label(file[2]) + ") is not a face of any tetrahedron");
            // The owner whose outward orientation is the file's, if any (an interior facet then
            // points out of the cell the file's order suggests); else the only one.
            const auto* pick = &it->second.front();
            for (const auto& o : it->second)
                if (same_turn(file, o.second)) pick = &o;
            OrientedFacet of;
            // Start the cycle at the file's first node.
            std::array<int, 3> v = pick->second;
            while (v[0] != file[0]) std::rotate(v.begin(), v.begin() + 1, v.end());
            of.a = v[0], of.b = v[1], of.c = v[2], of.cell = pick->first;
            const Vec3 n = (mesh_.nodes[of.b] - mesh_.nodes[of.a]).cross(mesh_.nodes[of.c] - mesh_.nodes[of.a]);
            of.measure = 0.5 * n.norm();
            of.normal = n / n.norm();
            facets_[f] = of;
        }
    }
    facet_geometry_.resize(facets_.size());
    for (size_t f = 0; f < facets_.size(); ++f) {
        Facet& g = facet_geometry_[f];
        g.dim = mesh_.dim;
        const auto nodes = facets_[f].nodes();
        for (int k = 0; k < mesh_.dim; ++k) g.X[k] = mesh_.nodes[nodes[k]];
        g.normal = facets_[f].normal;
    }
}

void System::add_region(Region r) {
    if (history_offset_.empty()) history_offset_.assign(cell_region_.size(), -1);
    const int hs = r.material ? r.material->history_size() : 0;
    if (hs < 0)
        throw Error("region '" + r.name + "': the material declares " + std::to_string(hs) + " history variables");
    const bool own_laws = !r.cell_materials.empty(), own_densities = !r.cell_densities.empty();
    if ((own_laws && r.cell_materials.size() != r.cells.size()) ||
        (own_densities && r.cell_densities.size() != r.cells.size()))
        throw Error("internal: region '" + r.name + "': per-cell laws or densities for " +
                    std::to_string(own_laws ? r.cell_materials.size() : r.cell_densities.size()) + " of " +
                    std::to_string(r.cells.size()) + " cells");
    for (size_t k = 0; k < r.cells.size(); ++k) {
        const int c = r.cells[k];
        if (cell_region_[c] >= 0)
            throw Error("cell " + std::to_string(c + 1) + " belongs to region '" + regions_[cell_region_[c]].name +
                        "' and to region '" + r.name + "'");
        cell_region_[c] = static_cast<int>(regions_.size());
        const Material* law = own_laws ? r.cell_materials[k].get() : r.material.get();
        if (own_laws && law->history_size() != hs)
            throw Error("internal: region '" + r.name + "': the laws of its cells differ in history size");
        cell_material_[c] = law;
        cell_density_[c] = own_densities ? r.cell_densities[k] : r.density;
        if (hs == 0) continue;
        history_offset_[c] = static_cast<int>(history_.size());
        history_.resize(history_.size() + hs);
        law->initial_history(history_.data() + history_offset_[c]);
    }
    history_new_ = history_;
    regions_.push_back(std::move(r));
}

void System::set_history(const std::vector<double>& h) {
    if (h.size() != history_.size())
        throw Error("the checkpoint holds " + std::to_string(h.size()) + " history values, the model has " +
                    std::to_string(history_.size()));
    history_ = h;
    history_new_ = h;
}
void System::add_surface(SurfaceTerm s) {
    if (!s.law->handles_dimension(mesh_.dim))
        throw Error("the surface law on facet group '" + s.name + "' is not written for the " +
                    (mesh_.dim == 3 ? "triangle facets of a 3D" : "line facets of a 2D") + " mesh");
    s.block = dynamic_cast<const SurfaceBlock*>(s.law.get());
    s.geometry.clear();
    if (s.block) {
        for (int f : s.facets) s.geometry.push_back(facet_geometry_.at(f));
        const size_t nd = static_cast<size_t>(mesh_.dim) * mesh_.dim, n = s.facets.size();
        SurfaceScratch& w = surface_scratch_;
        if (w.u.size() < n * nd) w.u.resize(n * nd), w.r.resize(n * nd), w.K.resize(n * nd * nd);
    }
    surfaces_.push_back(std::move(s));
}
void System::add_pressure(PressureTerm p) {
    p.nodal_pressure.resize(mesh_.nodes.size(), 0.0);
    pressures_.push_back(std::move(p));
}
void System::add_traction(TractionTerm t) {
    t.nodal_traction.resize(mesh_.nodes.size(), Vec3::Zero());
    tractions_.push_back(std::move(t));
}
void System::add_contact(ContactTerm c) {
    for (int f : c.facets) {
        const auto nodes = facets_[f].nodes();
        c.nodes.insert(c.nodes.end(), nodes.begin(), nodes.begin() + mesh_.dim);
    }
    std::sort(c.nodes.begin(), c.nodes.end());
    c.nodes.erase(std::unique(c.nodes.begin(), c.nodes.end()), c.nodes.end());
    c.nodal_pressure.assign(mesh_.nodes.size(), 0.0);
    c.nodal_dp.assign(mesh_.nodes.size(), 0.0);
    contacts_.push_back(std::move(c));
}

void System::constrain(const std::vector<int>& nodes, std::array<bool, 3> comp) {
    if (comp[2] && mesh_.dim == 2) throw Error("internal: a z component constrained on a 2D mesh");
    for (int n : nodes)
        for (int i = 0; i < mesh_.dim; ++i)
            if (comp[i]) constrained_[dofs_.dof(n, i)] = 1;
}

std::vector<int> System::facet_group(const std::string& name) const { return mesh_.facets_of(name); }

Vec3 System::shape_gradient(int c, int a) const {
    if (mesh_.dim == 3) return tet_.grad[c][a];
    const auto& g = tri_.grad[c][a];
    return Vec3(g.x(), g.y(), 0.0);
}

Mat3 System::deformation_gradient(int c, const Vector& u) const {
    return mesh_.dim == 3 ? tet_.deformation_gradient(c, u) : tri_.deformation_gradient(c, u);
}

Mat3 System::strain_rate(int c, const Vector& v) const {
    return mesh_.dim == 3 ? tet_.strain_rate(c, v) : tri_.strain_rate(c, v);
}

namespace {
// F (Dim² values) and ε̇ (Voigt) of cell c: copied from the slots of `kept` when given, else
// computed by the functions that filled them.
template <int Dim>
void cell_F(const P1Elements<Dim>& el, const cells::CellBlocks<Dim>* kept, int c, const Vector& u, double* f) {
    constexpr int nf = Dim * Dim;
    if (kept)
        std::copy_n(&kept->F[nf * kept->cell_slot[c]], nf, f);
    else
        cells::deformation_gradient<Dim>(el, c, u, f);
}
template <int Dim>
void cell_rate(const P1Elements<Dim>& el, const cells::CellBlocks<Dim>* kept, int c, const Vector& v, double* r) {
    constexpr int nv = P1Elements<Dim>::voigt;
    if (kept)
        std::copy_n(&kept->rate[nv * kept->cell_slot[c]], nv, r);
    else
        cells::strain_rate<Dim>(el, c, v, r);
}
}  // namespace

// The blocks whose slots hold the kinematics of u (and of v when v is given) by
// keep_kinematics(), or null.
template <int Dim>
const cells::CellBlocks<Dim>* System::kept_blocks(const Vector* u, const Vector* v) const {
    const cells::CellBlocks<Dim>* b = nullptr;
    if constexpr (Dim == 3)
        b = &tet_blocks_;
    else
        b = &tri_blocks_;
    if (!kept_u_ || !b->slots_hold_F) return nullptr;
    if (u && u != kept_u_) return nullptr;
    if (v && (v != kept_v_ || !b->slots_hold_rate)) return nullptr;
    return b;
}

void System::deformation_gradients(const int* cells, int n, const Vector& u, bool plane, double* f) const {
    if (plane) {
        if (mesh_.dim != 2) throw Error("internal: System::deformation_gradients(plane) on a 3D mesh");
        const auto* kept = kept_blocks<2>(&u, nullptr);
        for (int k = 0; k < n; ++k) cell_F<2>(tri_, kept, cells[k], u, f + 4 * k);
        return;
    }
    if (mesh_.dim == 3) {
        const auto* kept = kept_blocks<3>(&u, nullptr);
        for (int k = 0; k < n; ++k) cell_F<3>(tet_, kept, cells[k], u, f + 9 * k);
        return;
    }
    const auto* kept = kept_blocks<2>(&u, nullptr);
    for (int k = 0; k < n; ++k) {
        double g[4];
        cell_F<2>(tri_, kept, cells[k], u, g);
        double* F = f + 9 * k;
        F[0] = g[0], F[1] = g[1], F[2] = 0.0;
        F[3] = g[2], F[4] = g[3], F[5] = 0.0;
        F[6] = 0.0, F[7] = 0.0, F[8] = 1.0;
    }
}

void System::strain_rates(const Vector& v, double* r) const {
    const int nc = mesh_.num_cells();
    if (mesh_.dim == 3) {
        const auto* kept = kept_blocks<3>(nullptr, &v);
        for (int c = 0; c < nc; ++c) cell_rate<3>(tet_, kept, c, v, r + 6 * c);
        return;
    }
    const auto* kept = kept_blocks<2>(nullptr, &v);
    for (int c = 0; c < nc; ++c) {
        double* e = r + 6 * c;
        double d[3];  // xx, yy, xy
        cell_rate<2>(tri_, kept, c, v, d);
        e[0] = d[0], e[1] = d[1], e[2] = 0.0, e[3] = d[2], e[4] = 0.0, e[5] = 0.0;
    }
}

double System::pressure_power(const Vector& u, const Vector& v) const {
    if (pressures_.empty()) return 0.0;
    Vector R = Vector::Zero(num_dofs());
    if (mesh_.dim == 3)
        facets::pressures(tet_, facets_, mesh_, dofs_, pressures_, u, R, nullptr);
    else
        facets::pressures(tri_, facets_, mesh_, dofs_, pressures_, u, R, nullptr);
    return -R.dot(v);  // the residual holds the load with a minus sign (R = internal − external)
}

template <int Dim>
void System::finalize_elements(P1Elements<Dim>& el) {
    using El = P1Elements<Dim>;
    constexpr int nd = El::cell_dofs, fd = El::facet_dofs;
    const int n = num_dofs();
    std::vector<Eigen::Triplet<double, int>> trip;
    trip.reserve(static_cast<size_t>(nd * nd) * mesh_.cells.size() + static_cast<size_t>(n));
    for (const auto& dof : el.cell_dof)
        for (int p = 0; p < nd; ++p)
            for (int q = 0; q < nd; ++q) trip.emplace_back(dof[p], dof[q], 0.0);
    for (int d = 0; d < n; ++d) trip.emplace_back(d, d, 0.0);  // unused nodes keep a diagonal
    pattern_.resize(n, n);
    pattern_.setFromTriplets(trip.begin(), trip.end());
    pattern_.makeCompressed();

    auto nz = [&](int row, int col) {
        const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col];
        const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col + 1];
        const int* it = std::lower_bound(begin, end, row);
        return static_cast<int>(it - pattern_.innerIndexPtr());
    };
    el.cell_nz.resize(mesh_.cells.size());
    for (size_t c = 0; c < mesh_.cells.size(); ++c) {
        const auto& dof = el.cell_dof[c];
        for (int p = 0; p < nd; ++p)
            for (int q = 0; q < nd; ++q) el.cell_nz[c][nd * p + q] = nz(dof[p], dof[q]);
    }
    el.facet_dof.resize(facets_.size());
    el.facet_nz.resize(facets_.size());
    for (size_t f = 0; f < facets_.size(); ++f) {
        const auto nodes = facets_[f].nodes();
        auto& dof = el.facet_dof[f];
        for (int a = 0; a < El::facet_nodes; ++a)
            for (int i = 0; i < Dim; ++i) dof[Dim * a + i] = dofs_.dof(nodes[a], i);
        for (int p = 0; p < fd; ++p)
            for (int q = 0; q < fd; ++q) el.facet_nz[f][fd * p + q] = nz(dof[p], dof[q]);
    }
    constrained_dofs_.clear();
    constrained_row_nz_.clear();
    constrained_diag_nz_.clear();
    for (int d = 0; d < n; ++d)
        if (constrained_[d]) {
            constrained_dofs_.push_back(d);
            constrained_diag_nz_.push_back(nz(d, d));
        }
    for (int col = 0; col < n; ++col)
        for (int k = pattern_.outerIndexPtr()[col]; k < pattern_.outerIndexPtr()[col + 1]; ++k)
            if (constrained_[pattern_.innerIndexPtr()[k]]) constrained_row_nz_.push_back(k);

    // Consistent P1 mass, M_e = ρV/((d+1)(d+2)) (1 + δ_ab) ⊗ I_d: ρA/12 [[2,1,1],…] for a
    // triangle, ρV/20 (1 + δ_ab) for a tetrahedron (no lumping).
    constexpr double denominator = Dim == 2 ? 12.0 : 20.0;
    mass_ = pattern_;
    double* m = mass_.valuePtr();
    for (size_t c = 0; c < mesh_.cells.size(); ++c) {
        const double rhoA = cell_density_[c] * el.measure[c] / denominator;
        for (int a = 0; a < El::cell_nodes; ++a)
            for (int b = 0; b < El::cell_nodes; ++b)
                for (int i = 0; i < Dim; ++i)
                    m[el.cell_nz[c][nd * (Dim * a + i) + (Dim * b + i)]] += rhoA * (a == b ? 2 : 1);
    }
    // The same sums in the same order without the zeros, so M a is bitwise that of mass_.
    mass_product_ = mass_.pruned(0.0);
    node_mass_.build(mass_product_, Dim);

    // Body laws: K_b = k M₁ and C_b = c M₁ per region, with the mass matrix's exact integration.
    std::vector<BodyCoefficients> body(regions_.size());
    has_body_ = false;
    for (size_t r = 0; r < regions_.size(); ++r) {
        if (!regions_[r].body) continue;
        const Status s = regions_[r].body->coefficients(regions_[r].density, body[r]);
        if (s != Status::ok || !std::isfinite(body[r].stiffness) || !std::isfinite(body[r].damping))
            throw Error("region " + regions_[r].name + ", body law " + regions_[r].body_type +
                        ": no finite coefficients k, c for the density " + std::to_string(regions_[r].density) +
                        " kg/m^3 (" + to_string(s) + ")");
        has_body_ = true;
    }
    if (has_body_) {
        body_stiffness_ = pattern_;
        body_damping_ = pattern_;
        double* k = body_stiffness_.valuePtr();
        double* cb = body_damping_.valuePtr();
        for (size_t c = 0; c < mesh_.cells.size(); ++c) {
            const BodyCoefficients& bc = body[cell_region_[c]];
            const double A = el.measure[c] / denominator;
            for (int a = 0; a < El::cell_nodes; ++a)
                for (int b = 0; b < El::cell_nodes; ++b)
                    for (int i = 0; i < Dim; ++i) {
                        const int z = el.cell_nz[c][nd * (Dim * a + i) + (Dim * b + i)];
                        k[z] += bc.stiffness * A * (a == b ? 2 : 1);
                        cb[z] += bc.damping * A * (a == b ? 2 : 1);
                    }
        }
    }
}

void System::finalize() {
    for (int c = 0; c < static_cast<int>(cell_region_.size()); ++c)
        if (cell_region_[c] < 0)
            throw Error("mesh " + mesh_.source + ": " + mesh_.cell_name() + " " + std::to_string(c + 1) +
                        " belongs to no [[region]] of the deck; every cell needs a material");
    if (mesh_.dim == 3)
        finalize_elements(tet_);
    else
        finalize_elements(tri_);
    std::vector<const Viscosity*> cell_viscosity(cell_region_.size());
    for (size_t c = 0; c < cell_region_.size(); ++c) cell_viscosity[c] = regions_[cell_region_[c]].viscosity.get();
    if (mesh_.dim == 3)
        tet_blocks_.build(cell_material_, cell_viscosity, history_offset_);
    else
        tri_blocks_.build(cell_material_, cell_viscosity, history_offset_);
    finalized_ = true;
}

template <int Dim>
AssemblyStatus System::assemble_terms(const P1Elements<Dim>& el, cells::CellBlocks<Dim>& blocks,
                                      const AssemblyRequest& q, Vector& R, double* K) {
    const Vector& u = *q.u;
    // Cells: elastic (total Lagrangian, P = F S) and viscous (small strain rate) stress.
    const cells::History history{history_offset_.empty() ? nullptr : &history_offset_, history_.data(),
                                 history_new_.data()};
    AssemblyStatus st = allow_blocks_
                            ? cells::assemble(el, blocks, regions_, cell_region_, cell_material_, history, q, R, K)
                            : cells::assemble_per_cell(el, regions_, cell_region_, cell_material_, history, q, R, K);
    if (!st.ok()) return st;
    // Surface laws (e.g. a membrane) on facet groups.
    st = facets::surfaces(el, surfaces_, facet_geometry_, surface_scratch_, u, R, K);
    if (!st.ok()) return st;
    if (q.with_pressure) facets::pressures(el, facets_, mesh_, dofs_, pressures_, u, R, K);
    facets::tractions(el, facets_, tractions_, q.load, R);
    if (q.with_contact) st = facets::contacts(el, facets_, mesh_, dofs_, contacts_, u, R, K);
    return st;
}

AssemblyStatus System::assemble(const AssemblyRequest& q, Vector& R, SparseMatrix* J) {
    if (!finalized_) throw Error("internal: System::assemble before finalize");
    forget_kinematics();  // what keep_kinematics() kept is of an earlier assembly now
    tri_blocks_.slots_hold_F = tri_blocks_.slots_hold_rate = false;
    tet_blocks_.slots_hold_F = tet_blocks_.slots_hold_rate = false;
    R.setZero(num_dofs());
    double* K = nullptr;
    if (J) {
        J->coeffs().setZero();
        K = J->valuePtr();
    }

    // Inertia: the consistent mass matrix is constant.
    if (q.a) {
        // M is symmetric (bitwise: M_ij and M_ji sum the same element terms in the same order),
        // so Mᵀa is Ma; as a product with the transpose it is one dot product per row instead of
        // a scatter into R, which store-forwarding made the hottest loop of the assembly.
        if (node_mass_.empty())
            R.noalias() += mass_product_.transpose() * (*q.a);
        else if (mesh_.dim == 3)
            node_mass_.add_product<3>(*q.a, R);
        else
            node_mass_.add_product<2>(*q.a, R);
        if (K && q.c_a != 0) {
            const double* m = mass_.valuePtr();
            for (int k = 0; k < mass_.nonZeros(); ++k) K[k] += q.c_a * m[k];
        }
    }

    // Body laws: constant, symmetric K_b and C_b (as M: the transposed product is the product).
    if (has_body_) {
        R.noalias() += body_stiffness_.transpose() * (*q.u);
        if (q.v) R.noalias() += body_damping_.transpose() * (*q.v);
        if (K) {
            const double* k = body_stiffness_.valuePtr();
            const double* cb = body_damping_.valuePtr();
            const double c_v = q.v ? q.c_v : 0.0;
            for (int z = 0; z < body_stiffness_.nonZeros(); ++z) K[z] += k[z] + c_v * cb[z];
        }
    }

    AssemblyStatus st =
        mesh_.dim == 3 ? assemble_terms(tet_, tet_blocks_, q, R, K) : assemble_terms(tri_, tri_blocks_, q, R, K);
    if (!st.ok()) return st;

    // Dirichlet u = 0: zero residual rows, identity rows in the tangent.
    for (int d : constrained_dofs_) R[d] = 0.0;
    if (K) {
        for (int k : constrained_row_nz_) K[k] = 0.0;
        for (int k : constrained_diag_nz_) K[k] = 1.0;
    }
    if (!R.allFinite()) {
        st.status = Status::failed;
        st.where = "the residual is not finite (NaN or Inf)";
    }
    return st;
}

}  // namespace vfsim
