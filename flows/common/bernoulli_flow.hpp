#pragma once
/// @file bernoulli_flow.hpp
/// What the quasi-steady Bernoulli flows share as couplings (vfsim/coupling.hpp): the
/// symmetric channel (channel.hpp), the signals glottal_width_m (unclamped, m) and
/// flow_rate_m2_s (q, m²/s per unit depth), the supraglottal pressure as a constant or as a
/// signal of another coupling (`p_sup_from`, e.g. a vocal tract's), and no state: (q, p) is an
/// explicit function of the current surface positions. A derived flow supplies the separation
/// rule, solve().
///
/// Derivative (vfsim::PressureDerivative). Both separation rules give, upstream of the
/// separation node, p_i = p_sub − D/A_i² with D = ½ρq² = |Δp| A_jet² and A_jet ∝ A_k of one
/// node k = i_jet (the minimum, or the effective separation node); downstream p = p_sup. On the
/// piece where k, i_sep and the clamped nodes stay what they are, with A_j' = ∂A_j/∂y_j = −2
/// (0 where the area floor holds):
///
///     ∂p_i/∂y_i = 2 D A_i'/A_i³,   ∂p_i/∂y_k = −2 D A_k'/(A_k A_i²)   (i < i_sep; both at i = k, they cancel)
///
/// and nothing depends on x or z. The derivative holds p_sup (a signal of another coupling) fixed.
/// At the static level (step 0) the flow publishes the glottal width and q = 0 and applies no
/// pressure (the explicit scheme's p⁰ = 0).
#include <cstddef>
#include <new>
#include <string>
#include <vector>

#include <vfsim/coupling.hpp>
#include <vfsim/params.hpp>

#include "channel.hpp"

namespace vfsim::laws {

/// One evaluation of a Bernoulli flow.
struct FlowSolution {
    double q = 0;              ///< flow rate per unit depth (m²/s)
    std::vector<double> p;     ///< nodal pressures (Pa), surface order
    std::vector<double> area;  ///< safe channel widths A_i (m)
    int i_min = -1;            ///< index of the minimum area
    int i_sep = -1;            ///< index of the separation node
    int i_jet = -1;            ///< node whose width sets the jet: A_jet = (a constant) · A_{i_jet}
    double dynamic = 0;        ///< ½ρq² (Pa·m²): p_i = p_sub − dynamic / A_i² upstream of i_sep
};

/// Declares p_sup_from in a flow's ParamList.
inline void declare_p_sup_source(ParamList& p) {
    p.string("p_sup_from",
             "signal of another coupling that gives p_sup at every step (e.g. a vocal tract's "
             "pressure); empty: the constant p_sup")
        .fallback(std::string());
}

class BernoulliFlow : public Coupling, public PressureDerivative {
public:
    BernoulliFlow(const ChannelParameters& channel, std::string p_sup_from, std::string law)
        : channel_(channel), p_sup_from_(std::move(p_sup_from)), law_(std::move(law)) {}

    SignalList signals() const override {
        return {{"glottal_width_m", "m", "unclamped glottal width min 2(Y_mid − y)"},
                {"flow_rate_m2_s", "m^2/s", "glottal flow rate per unit depth q"}};
    }
    SignalList constants() const override { return SymmetricChannel::constants(); }
    std::vector<std::string> input_signals() const override {
        return p_sup_from_.empty() ? std::vector<std::string>{} : std::vector<std::string>{p_sup_from_};
    }
    SurfaceOrder surface_order() const override { return SurfaceOrder::chain; }

    /// The channel (Y_mid, Y_c, A_lb, the prephonatory gap into r), then setup_separation().
    void setup(const CouplingSurface& s, Results& r) override {
        channel_.setup(s, r, law_);
        setup_separation(s);
        ready_ = true;
    }
    Status start(const CouplingStep& in, CouplingOutput& out) noexcept override {
        out.signals[0] = channel_.width(*in.x);
        out.signals[1] = 0.0;
        return Status::ok;
    }
    Status evaluate(const CouplingStep& in, CouplingOutput& out) noexcept override {
        const double p_sup = p_sup_from_.empty() ? p_sup_ : in.inputs[0];
        const Status st = solve(*in.x, p_sup, work_);
        if (st != Status::ok) return st;
        for (std::size_t i = 0; i < work_.p.size() && i < out.pressure.size(); ++i) out.pressure[i] = work_.p[i];
        out.signals[0] = channel_.width(*in.x);
        out.signals[1] = work_.q;
        return Status::ok;
    }

    Status pressure_derivative(const CouplingStep& in, std::vector<PressureSensitivity>& out) noexcept override {
        const double p_sup = p_sup_from_.empty() ? p_sup_ : in.inputs[0];
        const Status st = solve(*in.x, p_sup, work_);
        if (st != Status::ok) return st;
        try {
            out.clear();
            append_derivative(work_, nullptr, out);
        } catch (const std::bad_alloc&) {
            return Status::failed;
        }
        return Status::ok;
    }

    /// Appends ∂p_i/∂y_j (Pa/m, see the file comment) of a solution of solve() to `out`, with the
    /// surface indices mapped through `index` (nullptr: as they are). May throw std::bad_alloc.
    void append_derivative(const FlowSolution& s, const std::vector<int>* index,
                           std::vector<PressureSensitivity>& out) const {
        const auto at = [&](int i) { return index ? (*index)[i] : i; };
        const auto slope = [&](int j) { return s.area[j] > channel_.area_floor() ? -2.0 : 0.0; };  // ∂A_j/∂y_j
        const int k = s.i_jet;
        if (k < 0 || s.dynamic == 0) return;
        const double Ak = s.area[k], dk = slope(k);
        for (int i = 0; i < s.i_sep; ++i) {
            const double Ai2 = s.area[i] * s.area[i];
            const double own = 2 * s.dynamic * slope(i) / (Ai2 * s.area[i]);
            const double jet = -2 * s.dynamic * dk / (Ak * Ai2);
            if (own != 0) out.push_back({at(i), at(i), 1, own});
            if (jet != 0) out.push_back({at(i), at(k), 1, jet});
        }
    }

    /// (q, p) for the surface positions x (m) and the supraglottal pressure p_sup (Pa). Returns
    /// Status::failed before setup() or for a node count that does not match it,
    /// inadmissible for non-finite coordinates. Never throws.
    virtual Status solve(const std::vector<Vec3>& x, double p_sup, FlowSolution& out) const noexcept = 0;
    /// The same with the constant p_sup of the parameters.
    Status solve(const std::vector<Vec3>& x, FlowSolution& out) const noexcept { return solve(x, p_sup_, out); }

    const SymmetricChannel& channel() const { return channel_; }

protected:
    /// Derived flows' set-up (e.g. finding a named separation point); throws vfsim::Error.
    virtual void setup_separation(const CouplingSurface& s) { (void)s; }
    void set_constant_p_sup(double p_sup) { p_sup_ = p_sup; }
    bool ready() const { return ready_; }

    SymmetricChannel channel_;

private:
    std::string p_sup_from_;
    std::string law_;
    double p_sup_ = 0;
    bool ready_ = false;
    FlowSolution work_;  ///< sized at the first evaluation, reused
};

}  // namespace vfsim::laws
