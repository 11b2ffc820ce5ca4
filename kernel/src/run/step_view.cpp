#include "run/step_view.hpp"

#include <cmath>

namespace vfsim {

SystemStepView::SystemStepView(const System& sys, const SignalBus& signals, const ContactBlocks& contacts,
                               int total_steps, double dt)
    : sys_(sys), signals_(signals), contacts_(contacts), total_(total_steps), dt_(dt) {}

void SystemStepView::set_level(int step, double t, const Vector& u, const Vector& v) {
    step_ = step, t_ = t, u_ = &u, v_ = &v;
}

CellNodes SystemStepView::cell_nodes(int c) const {
    CellNodes cn;
    cn.n = sys_.mesh().nodes_per_cell();
    for (int k = 0; k < cn.n; ++k) cn.node[k] = sys_.mesh().cells[c][k];
    return cn;
}

const std::string& SystemStepView::cell_region(int c) const { return sys_.regions()[sys_.cell_region()[c]].name; }

Mat3 SystemStepView::elastic_cauchy_stress(int c) const {
    StressPoint p;
    p.F = sys_.deformation_gradient(c, *u_);
    if (const int h = sys_.history_offset(c); h >= 0) {  // the committed history of the level
        if (history_scratch_.size() != sys_.history().size()) history_scratch_.resize(sys_.history().size());
        p.history = sys_.history().data() + h;
        p.history_new = history_scratch_.data() + h;
    }
    Mat3 S;
    if (sys_.material(c).stress(p, S, nullptr) != Status::ok) return Mat3::Constant(NAN);
    return p.F * S * p.F.transpose() / p.F.determinant();
}

Mat3 SystemStepView::viscous_stress(int c) const {
    const Region& r = sys_.regions()[sys_.cell_region()[c]];
    Mat3 sv = Mat3::Zero();
    if (r.viscosity && r.viscosity->stress(sys_.strain_rate(c, *v_), sv, nullptr) != Status::ok)
        return Mat3::Constant(NAN);
    return sv;
}

double SystemStepView::density(int c) const { return sys_.density(c); }

int SystemStepView::num_contact_facets(int k) const {
    return static_cast<int>(sys_.contacts()[contacts_.blocks()[k].term].facets.size());
}

ContactFacet SystemStepView::contact_facet(int k, int i) const {
    const OrientedFacet& of = sys_.facets()[sys_.contacts()[contacts_.blocks()[k].term].facets[i]];
    ContactFacet f;
    f.a = of.a, f.b = of.b, f.cell = of.cell, f.length = of.measure;
    f.pressure_a = contacts_.pressure(sys_, k, of.a, *u_);
    f.pressure_b = contacts_.pressure(sys_, k, of.b, *u_);
    return f;
}

}  // namespace vfsim
