#include "run/couplings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <vfsim/error.hpp>

#include "run/surface_chain.hpp"

namespace vfsim {

namespace {

/// Current position of node n for displacement u (m).
Vec3 position(const System& sys, const Vector& u, int n) { return sys.mesh().nodes[n] + sys.dofs().node_vector(u, n); }

Vec3 reference(const System& sys, int n) { return sys.mesh().nodes[n]; }

/// The surface nodes of a facet group in the order the coupling asks for.
std::vector<int> surface_nodes(const System& sys, const CouplingBlock& b) {
    if (b.law->surface_order() == SurfaceOrder::chain) {
        if (sys.dim() != 2)
            throw Error(b.context +
                        " asks for its surface as a chain of nodes, which only a 2D mesh has; the mesh is " +
                        std::to_string(sys.dim()) + "D");
        return order_surface_chain(sys.mesh(), sys.facets(), b.facets, b.group);
    }
    std::vector<int> nodes;
    for (int f : b.facets)
        for (int i = 0; i < sys.dim(); ++i) nodes.push_back(sys.facets()[f].nodes()[i]);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
}

}  // namespace

void Couplings::add(const System& sys, CouplingBlock b, SignalBus& bus, SignalBus& constants) {
    b.surface.nodes = surface_nodes(sys, b);
    for (const SignalSpec& s : b.law->signals()) b.outputs.push_back(bus.publish(s, b.context));
    for (const SignalSpec& s : b.law->constants()) constants.publish(s, b.context);
    b.out_values.assign(b.outputs.size(), 0.0);
    b.out.signals = b.out_values.data();
    blocks_.push_back(std::move(b));
}

void Couplings::resolve_inputs(const SignalBus& bus, int k) {
    CouplingBlock& b = blocks_[k];
    b.inputs.clear();
    for (const std::string& name : b.law->input_signals()) b.inputs.push_back(bus.resolve(name, b.context));
    b.in_values.assign(b.inputs.size(), 0.0);
}

void Couplings::gather_positions(const System& sys, const Vector& u, CouplingBlock& b) const {
    for (size_t i = 0; i < b.surface.nodes.size(); ++i) b.x[i] = position(sys, u, b.surface.nodes[i]);
}

void Couplings::setup(System& sys, const Vector& u, double dt, Results& summary, SignalBus& constants) {
    const Mesh& msh = sys.mesh();
    Vec3 max_ref = Vec3::Constant(-std::numeric_limits<double>::infinity()), max_static = max_ref;
    for (int n = 0; n < static_cast<int>(msh.nodes.size()); ++n) {
        max_ref = max_ref.cwiseMax(reference(sys, n));
        max_static = max_static.cwiseMax(position(sys, u, n));
    }
    for (CouplingBlock& b : blocks_) {
        CouplingSurface& s = b.surface;
        s.group = b.group;
        s.dim = sys.dim();
        s.reference.clear(), s.static_position.clear(), s.named_points.clear();
        for (int n : s.nodes) {
            s.reference.push_back(reference(sys, n));
            s.static_position.push_back(position(sys, u, n));
        }
        for (const PhysicalGroup& g : msh.groups)
            if (g.dim == 0)
                for (int p : msh.points_of(g.name)) {
                    auto it = std::find(s.nodes.begin(), s.nodes.end(), msh.points[p]);
                    if (it != s.nodes.end())
                        s.named_points.emplace_back(g.name, static_cast<int>(it - s.nodes.begin()));
                }
        s.body_max_reference = max_ref;
        s.body_max_static = max_static;
        s.dt = dt;
        // The coupling's static scalars go to the summary; its declared constants also to the
        // constants bus, where other blocks (a contact plane) find them.
        struct Capture final : Results {
            Results& summary;
            std::vector<std::pair<std::string, double>> scalars;
            explicit Capture(Results& r) : summary(r) {}
            void scalar(const std::string& key, double value) override {
                summary.scalar(key, value);
                scalars.emplace_back(key, value);
            }
            void cell_field(const std::string& name, const std::vector<double>& values) override {
                summary.cell_field(name, values);
            }
        } capture(summary);
        try {
            b.law->setup(s, capture);
        } catch (const Error& e) {
            throw Error(b.context + ": " + e.what());
        }
        for (const SignalSpec& c : b.law->constants()) {
            auto it = std::find_if(capture.scalars.begin(), capture.scalars.end(),
                                   [&](const auto& kv) { return kv.first == c.name; });
            if (it == capture.scalars.end())
                throw Error(b.context + ": the coupling declares the constant '" + c.name +
                            "' but its setup() did not write it (a plugin defect)");
            constants.set(constants.find(c.name), it->second);
        }
        b.x.assign(s.nodes.size(), Vec3::Zero());
        b.out.pressure.assign(s.nodes.size(), 0.0);
    }
}

bool Couplings::start(const System& sys, const Vector& u, double t, SignalBus& bus, std::string& why) {
    for (CouplingBlock& b : blocks_) {
        gather_positions(sys, u, b);
        for (size_t k = 0; k < b.inputs.size(); ++k) b.in_values[k] = bus.value(b.inputs[k]);
        CouplingStep in;
        in.step = 0, in.t = t, in.dt = 0, in.x = &b.x, in.inputs = b.in_values.data();
        if (const Status st = b.law->start(in, b.out); st != Status::ok) {
            why = b.context + " failed at the static level: " + to_string(st);
            return false;
        }
        for (size_t k = 0; k < b.outputs.size(); ++k) bus.set(b.outputs[k], b.out_values[k]);
    }
    return true;
}

bool Couplings::evaluate(const System& sys, const Vector& u, int step, double t, double dt, SignalBus& bus,
                         std::string& why) {
    bus_before_ = bus.values();
    for (size_t i = 0; i < blocks_.size(); ++i) {
        CouplingBlock& b = blocks_[i];
        gather_positions(sys, u, b);
        for (size_t k = 0; k < b.inputs.size(); ++k) b.in_values[k] = bus.value(b.inputs[k]);
        CouplingStep in;
        in.step = step, in.t = t, in.dt = dt, in.x = &b.x, in.inputs = b.in_values.data();
        const Status st = b.law->evaluate(in, b.out);
        std::size_t bad = b.out.pressure.size();  // the first node whose pressure is not finite
        for (std::size_t k = 0; k < b.out.pressure.size() && bad == b.out.pressure.size(); ++k)
            if (!std::isfinite(b.out.pressure[k])) bad = k;
        if (st != Status::ok || bad < b.out.pressure.size()) {
            for (size_t j = 0; j <= i; ++j) blocks_[j].law->discard();
            bus.restore(bus_before_);
            why = b.context + " on facets " + b.group + " failed: " +
                  (st != Status::ok ? to_string(st)
                                    : "the pressure at node " + std::to_string(b.surface.nodes[bad] + 1) +
                                          " (surface node " + std::to_string(bad + 1) + ") is not finite");
            return false;
        }
        for (size_t k = 0; k < b.outputs.size(); ++k) bus.set(b.outputs[k], b.out_values[k]);
    }
    return true;
}

void Couplings::commit(System& sys) {
    for (CouplingBlock& b : blocks_) {
        b.law->commit();
        if (b.pressure_term < 0) continue;
        auto& p = sys.pressures()[b.pressure_term].nodal_pressure;
        for (size_t i = 0; i < b.surface.nodes.size(); ++i) p[b.surface.nodes[i]] = b.out.pressure[i];
    }
}

bool Couplings::has_pressure_derivative(int k) const {
    return dynamic_cast<const PressureDerivative*>(blocks_[k].law.get()) != nullptr;
}

bool Couplings::pressure_derivative(const System& sys, const Vector& u, int k, const SignalBus& bus,
                                    std::vector<PressureSensitivity>& out, std::string& why) {
    CouplingBlock& b = blocks_[k];
    auto* d = dynamic_cast<PressureDerivative*>(b.law.get());
    if (!d) {
        why = b.context + " has no pressure derivative (vfsim::PressureDerivative)";
        return false;
    }
    gather_positions(sys, u, b);
    for (size_t i = 0; i < b.inputs.size(); ++i) b.in_values[i] = bus.value(b.inputs[i]);
    CouplingStep in;
    in.step = 1, in.t = 0, in.dt = 0, in.x = &b.x, in.inputs = b.in_values.data();
    const Status st = d->pressure_derivative(in, out);
    const int n = static_cast<int>(b.surface.nodes.size());
    for (const PressureSensitivity& e : out)
        if (st == Status::ok && (e.node < 0 || e.node >= n || e.wrt < 0 || e.wrt >= n || e.component < 0 ||
                                 e.component >= sys.dim() || !std::isfinite(e.value))) {
            why = b.context + " on facets " + b.group + ": its pressure derivative has an entry (node " +
                  std::to_string(e.node) + ", wrt " + std::to_string(e.wrt) + ", component " +
                  std::to_string(e.component) + ") outside the surface or not finite (a plugin defect)";
            return false;
        }
    if (st != Status::ok) {
        why = b.context + " on facets " + b.group + ": its pressure derivative failed: " + to_string(st);
        return false;
    }
    return true;
}

std::vector<std::string> Couplings::save_states() const {
    std::vector<std::string> out;
    for (const CouplingBlock& b : blocks_) out.push_back(b.law->save_state());
    return out;
}

void Couplings::load_states(const std::vector<std::string>& states) {
    if (states.size() != blocks_.size())
        throw Error("the checkpoint holds the state of " + std::to_string(states.size()) +
                    " couplings, but the deck has " + std::to_string(blocks_.size()));
    for (size_t i = 0; i < blocks_.size(); ++i) {
        try {
            blocks_[i].law->load_state(states[i]);
        } catch (const Error& e) {
            throw Error(blocks_[i].context + ": cannot load its checkpoint state: " + e.what());
        }
    }
}

}  // namespace vfsim
