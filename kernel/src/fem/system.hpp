#pragma once
// The assembled mechanical system: mesh + dofs + the terms of the residual, each term
// owning its plugin law, in 2D (P1 triangles, plane strain) or 3D (P1 tetrahedra). Every term
// lives on precomputed element data (measures, shape gradients, element → nonzero maps), so
// assembly allocates nothing; the assembly is a template on the dimension (fem/cell_terms.hpp,
// fem/facet_terms.hpp).
//
// Residual (internal − external, N/m per unit depth in 2D, N in 3D, reference configuration):
//   R(u, u̇, ü) = M ü + f_visc(u̇) + f_el(u) + f_surf(u) + f_pres(u; p) + f_cont(u) − f_dead
//                + K_b u + C_b u̇     (body laws: K_b = Σ k M₁, C_b = Σ c M₁ over their regions)
// Tangent for a time integrator with u̇ = c_v u + …, ü = c_a u + …:
//   J = c_a M + c_v (C_visc + C_b) + K_el + K_surf + K_pres + K_cont + K_b
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/SparseCore>
#include <vfsim/body_law.hpp>
#include <vfsim/contact.hpp>
#include <vfsim/material.hpp>
#include <vfsim/surface_law.hpp>
#include <vfsim/viscosity.hpp>

#include "fem/cell_blocks.hpp"
#include "fem/dof_map.hpp"
#include "fem/node_mass.hpp"
#include "fem/p1_element.hpp"
#include "mesh/mesh.hpp"

namespace vfsim {

using Vector = Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// A boundary facet oriented with its normal out of the solid: in 2D a line a→b with the
/// solid to its left; in 3D a triangle a, b, c with (x_b − x_a) × (x_c − x_a) outward.
struct OrientedFacet {
    int a = -1, b = -1, c = -1;  ///< node indices (c = -1 in 2D)
    double measure = 0;          ///< reference length (m, 2D) or area (m², 3D)
    Vec3 normal = Vec3::Zero();  ///< reference unit outward normal (z = 0 in 2D)
    int cell = -1;               ///< the cell it bounds
    /// The nodes a, b (, c); the first `dim` entries are used.
    std::array<int, 3> nodes() const { return {a, b, c}; }
};

/// A region of cells with one elastic law, an optional viscous law and an optional body law.
struct Region {
    std::string name;
    std::vector<int> cells;
    std::shared_ptr<const Material> material;
    std::shared_ptr<const Viscosity> viscosity;  ///< may be null
    std::shared_ptr<const BodyLaw> body;         ///< may be null: f_b = −(k u + c u̇) per volume
    /// Plugin type names of the laws ("my_material"), named when a law refuses a state.
    std::string material_type, viscosity_type, body_type;
    double density = 0;  ///< kg/m³ used in the mass matrix
    /// Optional: one law per cell of `cells` (same order), e.g. a material parameter given per
    /// cell (run/cell_parameter.hpp); empty = `material` for every cell. Laws of one region
    /// must share their history size.
    std::vector<std::shared_ptr<const Material>> cell_materials;
    /// Optional: ρ (kg/m³) per cell of `cells` (same order); empty = `density` for every cell.
    std::vector<double> cell_densities;
};

struct SurfaceTerm {
    std::string name;
    std::vector<int> facets;  ///< indices into System::facets
    std::shared_ptr<const SurfaceLaw> law;
    std::string law_type;  ///< plugin type name of the law, named when it refuses a state
    // Set by System::add_surface:
    const SurfaceBlock* block = nullptr;  ///< the law's block interface (ABI 2.5); null: facet by facet
    std::vector<Facet> geometry;          ///< the facets' reference geometry in `facets` order (block calls)
};

/// Scratch of the block calls of the surface laws: u, r and K of a group's facets, sized by
/// System::add_surface for the largest group, so an assembly allocates nothing.
struct SurfaceScratch {
    std::vector<double> u, r, K;
};

/// Rigid-plane contact on a facet group: penetration δ = x·n − plane, with the contact law's
/// pressure p_c(δ) (Pa) of the nodes integrated P1 over the reference facets.
struct ContactTerm {
    std::string name;
    std::vector<int> facets;
    std::vector<int> nodes;  ///< nodes of the facets (sorted, unique)
    std::shared_ptr<const Contact> law;
    std::string law_type;                ///< plugin type name of the law, named when it fails
    std::string block;                   ///< the deck block, e.g. "[contact]"
    Vec3 normal{0.0, 1.0, 0.0};          ///< unit normal of the plane (1), pointing into the obstacle
    double plane = INFINITY;             ///< plane position along the normal (m); +inf = inactive
    std::vector<double> nodal_pressure;  ///< p_c per mesh node (Pa), from the last assembly
    std::vector<double> nodal_dp;        ///< dp_c/dδ per mesh node (Pa/m)
};

/// Follower pressure on a facet group: nodal pressures (Pa, per mesh node), P1 over the facets,
/// acting on the current facet (its current normal and measure).
struct PressureTerm {
    std::string name;
    std::vector<int> facets;
    std::vector<double> nodal_pressure;  ///< size = number of nodes, zero off the surface
};

/// Dead traction (Pa, force per reference facet measure) given per node, P1 over the facets;
/// scaled by the load factor.
struct TractionTerm {
    std::string name;
    std::vector<int> facets;
    std::vector<Vec3> nodal_traction;  ///< per mesh node; z unused in 2D
    bool active = true;                ///< off: skipped (a load of the static or the dynamic phase only)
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
    /// Which law failed where, e.g. "cell 12 (region core, material my_material): inadmissible
    /// state", "facet 3 (surface skin, law my_membrane): …", "node 7 ([contact] my_contact on
    /// facets skin): …".
    std::string where;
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
    /// Fix the listed components (0 = x, 1 = y, 2 = z; z only in 3D) of the nodes to zero.
    void constrain(const std::vector<int>& nodes, std::array<bool, 3> components);
    /// Oriented facets of a named facet group (lines in 2D, triangles in 3D; indices into facets()).
    std::vector<int> facet_group(const std::string& name) const;
    /// Build the sparsity pattern, element → nonzero maps and the mass matrix.
    void finalize();

    // --- evaluation ---
    /// Residual R (Dirichlet rows zeroed) and, if J is non-null, the tangent (Dirichlet rows
    /// replaced by the identity). J must have the pattern of pattern().
    AssemblyStatus assemble(const AssemblyRequest& q, Vector& R, SparseMatrix* J);

    const Mesh& mesh() const { return mesh_; }
    int dim() const { return mesh_.dim; }
    /// Node/component ↔ unknown numbering of u, R and the matrices.
    const DofMap& dofs() const { return dofs_; }
    int num_dofs() const { return dofs_.size(); }
    const SparseMatrix& pattern() const { return pattern_; }
    const SparseMatrix& mass() const { return mass_; }
    /// C_b = Σ c M₁ of the regions' body laws (N·s/m; all zero without body laws, pattern of pattern()).
    SparseMatrix body_damping() const { return has_body_ ? body_damping_ : SparseMatrix(); }
    const std::vector<OrientedFacet>& facets() const { return facets_; }
    const std::vector<Region>& regions() const { return regions_; }
    /// The surface laws on their facet groups (add_surface order).
    const std::vector<SurfaceTerm>& surfaces() const { return surfaces_; }
    /// What a surface law gets of each facet (indices of facets()).
    const std::vector<Facet>& facet_geometry() const { return facet_geometry_; }
    std::vector<ContactTerm>& contacts() { return contacts_; }
    const std::vector<ContactTerm>& contacts() const { return contacts_; }
    std::vector<PressureTerm>& pressures() { return pressures_; }
    const std::vector<PressureTerm>& pressures() const { return pressures_; }
    std::vector<TractionTerm>& tractions() { return tractions_; }
    const std::vector<char>& constrained() const { return constrained_; }
    /// Region index of each cell (-1 if the cell belongs to no region).
    const std::vector<int>& cell_region() const { return cell_region_; }
    /// The elastic law of cell c: its region's, or the cell's own (Region::cell_materials).
    const Material& material(int c) const { return *cell_material_[c]; }
    /// ρ (kg/m³) of cell c in the mass matrix: its region's, or the cell's own (Region::cell_densities).
    double density(int c) const { return cell_density_[c]; }

    // --- the materials' per-cell history (Material::history_size()) ---
    /// Committed history of every cell, concatenated (empty when no law has any).
    const std::vector<double>& history() const { return history_; }
    /// Committed (and trial) history from a checkpoint; throws vfsim::Error on a wrong size.
    void set_history(const std::vector<double>& h);
    /// The values of the last assembly (the converged state of a solve) become the committed ones.
    void commit_history() { history_ = history_new_; }  // equal sizes: no allocation
    /// Offset of cell c's history in history() (-1 for a law without).
    int history_offset(int c) const { return history_offset_.empty() ? -1 : history_offset_[c]; }
    /// Reference area (m², per unit depth) of a triangle or volume (m³) of a tetrahedron.
    double cell_measure(int c) const { return mesh_.dim == 3 ? tet_.measure[c] : tri_.measure[c]; }
    /// Shape-function gradient ∇N_a (1/m) of cell c, a = 0..dim (z = 0 in 2D).
    Vec3 shape_gradient(int c, int a) const;
    /// Deformation gradient F (1, 3×3; plane strain F_zz = 1 in 2D) of cell c for displacement u.
    Mat3 deformation_gradient(int c, const Vector& u) const;
    /// Small strain rate (1/s, 3×3; zero z row/column in 2D) of cell c for velocity v.
    Mat3 strain_rate(int c, const Vector& v) const;
    /// F (1) of the n cells `cells` for displacement u into f, row-major: the in-plane 2×2
    /// block (4 values per cell; 2D only) when `plane`, else 3×3 (9 per cell; F_zz = 1 in 2D).
    /// The values of deformation_gradient() bit for bit, computed inline.
    void deformation_gradients(const int* cells, int n, const Vector& u, bool plane, double* f) const;
    /// ε̇ (1/s) of every cell for velocity v into r: six Voigt components per cell in the order
    /// of vfsim/cell_block.hpp (zz = yz = xz = 0 in 2D); the values of strain_rate() bit for bit.
    void strain_rates(const Vector& v, double* r) const;
    /// u and v hold the values of displacement and velocity the last assembly was at (they may
    /// be copies), and the caller leaves them unchanged until the next assembly or
    /// forget_kinematics(): until then deformation_gradients() of the vector u and
    /// strain_rates() of the vector v (recognised by address) copy what that assembly's block
    /// evaluation computed (the same functions, so the same values bit for bit) instead of
    /// computing them again. The time loop says so of a converged step's state, for the
    /// postprocessors' step view. Any later assembly, or another vector, goes back to computing.
    void keep_kinematics(const Vector& u, const Vector& v) { kept_u_ = &u, kept_v_ = &v; }
    /// Ends what keep_kinematics() kept (its vectors are about to change or go away).
    void forget_kinematics() { kept_u_ = kept_v_ = nullptr; }
    /// Power of the follower pressures (the PressureTerms' nodal pressures as they stand) on
    /// the body, −Σ ∫_Γ(u) p n·v ds over the current facets of displacement u, for velocity v:
    /// the rate of work of the couplings' loads (W per unit depth in 2D, W in 3D). The same
    /// P1 load as the residual's, so it is exactly the load vector dotted with v.
    double pressure_power(const Vector& u, const Vector& v) const;

    // --- how the cell laws are evaluated ---
    /// True when the assembly evaluates the cell laws in blocks (vfsim/cell_block.hpp): every
    /// material and viscosity of the regions has the block interface, and blocks are allowed.
    bool evaluates_in_blocks() const {
        return allow_blocks_ && (mesh_.dim == 3 ? tet_blocks_.enabled() : tri_blocks_.enabled());
    }
    /// Allow (default) or forbid the block evaluation; forbidden, every law is called cell by
    /// cell through its per-cell interface. For tests and benchmarks that compare the two.
    void allow_block_evaluation(bool allow) { allow_blocks_ = allow; }

private:
    void build_facets();
    template <int Dim>
    void finalize_elements(P1Elements<Dim>& el);
    template <int Dim>
    AssemblyStatus assemble_terms(const P1Elements<Dim>& el, cells::CellBlocks<Dim>& blocks, const AssemblyRequest& q,
                                  Vector& R, double* K);
    Mesh mesh_;
    DofMap dofs_;
    std::vector<OrientedFacet> facets_;
    std::vector<Region> regions_;
    std::vector<SurfaceTerm> surfaces_;
    SurfaceScratch surface_scratch_;
    std::vector<PressureTerm> pressures_;
    std::vector<TractionTerm> tractions_;
    std::vector<ContactTerm> contacts_;
    std::vector<char> constrained_;
    std::vector<int> cell_region_;
    std::vector<const Material*> cell_material_;  ///< per cell: its law (owned by regions_)
    std::vector<double> cell_density_;            ///< per cell: ρ in the mass matrix (kg/m³)
    std::vector<int> history_offset_;             ///< per cell, into history_ (-1: none)
    std::vector<double> history_, history_new_;   ///< committed and trial history of every cell
    std::vector<Facet> facet_geometry_;           ///< what a surface law gets of each facet
    P1Elements<2> tri_;                           ///< the elements of a 2D mesh (empty in 3D)
    P1Elements<3> tet_;                           ///< the elements of a 3D mesh (empty in 2D)
    cells::CellBlocks<2> tri_blocks_;             ///< the cells grouped by law (2D; empty: cell by cell)
    cells::CellBlocks<3> tet_blocks_;             ///< the same in 3D
    bool allow_blocks_ = true;
    // keep_kinematics(): the vectors the last assembly was at (null: none; every assembly clears them).
    const Vector *kept_u_ = nullptr, *kept_v_ = nullptr;
    template <int Dim>
    const cells::CellBlocks<Dim>* kept_blocks(const Vector* u, const Vector* v) const;
    SparseMatrix pattern_, mass_;
    /// M on its own nonzeros only (the Jacobian's pattern also couples the directions, which
    /// M does not: half its entries are zeros in 2D, two thirds in 3D), for the product M a.
    SparseMatrix mass_product_;
    NodeMass node_mass_;  ///< the same product node by node (empty: M is not M_s ⊗ I, use mass_product_)
    /// Body laws' constant matrices K_b = Σ k M₁ and C_b = Σ c M₁ (empty without body laws).
    SparseMatrix body_stiffness_, body_damping_;
    bool has_body_ = false;
    std::vector<int> constrained_row_nz_;   ///< value indices lying in constrained rows
    std::vector<int> constrained_diag_nz_;  ///< diagonal value index per constrained dof
    std::vector<int> constrained_dofs_;
    bool finalized_ = false;
};

}  // namespace vfsim
