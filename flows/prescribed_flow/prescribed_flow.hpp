#pragma once
/// @file prescribed_flow.hpp
/// A glottal flow rate given as a function of time, published as a signal: the source of a
/// tract-only run (inputs/decks/tract_pulse.toml). It loads no surface and has no state.
///
/// q(t) (m²/s per unit depth, as the Bernoulli flows publish it) with t the level's time:
///   pulse:      q = q_peak sin²(π (t − t0)/T_p)  for t0 ≤ t ≤ t0 + T_p, else 0 (one smooth pulse)
///   rosenberg:  a train at f0 of Rosenberg's (1971) type-C pulse, with the period T = 1/f0, the
///               opening time T_o = OQ·T·SQ/(1+SQ) and the closing time T_c = OQ·T/(1+SQ)
///               (OQ open quotient, SQ speed quotient T_o/T_c); τ = (t − t0) mod T:
///                 q = q_peak · ½(1 − cos(πτ/T_o))            0 ≤ τ < T_o
///                 q = q_peak · cos(π(τ − T_o)/(2T_c))         T_o ≤ τ < T_o + T_c
///                 q = 0                                       otherwise (closed phase)
/// Signal: prescribed_flow_rate_m2_s.
#include <string>

#include <vfsim/coupling.hpp>

namespace vfsim::laws {

enum class FlowShape { pulse, rosenberg };

struct PrescribedFlowParameters {
    FlowShape shape = FlowShape::pulse;
    double q_peak = 0.01;        ///< m²/s
    double t0 = 0;               ///< s, start of the pulse / train
    double pulse_width = 1e-3;   ///< T_p (s), pulse
    double f0 = 120;             ///< Hz, rosenberg
    double open_quotient = 0.6;  ///< OQ, (0, 1]
    double speed_quotient = 2;   ///< SQ = T_o/T_c, > 0
};

/// q(t) of the file comment (m²/s).
double prescribed_flow_rate(const PrescribedFlowParameters& p, double t);

class PrescribedFlow final : public Coupling {
public:
    explicit PrescribedFlow(const PrescribedFlowParameters& p);
    SignalList signals() const override {
        return {{"prescribed_flow_rate_m2_s", "m^2/s", "prescribed glottal flow rate per unit depth q(t)"}};
    }
    bool loads_surface() const override { return false; }
    void setup(const CouplingSurface&, Results&) override {}
    Status start(const CouplingStep& in, CouplingOutput& out) noexcept override;
    Status evaluate(const CouplingStep& in, CouplingOutput& out) noexcept override;

private:
    PrescribedFlowParameters par_;
};

}  // namespace vfsim::laws
