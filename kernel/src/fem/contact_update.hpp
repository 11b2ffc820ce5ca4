#pragma once
/// @file contact_update.hpp
/// The contact stiffness of the current iterate added to a reused factorisation ([newton]
/// contact_update = "woodbury"). Where a contact law's slope p_c'(δ) (vfsim/contact.hpp) changes
/// by orders of magnitude as the penetration δ grows, the contact stiffness K_c of the factorised
/// J₀ is soon far off, J₀ stops contracting and modified Newton refactorises every step or two.
/// K_c is known exactly (facet_terms.hpp):
///     K_c[(a,i),(b,k)] = Σ_f |f| m_ab p_c'(δ_b) n_i n_k     (m_ab = 1/3, 1/6 on a line; 1/6, 1/12 on a triangle)
/// so its change since J₀ is a sum of rank-one terms, one per node b whose slope moved:
///     ΔJ = Σ_b c_b w_b v_bᵀ,   c_b = p_c'(δ_b) − p_c'(δ_b)|J₀,   w_b = Σ_f |f| m_ab n at the dofs of a,   v_b = n at b
/// and the Woodbury identity gives (J₀ + W C Vᵀ)⁻¹R = y − Z (I + C VᵀZ)⁻¹ C Vᵀ y with y = J₀⁻¹R and
/// Z = J₀⁻¹W. Each column z_b costs one solve with J₀ and is kept until the next factorisation;
/// the m × m system (m: nodes whose slope changed) is solved densely. Rows of constrained dofs
/// are left out of w_b (the assembly replaces them by identity rows).
///
/// State: the slopes at J₀ (slopes_at_factorisation()), which a restart restores with the
/// factorisation itself, so that a restarted run corrects exactly as the uninterrupted one.
#include <vector>

#include <Eigen/Core>

#include "fem/system.hpp"
#include "solve/newton.hpp"

namespace vfsim {

class ContactUpdate final : public JacobianCorrection {
public:
    /// The contact terms of `sys` (their facets, nodes and normals) as they are now.
    explicit ContactUpdate(System& sys);

    void factorised() noexcept override;
    void correct(KluSolver& solver, Eigen::VectorXd& d) noexcept override;

    /// p_c' (Pa/m) at J₀ of every (contact term, node) pair, in term and node order.
    const std::vector<double>& slopes_at_factorisation() const { return slope0_; }
    /// Restores them (a restart); throws vfsim::Error when the count does not fit the model.
    void set_slopes_at_factorisation(const std::vector<double>& slopes);

private:
    struct Item {
        int term = 0, node = 0;             ///< contact term, mesh node b
        std::vector<int> dofs;              ///< w_b's unconstrained dofs
        std::vector<double> w;              ///< w_b there (m in 2D, m² in 3D)
        int normal_dofs[3] = {-1, -1, -1};  ///< b's dofs, for v_b = n (−1: constrained)
        bool have_z = false;                ///< z_b = J₀⁻¹ w_b is of the current J₀
        Eigen::VectorXd z;
    };
    double slope(const Item& it) const;
    double v_dot(const Item& it, const Eigen::VectorXd& x) const;  ///< v_bᵀ x

    System& sys_;
    std::vector<Item> items_;
    std::vector<double> slope0_;
    // workspace, grown only when more nodes change at once than before
    std::vector<int> active_;
    std::vector<double> c_, g_, a_;
};

}  // namespace vfsim
