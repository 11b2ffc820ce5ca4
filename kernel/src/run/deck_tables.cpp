#include "run/deck_tables.hpp"

#include <cstdio>

#include "input/suggest.hpp"

namespace vfsim {

toml::table* table_at(const Deck& deck, toml::table& parent, const std::string& key, const std::string& context) {
    toml::node* n = parent.get(key);
    if (!n) return nullptr;
    if (!n->is_table()) throw Error(deck.where(*n) + ": '" + key + "' in " + context + " must be a table");
    return n->as_table();
}

std::vector<toml::table*> tables_at(const Deck& deck, toml::table& parent, const std::string& key) {
    std::vector<toml::table*> out;
    toml::node* n = parent.get(key);
    if (!n) return out;
    if (n->is_table()) return {n->as_table()};
    toml::array* arr = n->as_array();
    if (!arr) throw Error(deck.where(*n) + ": '" + key + "' must be an array of tables ([[" + key + "]])");
    for (auto& e : *arr) {
        if (!e.is_table()) throw Error(deck.where(e) + ": every entry of '" + key + "' must be a table");
        out.push_back(e.as_table());
    }
    return out;
}

toml::table& section(const Deck& deck, toml::table& root, const std::string& key) {
    if (toml::table* t = table_at(deck, root, key, "the deck")) return *t;
    root.insert_or_assign(key, toml::table{});
    return *root.get(key)->as_table();
}

const TypeEntry& plugin_entry(const Deck& deck, const Registry& reg, toml::table& t, Kind kind,
                              const std::string& context) {
    toml::node* n = t.get("type");
    if (!n) throw Error(deck.where(t) + ": " + context + " needs a key 'type' naming a " + to_string(kind) + " law");
    auto name = n->value<std::string>();
    if (!name) throw Error(deck.where(*n) + ": 'type' in " + context + " must be a string");
    if (const TypeEntry* e = reg.find(kind, *name)) return *e;
    std::string msg = deck.where(*n) + ": ";
    try {
        reg.find_or_throw(kind, *name);
    } catch (const Error& err) {
        msg += err.what();
    }
    auto close = closest_names(*name, reg.names(kind));
    if (!close.empty()) msg += "; did you mean '" + close.front() + "'?";
    throw Error(msg);
}

std::string fmt(double x, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return buf;
}

}  // namespace vfsim
