#pragma once
// FROZEN COPY of the ABI 1.0 header (vfsim 0.1.0, before TypeEntry::example): used only by
// tests/conformance/abi_v1_0 to build a plugin the way a 1.0 SDK did. Do not edit.
/// @file registry.hpp
/// The one registry of plugin types, owned by the kernel. Plugins add their types inside
/// their `register_all` callback; the kernel tags every entry with the library it came from.
/// Two libraries registering the same (kind, name) is an error naming both.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <vfsim/contact.hpp>
#include <vfsim/flow.hpp>
#include <vfsim/material.hpp>
#include <vfsim/params.hpp>
#include <vfsim/surface_law.hpp>
#include <vfsim/viscosity.hpp>

namespace vfsim {

enum class Kind { material, viscosity, surface_law, flow, contact };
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
struct KindOf<Flow> {
    static constexpr Kind value = Kind::flow;
};
template <>
struct KindOf<Contact> {
    static constexpr Kind value = Kind::contact;
};

/// One registered type.
struct TypeEntry {
    Kind kind = Kind::material;
    std::string name;     ///< snake_case id used as `type = "..."` in decks
    std::string summary;  ///< one line: what the law is
    ParamList params;
    std::function<std::shared_ptr<void>(const ParamValues&)> make;  ///< returns the kind's interface
    std::string library;  ///< path of the owning library (filled by the kernel)
};

class Registry {
public:
    /// Register a type of kind T. `make` builds an instance from validated parameters.
    template <class T>
    void add(std::string name, std::string summary, ParamList params,
             std::function<std::unique_ptr<T>(const ParamValues&)> make) {
        TypeEntry e;
        e.kind = KindOf<T>::value;
        e.name = std::move(name);
        e.summary = std::move(summary);
        e.params = std::move(params);
        e.make = [make = std::move(make)](const ParamValues& v) -> std::shared_ptr<void> {
            return std::shared_ptr<T>(make(v));
        };
        insert(std::move(e));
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
    void insert(TypeEntry e);
    std::map<std::pair<Kind, std::string>, TypeEntry> entries_;
    std::string current_library_ = "<kernel>";
};

}  // namespace vfsim
