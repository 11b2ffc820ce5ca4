#pragma once
// Access to the tables of a deck with messages that name the place (file:line:col), and the
// creation of a plugin from its `type = "..."` table.
#include <memory>
#include <string>
#include <vector>

#include <vfsim/error.hpp>
#include <vfsim/registry.hpp>

#include "input/deck.hpp"

namespace vfsim {

/// The table `parent.key`, or null when absent; throws if it is not a table.
toml::table* table_at(const Deck& deck, toml::table& parent, const std::string& key, const std::string& context);
/// The tables of `[[key]]` (or the one `[key]`); empty when absent.
std::vector<toml::table*> tables_at(const Deck& deck, toml::table& parent, const std::string& key);
/// Section table, created empty when absent (so defaults apply and are written to the resolved deck).
toml::table& section(const Deck& deck, toml::table& root, const std::string& key);
/// The registry entry named by `type = "..."` of a plugin table (lists the valid types).
const TypeEntry& plugin_entry(const Deck& deck, const Registry& reg, toml::table& t, Kind kind,
                              const std::string& context);
/// Run fn(); an Error it throws gets the place of node n in front.
template <class Fn>
auto at_node(const Deck& deck, const toml::node& n, Fn&& fn) {
    try {
        return fn();
    } catch (const Error& e) {
        throw Error(deck.where(n) + ": " + e.what());
    }
}

/// Validate a plugin table against its type's declarations (plus `extra` kernel keys) and
/// build the instance.
template <class T>
std::shared_ptr<T> make_plugin(const Deck& deck, const Registry& reg, toml::table& t, const std::string& context,
                               const std::vector<std::string>& extra = {}) {
    const TypeEntry& e = plugin_entry(deck, reg, t, KindOf<T>::value, context);
    std::vector<std::string> keys = extra;
    keys.push_back("type");
    ParamValues v = deck.validate(t, e.params, context + " (" + e.name + ")", keys);
    try {
        return reg.create<T>(e.name, v);
    } catch (const Error& err) {
        throw Error(deck.where(t) + ": " + context + " (" + e.name + "): " + err.what());
    }
}

/// "%.6g" of x.
std::string fmt(double x, int digits = 6);

}  // namespace vfsim
