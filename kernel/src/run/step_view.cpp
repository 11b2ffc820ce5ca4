#include "run/step_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfsim {

SystemStepView::SystemStepView(const System& sys, const std::vector<int>& chain, const ContactTerm* contact,
                               double y_mid, int total_steps, double dt)
    : sys_(sys), chain_(chain), contact_(contact), y_mid_(y_mid), total_(total_steps), dt_(dt) {}

void SystemStepView::set_level(int step, double t, const Vector& u, const Vector& v, double q) {
    step_ = step, t_ = t, u_ = &u, v_ = &v, q_ = q;
}

CellNodes SystemStepView::cell_nodes(int c) const {
    CellNodes cn;
    cn.n = sys_.mesh().nodes_per_cell();
    for (int k = 0; k < cn.n; ++k) cn.node[k] = sys_.mesh().cells[c][k];
    return cn;
}

const std::string& SystemStepView::cell_region(int c) const { return sys_.regions()[sys_.cell_region()[c]].name; }

Mat3 SystemStepView::elastic_cauchy_stress(int c) const {
    const Region& r = sys_.regions()[sys_.cell_region()[c]];
    StressPoint p;
    p.F = sys_.deformation_gradient(c, *u_);
    Mat3 S;
    if (r.material->stress(p, S, nullptr) != Status::ok) return Mat3::Constant(NAN);
    return p.F * S * p.F.transpose() / p.F.determinant();
}

Mat3 SystemStepView::viscous_stress(int c) const {
    const Region& r = sys_.regions()[sys_.cell_region()[c]];
    Mat3 sv = Mat3::Zero();
    if (r.viscosity && r.viscosity->stress(sys_.strain_rate(c, *v_), sv, nullptr) != Status::ok) return Mat3::Constant(NAN);
    return sv;
}

double SystemStepView::density(int c) const { return sys_.regions()[sys_.cell_region()[c]].density; }

double SystemStepView::glottal_width() const {
    double w = std::numeric_limits<double>::infinity();
    for (int n : chain_) w = std::min(w, 2 * (y_mid_ - (sys_.mesh().nodes[n].y() + (*u_)[sys_.dofs().dof(n, 1)])));
    return chain_.empty() ? NAN : w;
}

int SystemStepView::num_contact_facets() const { return contact_ ? static_cast<int>(contact_->facets.size()) : 0; }

double SystemStepView::contact_pressure(int n) const {
    if (!std::isfinite(contact_->plane)) return 0.0;
    const Vec3 x = sys_.mesh().nodes[n] + displacement(n);
    double p = 0, dp = 0;
    contact_->law->pressure(x.dot(contact_->normal) - contact_->plane, p, dp);
    return p;
}

ContactFacet SystemStepView::contact_facet(int i) const {
    const OrientedFacet& of = sys_.facets()[contact_->facets[i]];
    ContactFacet f;
    f.a = of.a, f.b = of.b, f.cell = of.cell, f.length = of.measure;
    f.pressure_a = contact_pressure(of.a);
    f.pressure_b = contact_pressure(of.b);
    return f;
}

}  // namespace vfsim
