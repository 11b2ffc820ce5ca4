// The type registry: (kind, name) → entry, with duplicate detection naming both libraries.
#include <vfsim/error.hpp>
#include <vfsim/registry.hpp>

namespace vfsim {

const char* to_string(Kind k) {
    switch (k) {
        case Kind::material: return "material";
        case Kind::viscosity: return "viscosity";
        case Kind::surface_law: return "surface law";
        case Kind::coupling: return "coupling";
        case Kind::contact: return "contact";
        case Kind::postprocessor: return "postprocessor";
        case Kind::body_law: return "body law";
    }
    return "?";
}

void Registry::insert_entry(TypeEntry e) {
    e.library = current_library_;
    auto key = std::make_pair(e.kind, e.name);
    auto it = entries_.find(key);
    if (it != entries_.end())
        throw Error(std::string("duplicate ") + to_string(e.kind) + " type '" + e.name + "': registered by " +
                    it->second.library + " and again by " + e.library);
    entries_.emplace(std::move(key), std::move(e));
}

const TypeEntry* Registry::find(Kind kind, const std::string& name) const {
    auto it = entries_.find({kind, name});
    return it == entries_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::names(Kind kind) const {
    std::vector<std::string> out;
    for (const auto& [key, e] : entries_)
        if (key.first == kind) out.push_back(key.second);
    return out;  // map order: sorted by name
}

const TypeEntry& Registry::find_or_throw(Kind kind, const std::string& name) const {
    if (const TypeEntry* e = find(kind, name)) return *e;
    std::string valid;
    for (const auto& n : names(kind)) valid += (valid.empty() ? "" : ", ") + n;
    throw Error(std::string("unknown ") + to_string(kind) + " type '" + name + "'; valid " + to_string(kind) +
                " types: " + (valid.empty() ? "(none loaded)" : valid));
}

std::vector<const TypeEntry*> Registry::entries() const {
    std::vector<const TypeEntry*> out;
    for (const auto& [key, e] : entries_) out.push_back(&e);
    return out;
}

}  // namespace vfsim
