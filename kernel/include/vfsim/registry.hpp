#pragma once
/// @file registry.hpp
/// The one registry of plugin types, owned by the kernel. Plugins add their types inside
/// their `register_all` callback; the kernel tags every entry with the library it came from.
/// Two libraries registering the same (kind, name) is an error naming both.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <vfsim/body_law.hpp>
#include <vfsim/contact.hpp>
#include <vfsim/coupling.hpp>
#include <vfsim/material.hpp>
#include <vfsim/params.hpp>
#include <vfsim/postprocessor.hpp>
#include <vfsim/surface_law.hpp>
#include <vfsim/viscosity.hpp>

namespace vfsim {

/// Plugin kinds; body_law was added in ABI 2.1 (appended: the values of the others are unchanged).
enum class Kind { material, viscosity, surface_law, coupling, contact, postprocessor, body_law };
const char* to_string(Kind k);

template <class T>
struct KindOf;
template <>
struct KindOf<Material> {
    static constexpr Kind value = Kind::material;
};
template <>
struct KindOf<Viscosity> {
    static constexpr Kind value = Kind::viscosity;
};
template <>
struct KindOf<SurfaceLaw> {
    static constexpr Kind value = Kind::surface_law;
};
template <>
struct KindOf<Coupling> {
    static constexpr Kind value = Kind::coupling;
};
template <>
struct KindOf<Contact> {
    static constexpr Kind value = Kind::contact;
};
template <>
struct KindOf<Postprocessor> {
    static constexpr Kind value = Kind::postprocessor;
};
template <>
struct KindOf<BodyLaw> {
    static constexpr Kind value = Kind::body_law;
};

/// Example parameter values of a type: name → value (same units as the declarations).
using ParamExample = std::map<std::string, ParamValue>;

/// One registered type.
struct TypeEntry {
    Kind kind = Kind::material;
    std::string name;     ///< snake_case id used as `type = "..."` in decks
    std::string summary;  ///< one line: what the law is
    ParamList params;
    std::function<std::shared_ptr<void>(const ParamValues&)> make;  ///< returns the kind's interface
    std::string library;  ///< path of the owning library (filled by the kernel)
    /// Example values: a complete, valid parameter set for `vfsim conform` and the docs, e.g.
    /// the values of the M5 deck. Keys must be declared in `params`; together with the
    /// defaults they must give every required parameter a value. May be empty.
    ParamExample example;
};

class Registry {
public:
    /// Register a type of kind T. `make` builds an instance from validated parameters;
    /// `example` (may be empty) is a complete valid parameter set (see TypeEntry::example), e.g.
    /// `r.add<Material>("my_law", "...", params(), make, {{"E", 2.5e3}, {"nu", 0.4}})`.
    template <class T>
    void add(std::string name, std::string summary, ParamList params,
             std::function<std::unique_ptr<T>(const ParamValues&)> make, ParamExample example = {}) {
        TypeEntry e;
        e.kind = KindOf<T>::value;
        e.name = std::move(name);
        e.summary = std::move(summary);
        e.params = std::move(params);
        e.make = [make = std::move(make)](const ParamValues& v) -> std::shared_ptr<void> {
            return std::shared_ptr<T>(make(v));
        };
        e.example = std::move(example);
        insert_entry(std::move(e));
    }

    /// Instance of kind T; throws vfsim::Error listing the valid names if `name` is unknown.
    template <class T>
    std::shared_ptr<T> create(const std::string& name, const ParamValues& v) const {
        return std::static_pointer_cast<T>(find_or_throw(KindOf<T>::value, name).make(v));
    }

    const TypeEntry* find(Kind kind, const std::string& name) const;
    /// Like find, but throws vfsim::Error "unknown <kind> type 'x'; valid types: a, b, c".
    const TypeEntry& find_or_throw(Kind kind, const std::string& name) const;
    std::vector<const TypeEntry*> entries() const;  ///< sorted by kind, then name
    std::vector<std::string> names(Kind kind) const;

    /// Library currently registering (set by the plugin loader around register_all).
    void set_current_library(std::string path) { current_library_ = std::move(path); }

private:
    void insert_entry(TypeEntry e);
    std::map<std::pair<Kind, std::string>, TypeEntry> entries_;
    std::string current_library_ = "<kernel>";
};

}  // namespace vfsim
