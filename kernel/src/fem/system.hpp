#pragma once
// The assembled mechanical system: mesh + dofs + the terms of the residual, each term
// owning its plugin law. Every term lives on precomputed element data (areas, shape
// gradients, element → nonzero maps), so assembly allocates nothing.
//
// Residual (internal − external, N/m per unit depth, reference configuration):
//   R(u, u̇, ü) = M ü + f_visc(u̇) + f_el(u) + f_surf(u) + f_pres(u; p) + f_cont(u) − f_dead
// Tangent for a time integrator with u̇ = c_v u + …, ü = c_a u + …:
//   J = c_a M + c_v C_visc + K_el + K_surf + K_pres + K_cont
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/SparseCore>
#include <vfsim/contact.hpp>
#include <vfsim/material.hpp>
#include <vfsim/surface_law.hpp>
#include <vfsim/viscosity.hpp>

#include "mesh/mesh.hpp"

namespace vfsim {

using Vector = Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// A boundary facet a→b oriented so that the solid lies to its left.
struct OrientedFacet {
    int a = -1, b = -1;
    double length = 0;  ///< reference length (m)
    Vec2 tangent;       ///< reference unit tangent a→b
    Vec2 normal;        ///< reference unit outward normal
    int cell = -1;      ///< the triangle it bounds
};

/// A region of cells with one elastic law and an optional viscous law.
struct Region {
    std::string name;
    std::vector<int> cells;
    std::shared_ptr<const Material> material;
    std::shared_ptr<const Viscosity> viscosity;  ///< may be null
    double density = 0;                          ///< kg/m³ used in the mass matrix
};

struct SurfaceTerm {
    std::string name;
    std::vector<int> facets;  ///< indices into System::facets
    std::shared_ptr<const SurfaceLaw> law;
};

/// Rigid-plane contact on a facet group: penetration δ = x·n − y_plane.
struct ContactTerm {
    std::string name;
    std::vector<int> facets;
    std::vector<int> nodes;  ///< nodes of the facets (sorted, unique)
    std::shared_ptr<const Contact> law;
    Vec2 normal{0.0, 1.0};
    double plane = INFINITY;  ///< Y_c (m); +inf = inactive
    std::vector<double> nodal_pressure;  ///< p_c per mesh node (Pa), from the last assembly
    std::vector<double> nodal_dp;        ///< dp_c/dδ per mesh node (Pa/m)
};

/// Follower pressure on a facet group: nodal pressures (Pa, per mesh node), P1 along facets.
struct PressureTerm {
    std::string name;
    std::vector<int> facets;
    std::vector<double> nodal_pressure;  ///< size = number of nodes, zero off the surface
};

/// Dead traction (Pa) given per node, P1 along the facets; scaled by the load factor.
struct TractionTerm {
    std::string name;
    std::vector<int> facets;
    std::vector<Vec2> nodal_traction;
    bool active = true;  ///< off: skipped (a load of the static or the dynamic phase only)
};

/// What one assembly call should include and with which integrator coefficients.
struct AssemblyRequest {
    const Vector* u = nullptr;  ///< displacement (m)
    const Vector* v = nullptr;  ///< velocity (m/s), may be null (static)
    const Vector* a = nullptr;  ///< acceleration (m/s²), may be null (static)
    double c_v = 0, c_a = 0;    ///< ∂u̇/∂u and ∂ü/∂u of the integrator
    double load = 1.0;          ///< load factor: scales dead loads and laws' eigenstrains
    bool with_pressure = true;
    bool with_contact = true;
};

/// Where an assembly failed (for a clean Newton failure message).
struct AssemblyStatus {
    Status status = Status::ok;
    std::string where;  ///< e.g. "cell 12 (region cover): inadmissible state"
    bool ok() const { return status == Status::ok; }
};

class System {
public:
    explicit System(Mesh mesh);

    // --- set-up (before finalize) ---
    void add_region(Region r);
    void add_surface(SurfaceTerm s);
    void add_pressure(PressureTerm p);
    void add_traction(TractionTerm t);
    void add_contact(ContactTerm c);
    /// Fix the listed components (0 = x, 1 = y) of every node of the named groups to zero.
    void constrain(const std::vector<int>& nodes, std::array<bool, 2> components);
    /// Oriented facets of a named line group (indices into facets()).
    std::vector<int> facet_group(const std::string& name) const;
    /// Build the sparsity pattern, element → nonzero maps and the mass matrix.
    void finalize();

    // --- evaluation ---
    /// Residual R (Dirichlet rows zeroed) and, if J is non-null, the tangent (Dirichlet rows
    /// replaced by the identity). J must have the pattern of pattern().
    AssemblyStatus assemble(const AssemblyRequest& q, Vector& R, SparseMatrix* J);

    const Mesh& mesh() const { return mesh_; }
    int num_dofs() const { return 2 * static_cast<int>(mesh_.nodes.size()); }
    const SparseMatrix& pattern() const { return pattern_; }
    const SparseMatrix& mass() const { return mass_; }
    const std::vector<OrientedFacet>& facets() const { return facets_; }
    const std::vector<Region>& regions() const { return regions_; }
    std::vector<ContactTerm>& contacts() { return contacts_; }
    const std::vector<ContactTerm>& contacts() const { return contacts_; }
    std::vector<PressureTerm>& pressures() { return pressures_; }
    const std::vector<PressureTerm>& pressures() const { return pressures_; }
    std::vector<TractionTerm>& tractions() { return tractions_; }
    const std::vector<char>& constrained() const { return constrained_; }
    /// Region index of each cell (-1 if the cell belongs to no region).
    const std::vector<int>& cell_region() const { return cell_region_; }
    double cell_area(int c) const { return cell_area_[c]; }
    /// Shape-function gradients ∇N_a (1/m) of cell c, a = 0..2.
    const std::array<Vec2, 3>& shape_gradients(int c) const { return grad_[c]; }
    /// Deformation gradient (3×3 plane strain) of cell c for displacement u.
    Mat3 deformation_gradient(int c, const Vector& u) const;
    /// Small strain rate (3×3, zero z row/column) of cell c for velocity v.
    Mat3 strain_rate(int c, const Vector& v) const;

private:
    void build_facets();
    Mesh mesh_;
    std::vector<OrientedFacet> facets_;
    std::vector<Region> regions_;
    std::vector<SurfaceTerm> surfaces_;
    std::vector<PressureTerm> pressures_;
    std::vector<TractionTerm> tractions_;
    std::vector<ContactTerm> contacts_;
    std::vector<char> constrained_;
    std::vector<int> cell_region_;
    std::vector<double> cell_area_;
    std::vector<std::array<Vec2, 3>> grad_;
    SparseMatrix pattern_, mass_;
    std::vector<std::array<int, 36>> cell_nz_;   ///< cell → value index of its 6×6 block
    std::vector<std::array<int, 16>> facet_nz_;  ///< facet → value index of its 4×4 block
    std::vector<int> constrained_row_nz_;        ///< value indices lying in constrained rows
    std::vector<int> constrained_diag_nz_;       ///< diagonal value index per constrained dof
    std::vector<int> constrained_dofs_;
    bool finalized_ = false;
};

}  // namespace vfsim
