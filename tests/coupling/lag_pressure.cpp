// A stateful test coupling (kernel-2 must show 5): a first-order lag of another plugin's
// signal, as the simplest stand-in for a vocal tract. With the input u (e.g. the flow rate q,
// m²/s), the gain k (Pa per unit of u) and the time constant τ (s), at every accepted level
//
//     y_{n+1} = y_n + (Δt/τ) (k u_{n+1} − y_n),     y_0 = 0          (Pa)
//
// published as the signal `lag_pressure_pa`; a Bernoulli flow can take it as its p_sup
// (`p_sup_from`), which chains the two couplings both ways. The state y is committed on an
// accepted step only and travels in checkpoints. `fail_at_step = N` makes the first evaluation
// of level N fail AFTER it has written its trial state — a kernel that committed a failed
// trial would advance y twice, which the test (check_stateful_coupling.py) detects from the
// time series.
#include <cstring>
#include <string>

#include <vfsim/coupling.hpp>
#include <vfsim/error.hpp>
#include <vfsim/plugin.hpp>

namespace {

class LagPressure final : public vfsim::Coupling {
public:
    LagPressure(std::string input, double k, double tau, int fail_at_step)
        : input_(std::move(input)), k_(k), tau_(tau), fail_at_(fail_at_step) {}

    vfsim::SignalList signals() const override {
        return {{"lag_pressure_pa", "Pa", "first-order lag y of k times the input signal"}};
    }
    std::vector<std::string> input_signals() const override { return {input_}; }
    bool loads_surface() const override { return false; }

    void setup(const vfsim::CouplingSurface&, vfsim::Results&) override {}
    vfsim::Status start(const vfsim::CouplingStep&, vfsim::CouplingOutput& out) noexcept override {
        out.signals[0] = y_;
        return vfsim::Status::ok;
    }
    vfsim::Status evaluate(const vfsim::CouplingStep& in, vfsim::CouplingOutput& out) noexcept override {
        trial_ = y_ + in.dt / tau_ * (k_ * in.inputs[0] - y_);
        if (in.step == fail_at_ && !failed_once_) {
            failed_once_ = true;  // a test switch, deliberately not part of the state
            return vfsim::Status::failed;
        }
        out.signals[0] = trial_;
        return vfsim::Status::ok;
    }
    void commit() noexcept override { y_ = trial_; }
    void discard() noexcept override { trial_ = y_; }

    std::string save_state() const override { return std::string(reinterpret_cast<const char*>(&y_), sizeof y_); }
    void load_state(const std::string& s) override {
        if (s.size() != sizeof y_)
            throw vfsim::Error("test_lag_pressure: a state of " + std::to_string(s.size()) + " bytes");
        std::memcpy(&y_, s.data(), sizeof y_);
        trial_ = y_;
    }

private:
    std::string input_;
    double k_, tau_;
    int fail_at_;
    double y_ = 0, trial_ = 0;
    bool failed_once_ = false;
};

vfsim::ParamList params() {
    vfsim::ParamList p;
    p.string("input", "the signal that is lagged").fallback(std::string("flow_rate_m2_s"));
    p.real("k", "Pa/(m^2/s)", "gain k").fallback(1e4);
    p.real("tau", "s", "time constant τ").fallback(1e-3).positive();
    p.integer("fail_at_step", "1", "the first evaluation of this level fails (0: never)")
        .fallback(std::int64_t{0})
        .non_negative();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Coupling>("test_lag_pressure", "first-order lag of a signal (stateful test coupling)", params(),
                           [](const vfsim::ParamValues& v) {
                               return std::make_unique<LagPressure>(v.string("input"), v.real("k"), v.real("tau"),
                                                                    static_cast<int>(v.integer("fail_at_step")));
                           });
}

}  // namespace

VFSIM_PLUGIN("test_lag_pressure", "1.0.0", register_all)
