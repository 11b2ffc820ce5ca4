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
///
/// A load that answers the flow at once (a vocal tract: p_sup = P_b + Z q, with P_b known from
/// the tract's previous level and Z its input impedance per unit depth) is solved implicitly
/// with `p_sup_impedance_from = "<signal of Z>"` and `p_sup_from = "<signal of P_b>"`: for a
/// pressure-driven flow q = sign(Δ₀)·κ|Δ₀|^½ with Δ₀ = p_sub − p_sup and κ = √(2/ρ)·A_sep fixed
/// by the geometry, so the root of q = q_B(P_b + Z q) is closed-form (physics-spec-models §3.6):
///     q₀ = q_B(P_b),   a = Z q₀² / (2|p_sub − P_b|),   q = q₀|q₀| / (a + √(a² + q₀²))
/// and the flow is then evaluated once more at p_sup = P_b + Z q (its q equals this root to
/// round-off). Without it a narrow epilarynx makes the one-level lag of `p_sup_from` alone
/// unstable (the loop gain Z A_sep²/(ρ q) is well above 1 for the M5 fold and Story's tract).
///
/// At the static level (step 0) the flow publishes the glottal width and q = 0 and applies no
/// pressure (the explicit scheme's p⁰ = 0).
#include <cmath>
#include <cstddef>
#include <new>
#include <ostream>
#include <string>
#include <vector>

#include <vfsim/coupling.hpp>
#include <vfsim/error.hpp>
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

/// Parameter checks shared by the flows' constructors: each appends "key = value unit must be
/// finite[ and > 0 | and >= 1]. " to `why` when the value fails (the flow throws the lot).
inline void require_finite(std::ostream& why, const char* key, double v, const char* unit) {
    if (!std::isfinite(v)) why << key << " = " << v << " " << unit << " must be finite. ";
}
inline void require_positive(std::ostream& why, const char* key, double v, const char* unit) {
    if (!(v > 0) || !std::isfinite(v)) why << key << " = " << v << " " << unit << " must be finite and > 0. ";
}
/// r_sep (1): the separation area ratio A_sep/A_min.
inline void require_separation_ratio(std::ostream& why, double r_sep) {
    if (!(r_sep >= 1) || !std::isfinite(r_sep)) why << "r_sep = " << r_sep << " must be finite and >= 1. ";
}

/// Declares p_sup_from in a flow's ParamList.
inline void declare_p_sup_source(ParamList& p) {
    p.string("p_sup_from",
             "signal of another coupling that gives p_sup at every step (e.g. a vocal tract's "
             "pressure); empty: the constant p_sup")
        .fallback(std::string());
}

/// Declares p_sup_impedance_from (the implicit tract load of the file comment).
inline void declare_p_sup_impedance_source(ParamList& p) {
    p.string("p_sup_impedance_from",
             "signal of another coupling giving an impedance Z (Pa·s/m², per unit depth) so that "
             "p_sup = (signal p_sup_from) + Z·q, solved implicitly (a vocal tract: tract_impedance_pa_s_m2); "
             "empty: p_sup is the p_sup_from signal (or the constant) alone")
        .fallback(std::string());
}

class BernoulliFlow : public Coupling {
public:
    BernoulliFlow(const ChannelParameters& channel, std::string p_sup_from, std::string law,
                  std::string p_sup_impedance_from = {})
        : channel_(channel),
          p_sup_from_(std::move(p_sup_from)),
          impedance_from_(std::move(p_sup_impedance_from)),
          law_(std::move(law)) {}

    SignalList signals() const override {
        return {{"glottal_width_m", "m", "unclamped glottal width min 2(Y_mid − y)"},
                {"flow_rate_m2_s", "m^2/s", "glottal flow rate per unit depth q"}};
    }
    SignalList constants() const override { return SymmetricChannel::constants(); }
    std::vector<std::string> input_signals() const override {
        std::vector<std::string> in;
        if (!p_sup_from_.empty()) in.push_back(p_sup_from_);
        if (!impedance_from_.empty()) in.push_back(impedance_from_);
        return in;
    }
    SurfaceOrder surface_order() const override { return SurfaceOrder::chain; }

    /// The channel (Y_mid, Y_c, A_lb, the prephonatory gap into r), then setup_separation().
    void setup(const CouplingSurface& s, Results& r) override {
        if (!impedance_from_.empty() && p_sup_from_.empty())
            throw Error(law_ + ": p_sup_impedance_from = \"" + impedance_from_ +
                        "\" needs p_sup_from (the pressure P_b the impedance's term Z·q is added to)");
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
        Status st = solve(*in.x, p_sup, work_);
        if (st != Status::ok) return st;
        if (!impedance_from_.empty()) {
            const double Z = in.inputs[1], q0 = work_.q, dp = std::abs(p_sub_ - p_sup);
            if (!std::isfinite(Z) || Z < 0) return Status::inadmissible;
            double q = 0;
            if (q0 != 0 && dp > 0) {
                const double a = Z * q0 * q0 / (2 * dp);
                q = q0 * std::abs(q0) / (a + std::sqrt(a * a + q0 * q0));
            }
            st = solve(*in.x, p_sup + Z * q, work_);
            if (st != Status::ok) return st;
        }
        for (std::size_t i = 0; i < work_.p.size() && i < out.pressure.size(); ++i) out.pressure[i] = work_.p[i];
        out.signals[0] = channel_.width(*in.x);
        out.signals[1] = work_.q;
        return Status::ok;
    }

    /// The derivative of the file comment (two separation rules of the hard minimum), for the
    /// flows whose pressures are of that form to return as their PressureDerivative (the
    /// smooth-minimum and the flow-driven flows are not, and do not offer one).
    Status hard_minimum_derivative(const CouplingStep& in, std::vector<PressureSensitivity>& out) noexcept {
        // With the implicit impedance load p_sup depends on the positions through q: not this
        // derivative (the analysis reads none from a coupling with input signals anyway).
        if (!impedance_from_.empty()) return Status::failed;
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
    /// p_sub (Pa), which the implicit impedance load needs (Δ₀ = p_sub − P_b).
    void set_subglottal_pressure(double p_sub) { p_sub_ = p_sub; }
    bool ready() const { return ready_; }

    SymmetricChannel channel_;

private:
    std::string p_sup_from_;
    std::string impedance_from_;
    std::string law_;
    double p_sup_ = 0;
    double p_sub_ = 0;
    bool ready_ = false;
    FlowSolution work_;  ///< sized at the first evaluation, reused
};

}  // namespace vfsim::laws
