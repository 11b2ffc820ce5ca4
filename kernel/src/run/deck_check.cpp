// Checking a deck with or without the libraries it names (see deck_check.hpp).
#include "run/deck_check.hpp"

#include <cstdlib>
#include <set>

#include <vfsim/error.hpp>

#include "input/sections.hpp"
#include "mesh/gmsh_reader.hpp"
#include "run/model.hpp"
#include "run/simulation.hpp"

namespace vfsim {

namespace fs = std::filesystem;

bool deck_plugins_forbidden_by_environment() {
    const char* v = std::getenv("VFSIM_NO_DECK_PLUGINS");
    return v && *v && std::string(v) != "0";
}

std::vector<std::string> deck_plugin_entries(Deck& deck) {
    std::vector<std::string> out;
    const toml::table* t = deck.root()["plugins"].as_table();
    if (!t) return out;
    for (auto&& [k, node] : *t)
        if (const toml::array* a = node.as_array())
            for (const toml::node& e : *a)
                if (auto s = e.value<std::string>()) out.push_back(std::string(k.str()) + " " + *s);
    return out;
}

void refuse_deck_plugins_if_forbidden(Deck& deck) {
    if (!deck_plugins_forbidden_by_environment()) return;
    const std::vector<std::string> entries = deck_plugin_entries(deck);
    if (entries.empty()) return;
    std::string list;
    for (const std::string& e : entries) list += (list.empty() ? "" : ", ") + e;
    throw Error(deck.file().string() + ": the deck's [plugins] names native libraries (" + list +
                ") and VFSIM_NO_DECK_PLUGINS is set, so they are not loaded; unset it to run this deck");
}

namespace {

// Every `type = "..."` of the deck, with where it is written.
void collect_types(Deck& deck, toml::node& n, std::vector<std::pair<std::string, std::string>>& out) {
    if (toml::table* t = n.as_table()) {
        for (auto&& [k, v] : *t) {
            if (k.str() == "type") {
                if (auto s = v.value<std::string>()) out.emplace_back(*s, deck.where(v));
            } else {
                collect_types(deck, v, out);
            }
        }
    } else if (toml::array* a = n.as_array()) {
        for (toml::node& e : *a) collect_types(deck, e, out);
    }
}

}  // namespace

DeckCheck check_deck(PluginManager& pm, Deck& deck, bool allow_deck_plugins) {
    DeckCheck r;
    if (allow_deck_plugins) {
        load_deck_plugins(pm, deck);
        Simulation sim(pm, std::move(deck));
        r.complete = true;
        return r;
    }
    r.not_loaded = deck_plugin_entries(deck);
    std::set<std::string> known;
    for (const TypeEntry* e : pm.registry().entries()) known.insert(e->name);
    std::vector<std::pair<std::string, std::string>> types;
    collect_types(deck, deck.root(), types);
    for (const auto& [name, where] : types)
        if (!known.count(name)) r.skipped.push_back(where + ": type '" + name + "'");
    if (r.skipped.empty()) {
        // Every type is a default plugin's: the deck's libraries are not needed for the full check.
        deck.root().erase("plugins");
        Simulation sim(pm, std::move(deck));
        r.complete = true;
        return r;
    }
    // The kernel's own sections, and the mesh.
    for (const Section& sec : deck_sections()) {
        if (sec.content != SectionContent::keys) continue;
        toml::node* n = deck.root().get(sec.name);
        if (!n) continue;
        if (toml::table* t = n->as_table()) deck.validate(*t, sec.params, sec.heading(), sec.own_keys());
        if (toml::array* a = n->as_array())
            for (toml::node& e : *a)
                if (toml::table* t = e.as_table()) deck.validate(*t, sec.params, sec.heading(), sec.own_keys());
    }
    if (toml::table* m = deck.root()["mesh"].as_table()) {
        ParamValues v = deck.validate(*m, deck_section("mesh").params, "[mesh]");
        fs::path file = v.string("file");
        if (file.is_relative()) file = deck.dir() / file;
        try {
            read_gmsh(file, v.real("scale"));
        } catch (const Error& e) {
            throw Error(deck.where(*m->get("file")) + ": " + e.what());
        }
    }
    return r;
}

}  // namespace vfsim
