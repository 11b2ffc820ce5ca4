#pragma once
/// @file collision.hpp
/// Contact (collision) measures, physics-spec §7.7, over the window W_A of the reference runs.
///
/// Per sample t_n, over the contact facets f (nodes a, b, reference length L_f in m, nodal
/// contact pressures p_a, p_b in Pa from the contact law):
///
///     F(t)       = Σ_f L_f (p_a + p_b)/2                          contact force (N/m)
///     A_c(t)     = Σ_{f : max(p_a, p_b) > 0} L_f                   contact length (m)
///     P(t)       = F/A_c if F > 0, else 0                          mean contact pressure (Pa)
///     p_c(c, t)  = Σ_{f of cell c} L_f (p_a+p_b)/2 / Σ_{f of cell c} L_f   cell pressure (Pa)
///
/// (a facet counts fully in A_c as soon as one of its nodes penetrates). Over W_A =
/// {n ≥ ⌊N_t/2⌋} (window.hpp; the spec's W_B drops the first of these samples):
///
///     closed_quotient            cq = #{n ∈ W_A : P(t_n) > 0} / #W_A
///     collision_pressure_mean_pa    = [∫_{W_A} P dt / (t_last − t_first)] / cq   (trapezoid rule)
///     collision_pressure_max_pa     = max_{n ∈ W_A, cells c} p_c(c, t_n)
///     contact_length_mean_m         = [mean_{n∈W_A} A_c(t_n)] / cq
///
/// the last three NaN when cq = 0. Cell field (spec Fig. 9):
///
///     contact_pressure_mean_pa(c) = [mean_{n∈W_A} p_c(c, t_n)] / cq_all,
///     cq_all = #{n over ALL N_t samples : A_c(t_n) > 0} / N_t
///
/// (0 on cells without contact facets, and everywhere when cq_all = 0). Memory: a few running
/// sums plus one per contact cell.
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

#include "../common/window.hpp"

namespace vfsim::post {

class Collision final : public Postprocessor {
public:
    /// `contact`: the name of the contact block measured ([contact] name, "contact" by default).
    explicit Collision(std::string contact = "contact");
    /// Resolves the contact block; throws vfsim::Error listing the blocks when it is not one.
    void setup(const RunSetup& s) override;
    void observe(const StepView& s, double* row) override;
    /// Scalars closed_quotient, collision_pressure_mean_pa, collision_pressure_max_pa,
    /// contact_length_mean_m; cell field contact_pressure_mean_pa.
    void finish(Results& r) override;
    /// Checkpoint state: every member observe() accumulates, doubles bit for bit (state.hpp).
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    std::string contact_name_;
    int contact_ = -1;
    int num_cells_ = 0;
    std::vector<int> facet_slot_;             ///< per contact facet: index into the contact cells
    std::vector<int> slot_cell_;              ///< contact cells (cell ids)
    std::vector<double> slot_length_;         ///< Σ L_f of each contact cell (m)
    std::vector<double> slot_force_;          ///< Σ L_f (p_a+p_b)/2 of the current sample (N/m)
    std::vector<double> slot_sum_;            ///< Σ_{n∈W_A} p_c (Pa)
    long samples_all_ = 0, contact_all_ = 0;  ///< N_t so far, #{A_c > 0} over all samples
    long samples_ = 0, closed_ = 0;           ///< #W_A, #{n ∈ W_A : P > 0}
    double length_sum_ = 0;                   ///< Σ_{n∈W_A} A_c (m)
    double max_pressure_ = 0;                 ///< max p_c over W_A (Pa)
    TrapezoidMean pressure_;                  ///< of P(t) over W_A
};

}  // namespace vfsim::post
