#include "run/signal_bus.hpp"

#include <cmath>

#include <vfsim/error.hpp>

#include "input/suggest.hpp"

namespace vfsim {

int SignalBus::publish(const SignalSpec& s, const std::string& by) {
    if (s.name.empty()) throw Error(by + " publishes a " + what_ + " without a name");
    if (const int k = find(s.name); k >= 0)
        throw Error("the " + what_ + " '" + s.name + "' is published twice: by " + by_[k] + " and by " + by +
                    "; give one of the blocks another name");
    specs_.push_back(s);
    by_.push_back(by);
    values_.push_back(NAN);
    return size() - 1;
}

int SignalBus::find(const std::string& name) const {
    for (int k = 0; k < size(); ++k)
        if (specs_[k].name == name) return k;
    return -1;
}

int SignalBus::resolve(const std::string& name, const std::string& who) const {
    if (const int k = find(name); k >= 0) return k;
    std::vector<std::string> names;
    std::string list;
    for (const SignalSpec& s : specs_) {
        names.push_back(s.name);
        list += (list.empty() ? "" : ", ") + s.name;
    }
    const auto close = closest_names(name, names);
    throw Error(who + " reads the " + what_ + " '" + name + "', which no plugin publishes" +
                (close.empty() ? ";" : "; did you mean '" + close.front() + "'?") + " published " + what_ +
                "s: " + (list.empty() ? "(none)" : list));
}

}  // namespace vfsim
