#pragma once
// The kernel's StepView: one time level of a run, evaluated through the System's own law
// objects (so stresses in postprocessing are exactly those of the solve), with the signals of
// the level and the contact blocks' nodal pressures.
//
// The cell stresses of a level are evaluated once, for every cell, at the first request after
// set_level(), and then read from a per-level store (six Voigt components per cell, which the
// bulk calls of ABI 2.4 hand out as they are): von Mises, the viscous dissipation and the
// stress invariants all need σ_v and ε̇ of every cell, so they share one evaluation. Laws with
// the block interface (vfsim/cell_block.hpp) are called once per group of cells with the 3D
// layout (a plane-strain F has F_zz = 1), which returns S_zz as stress() does, or in 2D once
// per group with the plane-strain block and S_zz (PlaneStrainBlock) where the law has it.
#include <vector>

#include <vfsim/cell_block.hpp>
#include <vfsim/postprocessor.hpp>

#include "fem/system.hpp"
#include "run/contacts.hpp"
#include "run/signal_bus.hpp"

namespace vfsim {

class SystemStepView final : public StepView {
public:
    SystemStepView(const System& sys, const SignalBus& signals, const ContactBlocks& contacts, int total_steps,
                   double dt);
    /// Point the view at a level (the vectors must outlive the observe() calls).
    void set_level(int step, double t, const Vector& u, const Vector& v);

    int step() const override { return step_; }
    int total_steps() const override { return total_; }
    double time() const override { return t_; }
    double dt() const override { return dt_; }
    int dim() const override { return sys_.dim(); }
    int num_nodes() const override { return static_cast<int>(sys_.mesh().nodes.size()); }
    int num_cells() const override { return sys_.mesh().num_cells(); }
    Vec3 reference_position(int n) const override { return sys_.mesh().nodes[n]; }
    Vec3 displacement(int n) const override { return sys_.dofs().node_vector(*u_, n); }
    Vec3 velocity(int n) const override { return sys_.dofs().node_vector(*v_, n); }
    CellNodes cell_nodes(int c) const override;
    double cell_measure(int c) const override { return sys_.cell_measure(c); }
    const std::string& cell_region(int c) const override;
    Mat3 deformation_gradient(int c) const override { return sys_.deformation_gradient(c, *u_); }
    Mat3 elastic_cauchy_stress(int c) const override;
    Mat3 viscous_stress(int c) const override;
    Mat3 strain_rate(int c) const override;
    const double* elastic_cauchy_stresses() const override;
    const double* viscous_stresses() const override;
    const double* strain_rates() const override;
    double density(int c) const override;
    double signal(int slot) const override { return signals_.value(slot); }
    int num_contact_facets(int contact) const override;
    ContactFacet contact_facet(int contact, int i) const override;
    double pressure_power() const override { return sys_.pressure_power(*u_, *v_); }

private:
    const System& sys_;
    const SignalBus& signals_;
    const ContactBlocks& contacts_;
    int total_;
    double dt_;
    int step_ = 0;
    double t_ = 0;
    const Vector* u_ = nullptr;
    const Vector* v_ = nullptr;
    mutable std::vector<double> history_scratch_;  ///< where a law with history writes (discarded)

    // Per-level store of the cell stresses (Pa) and strain rates (1/s), filled on demand.
    void evaluate_elastic() const;
    void evaluate_viscous() const;
    void group_cells() const;
    bool plane_strain_elastic(const PlaneStrainBlock& block, bool history, const std::vector<int>& cells) const;
    void block_history(const std::vector<int>& cells, const double*& h, double*& h_new, const int*& offset) const;
    mutable bool elastic_ready_ = false, viscous_ready_ = false;
    mutable std::vector<double> sigma_el_, sigma_v_, rate_;  ///< 6 Voigt components per cell
    struct MaterialGroup {  ///< the cells of one elastic law and its block interfaces (null: none)
        const Material* law;
        const MaterialBlock* block;
        const PlaneStrainBlock* plane_strain;  ///< 2D only, and only with `block`
        std::vector<int> cells;
    };
    struct ViscosityGroup {
        const Viscosity* law;
        const ViscosityBlock* block;
        std::vector<int> cells;
    };
    mutable std::vector<MaterialGroup> material_groups_;
    mutable std::vector<ViscosityGroup> viscosity_groups_;
    mutable std::vector<int> inviscid_cells_;           ///< cells of regions without a viscous law (σ_v = 0)
    mutable std::vector<double> block_in_, block_out_;  ///< flat block arrays (grow only)
    mutable std::vector<int> block_history_;
    // Per contact block (sized by set_level), the nodal pressures (Pa) of the level, filled by
    // the block's first contact_facet() of the level.
    mutable std::vector<std::vector<double>> contact_p_;
    mutable std::vector<char> contact_ready_;
};

}  // namespace vfsim
