// Plugin entry point of prescribed_flow: a glottal flow rate q(t) as a signal (prescribed_flow.hpp).
#include <vfsim/plugin.hpp>

#include "prescribed_flow.hpp"

namespace {

vfsim::ParamList prescribed_flow_params() {
    vfsim::ParamList p;
    p.string("shape", "pulse (one sin² pulse) or rosenberg (a pulse train at f0)")
        .fallback(std::string("pulse"))
        .one_of({"pulse", "rosenberg"});
    p.real("q_peak", "m^2/s", "peak flow rate per unit depth").fallback(0.01);
    p.real("t0", "s", "start time").fallback(0.0);
    p.real("pulse_width", "s", "duration T_p of the pulse").fallback(1e-3).positive();
    p.real("f0", "Hz", "rate of the Rosenberg train").fallback(120.0).positive();
    p.real("open_quotient", "1", "open quotient OQ of the Rosenberg pulse").fallback(0.6).range(1e-3, 1.0);
    p.real("speed_quotient", "1", "speed quotient SQ = T_open/T_close of the Rosenberg pulse").fallback(2.0).positive();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Coupling>("prescribed_flow", "glottal flow rate prescribed in time, as a signal (loads no surface)",
                           prescribed_flow_params(), [](const vfsim::ParamValues& v) {
                               vfsim::laws::PrescribedFlowParameters p;
                               p.shape = v.string("shape") == "rosenberg" ? vfsim::laws::FlowShape::rosenberg
                                                                          : vfsim::laws::FlowShape::pulse;
                               p.q_peak = v.real("q_peak");
                               p.t0 = v.real("t0");
                               p.pulse_width = v.real("pulse_width");
                               p.f0 = v.real("f0");
                               p.open_quotient = v.real("open_quotient");
                               p.speed_quotient = v.real("speed_quotient");
                               return std::make_unique<vfsim::laws::PrescribedFlow>(p);
                           });
}

}  // namespace

VFSIM_PLUGIN("prescribed_flow", "1.0.0", register_all)
