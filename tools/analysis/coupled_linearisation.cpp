#include "analysis/coupled_linearisation.hpp"

#include <vfsim/error.hpp>

#include "analysis/coupled_static.hpp"

namespace vfsim::analysis {

CoupledLinearisation linearise_coupled(Model& m, const Vector& u0) {
    System& sys = *m.system;
    CoupledLinearisation L;
    std::string why;
    SparseMatrix Kc;
    if (!coupled_jacobian(m, u0, Kc, why)) throw Error("the coupled tangent could not be assembled: " + why);
    // Contact: the last assembly (with contact) left each block's nodal pressures.
    for (const ContactTerm& c : sys.contacts()) {
        double p_max = 0;
        for (int n : c.nodes) p_max = std::max(p_max, c.nodal_pressure[n]);
        if (p_max > 0)
            throw Error("the flow-loaded equilibrium is in contact (block '" + c.name + "', contact pressure up to " +
                        std::to_string(p_max) +
                        " Pa): the linear stability analysis excludes contact; lower p_sub or open the glottis");
    }
    std::vector<int> reduced(sys.num_dofs(), -1);
    for (int d = 0; d < sys.num_dofs(); ++d)
        if (!sys.constrained()[d]) {
            reduced[d] = static_cast<int>(L.free_dofs.size());
            L.free_dofs.push_back(d);
        }
    // C = ∂R/∂u̇ at u̇ = 0: the tangent with c_v = 1 minus the one with c_v = 0 (elastic only).
    const Vector zero = Vector::Zero(sys.num_dofs());
    SparseMatrix J1 = sys.pattern(), J0 = sys.pattern();
    Vector R;
    AssemblyRequest q;
    q.u = &u0;
    q.v = &zero;
    q.with_pressure = false;
    q.with_contact = false;
    q.c_v = 1.0;
    if (!sys.assemble(q, R, &J1).ok()) throw Error("the viscous tangent could not be assembled");
    q.c_v = 0.0;
    if (!sys.assemble(q, R, &J0).ok()) throw Error("the viscous tangent could not be assembled");
    L.K = restrict_matrix(Kc, L.free_dofs, reduced);
    L.C = restrict_matrix(SparseMatrix(J1 - J0), L.free_dofs, reduced);
    L.M = restrict_matrix(sys.mass(), L.free_dofs, reduced);
    // The pressures p(u0) stay on the System (coupled_jacobian re-applied them).
    return L;
}

}  // namespace vfsim::analysis
