#pragma once
/// @file postprocessor.hpp
/// A measure computed on the fly from the stored time levels of a run.
///
/// The kernel calls setup() once when it builds the run (before any solve, so `vfsim check`
/// sees a bad signal name), observe() for the static state (step 0, t = 0) and after every
/// time step with a read-only StepView; the postprocessor may add columns to timeseries.csv and, in
/// finish(), scalars to summary.json and per-cell fields to averages.vtu. Stresses and rates
/// come from the region's own law objects through the view, so no postprocessor re-implements
/// a constitutive law. Keys and column names carry their SI unit (`f0_hz`, `spl_db`, …).
#include <array>
#include <limits>
#include <string>
#include <vector>

#include <vfsim/cell_block.hpp>
#include <vfsim/types.hpp>

namespace vfsim {

/// Nodes of one cell: n = 3 (a triangle, 2D) or 4 (a tetrahedron, 3D); node[n..3] unused.
struct CellNodes {
    int n = 0;
    int node[4] = {-1, -1, -1, -1};
    const int* begin() const { return node; }
    const int* end() const { return node + n; }
};

/// A facet of a contact block's surface at one time level.
struct ContactFacet {
    int a = -1, b = -1;     ///< node indices (streamwise a → b not guaranteed)
    int cell = -1;          ///< the triangle the facet bounds
    double length = 0;      ///< reference length (m)
    double pressure_a = 0;  ///< contact pressure at node a (Pa), from the contact law
    double pressure_b = 0;  ///< contact pressure at node b (Pa)
};

/// Read-only view of one stored time level.
class StepView {
public:
    virtual ~StepView();
    virtual int step() const = 0;         ///< 0 = the static state at t = 0
    virtual int total_steps() const = 0;  ///< steps of the whole run: N_t = total_steps() + 1 samples
    virtual double time() const = 0;      ///< s
    virtual double dt() const = 0;        ///< s

    /// Space dimension of the model: 2 (plane strain, per unit depth) or 3.
    virtual int dim() const = 0;
    virtual int num_nodes() const = 0;
    virtual int num_cells() const = 0;
    virtual Vec3 reference_position(int node) const = 0;  ///< m (z = 0 in 2D)
    virtual Vec3 displacement(int node) const = 0;        ///< m (z = 0 in 2D)
    virtual Vec3 velocity(int node) const = 0;            ///< m/s (z = 0 in 2D)
    virtual CellNodes cell_nodes(int cell) const = 0;     ///< 3 (2D) or 4 (3D) node indices
    /// Reference measure of a cell: area in 2D (m², per unit depth), volume in 3D (m³).
    virtual double cell_measure(int cell) const = 0;
    virtual const std::string& cell_region(int cell) const = 0;  ///< name of the cell's region

    virtual Mat3 deformation_gradient(int cell) const = 0;   ///< F (1), 3×3 (plane strain F_zz = 1 in 2D)
    virtual Mat3 elastic_cauchy_stress(int cell) const = 0;  ///< σ_el = J⁻¹ F S Fᵀ (Pa), 3×3 incl. σ_zz
    virtual Mat3 viscous_stress(int cell) const = 0;         ///< σ_v (Pa); zero without viscosity
    virtual Mat3 strain_rate(int cell) const = 0;            ///< ε̇ = sym ∇u̇ (1/s)
    virtual double density(int cell) const = 0;              ///< ρ in the inertia (kg/m³)

    /// Value of a published signal at this level; `slot` from RunSetup::signal().
    virtual double signal(int slot) const = 0;
    /// Facets of contact block `contact` (from RunSetup::contact()) with their nodal pressures.
    virtual int num_contact_facets(int contact) const = 0;
    virtual ContactFacet contact_facet(int contact, int i) const = 0;
    /// Power of the couplings' surface pressures on the body at this level (a flow's load on
    /// the fold): −Σ ∫_Γ p n·u̇ ds over the current surface with the level's nodal pressures
    /// (the load the next step applies) and velocities; W per unit depth in 2D, W in 3D.
    /// Zero without a coupling that loads a surface. Appended in ABI 2.2 (NaN by default for a
    /// view that does not know it).
    virtual double pressure_power() const { return std::numeric_limits<double>::quiet_NaN(); }

    /// The same tensors for all cells at once (ABI 2.4), for a postprocessor that reads every
    /// cell at every level: σ_el and σ_v (Pa) and ε̇ (1/s) as 6·num_cells() values, six Voigt
    /// components per cell, value [6c + p] with p in the order of voigt_pairs<3>() (cell_block.hpp: xx,
    /// yy, zz, xy, yz, xz; the shears are the tensor components, not doubled), equal to the
    /// per-cell calls above (so a cell whose law refused its state is NaN). The first call of a
    /// level may evaluate the laws (one thread at a time, as the per-cell calls); the pointer is
    /// good until the view moves to another level, whose values it does not hold. Null (the
    /// default) when the view keeps no such store, e.g. a test double: then use the per-cell
    /// calls, or cell_tensors() below, which does either. Appended, so views built against ABI
    /// 2.3 keep compiling.
    virtual const double* elastic_cauchy_stresses() const { return nullptr; }
    virtual const double* viscous_stresses() const { return nullptr; }
    virtual const double* strain_rates() const { return nullptr; }
};

/// One of the per-cell tensors of a StepView.
enum class CellTensor { elastic_cauchy_stress, viscous_stress, strain_rate };

/// That tensor of every cell at the view's level, six Voigt components per cell ([6c + p],
/// StepView bulk calls): the view's own store where it keeps one, else gathered into `scratch`
/// from the per-cell calls (to_voigt: the upper triangle of each). Pa or 1/s as the tensor.
inline const double* cell_tensors(const StepView& s, CellTensor which, std::vector<double>& scratch) {
    const double* bulk = which == CellTensor::elastic_cauchy_stress ? s.elastic_cauchy_stresses()
                         : which == CellTensor::viscous_stress      ? s.viscous_stresses()
                                                                    : s.strain_rates();
    if (bulk) return bulk;
    const int nc = s.num_cells();
    scratch.resize(6 * static_cast<std::size_t>(nc));
    for (int c = 0; c < nc; ++c)
        to_voigt(which == CellTensor::elastic_cauchy_stress ? s.elastic_cauchy_stress(c)
                 : which == CellTensor::viscous_stress      ? s.viscous_stress(c)
                                                            : s.strain_rate(c),
                 &scratch[6 * static_cast<std::size_t>(c)]);
    return scratch.data();
}

/// What a postprocessor may ask of the run when it is set up.
class RunSetup {
public:
    virtual ~RunSetup();
    /// Slot of the signal `name` for StepView::signal(). Throws vfsim::Error naming the signal
    /// and listing the published ones when no plugin publishes it.
    virtual int signal(const std::string& name) const = 0;
    /// Index of the contact block `name` ([contact] name = ...). Throws vfsim::Error listing
    /// the contact blocks of the deck when there is none of that name.
    virtual int contact(const std::string& name) const = 0;
};

/// Where a postprocessor puts its results at the end of a run.
class Results {
public:
    virtual ~Results();
    /// A scalar for summary.json; the key carries the unit (e.g. "f0_hz"). NaN = undefined.
    virtual void scalar(const std::string& key, double value) = 0;
    /// A per-cell field (one value per cell) for averages.vtu; the name carries the unit.
    virtual void cell_field(const std::string& name, const std::vector<double>& values) = 0;
    /// The run's folder, where a postprocessor may write a file of its own at finish() (e.g.
    /// sound.wav); empty when there is none (unit tests, summaries captured in memory). ABI 2.1.
    virtual std::string output_folder() const { return {}; }
};

class Postprocessor {
public:
    virtual ~Postprocessor();
    /// Resolve the signals and contact blocks it reads; throws vfsim::Error (see RunSetup).
    virtual void setup(const RunSetup& s) { (void)s; }
    /// Columns added to timeseries.csv (names with units); default none.
    virtual std::vector<std::string> columns() const { return {}; }
    /// Called for step 0 and after every step; `row` holds columns().size() values to fill.
    virtual void observe(const StepView& s, double* row) = 0;
    /// End of a completed run.
    virtual void finish(Results& r) = 0;

    /// Checkpoint support (`vfsim run --checkpoint-every N`, `--restart`). A restarted run
    /// does not replay the steps before the checkpoint, so whatever observe() accumulated
    /// (sums, extrema, peak lists, running averages …) must travel in the checkpoint:
    /// save_state() returns it as opaque bytes (any encoding; the kernel stores them with
    /// their length), and load_state() gets exactly those bytes back in a new process, on a
    /// freshly created object with the same parameters, before the next observe().
    ///
    /// A postprocessor that keeps anything between observe() calls MUST implement both, and
    /// for a restart to be bitwise identical to an uninterrupted run it must store doubles
    /// exactly (their bytes, or 17 significant digits). The defaults suit a stateless one.
    virtual std::string save_state() const { return {}; }
    virtual void load_state(const std::string& state) { (void)state; }
};

}  // namespace vfsim
