#pragma once
// The signals of a run (vfsim/signals.hpp): every published name gets a slot; the values of
// the current level live here, and timeseries columns, postprocessors and coupling inputs
// read them by slot. A second bus of the same type holds the constants fixed at setup.
#include <string>
#include <vector>

#include <vfsim/signals.hpp>

namespace vfsim {

class SignalBus {
public:
    /// `what` names the kind of value in messages ("signal", "constant").
    explicit SignalBus(std::string what) : what_(std::move(what)) {}

    /// A slot for `s`, published by `by` (e.g. "[flow] (<type>)"). Throws
    /// vfsim::Error when the name is already published, naming both publishers.
    int publish(const SignalSpec& s, const std::string& by);
    /// Slot of `name`, or -1.
    int find(const std::string& name) const;
    /// Slot of `name`; throws vfsim::Error "<who> reads the signal 'x', which no plugin
    /// publishes; published signals: a, b" otherwise.
    int resolve(const std::string& name, const std::string& who) const;

    int size() const { return static_cast<int>(specs_.size()); }
    const SignalSpec& spec(int slot) const { return specs_[slot]; }
    const std::string& publisher(int slot) const { return by_[slot]; }
    double value(int slot) const { return values_[slot]; }
    void set(int slot, double v) { values_[slot] = v; }
    const std::vector<double>& values() const { return values_; }
    void restore(const std::vector<double>& values) { values_ = values; }

private:
    std::string what_;
    std::vector<SignalSpec> specs_;
    std::vector<std::string> by_;
    std::vector<double> values_;
};

}  // namespace vfsim
