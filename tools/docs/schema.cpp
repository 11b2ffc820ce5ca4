// JSON Schema of the deck from the parameter declarations (see schema.hpp).
#include "docs/schema.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <utility>
#include <variant>
#include <vector>

#include <vfsim/error.hpp>

#include "input/sections.hpp"
#include "io/atomic_file.hpp"
#include "plugins/loader.hpp"

namespace vfsim {

namespace {

// ---------------------------------------------------------------------------------------
// A minimal JSON tree and writer (objects keep their insertion order).

struct Json;
using JsonArray = std::vector<Json>;
using JsonObject = std::vector<std::pair<std::string, Json>>;

struct Json {
    std::variant<std::nullptr_t, bool, double, std::int64_t, std::string, JsonArray, JsonObject> v;
    Json() : v(nullptr) {}
    Json(bool b) : v(b) {}
    Json(double d) : v(d) {}
    Json(std::int64_t i) : v(i) {}
    Json(int i) : v(std::int64_t{i}) {}
    Json(const char* s) : v(std::string(s)) {}
    Json(std::string s) : v(std::move(s)) {}
    Json(JsonArray a) : v(std::move(a)) {}
    Json(JsonObject o) : v(std::move(o)) {}

    /// obj["key"] = value for an object (appends; keys are unique by construction here).
    Json& set(const std::string& key, Json value) {
        std::get<JsonObject>(v).emplace_back(key, std::move(value));
        return *this;
    }
};

Json object() { return Json(JsonObject{}); }

std::string quoted(const std::string& s) {
    std::string o = "\"";
    for (unsigned char c : s) {
        switch (c) {
            case '"': o += "\\\""; break;
            case '\\': o += "\\\\"; break;
            case '\n': o += "\\n"; break;
            case '\t': o += "\\t"; break;
            case '\r': o += "\\r"; break;
            default:
                if (c < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", c);
                    o += buf;
                } else {
                    o += static_cast<char>(c);  // UTF-8 passes through
                }
        }
    }
    return o + "\"";
}

std::string number(double x) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    std::string s(buf, r.ptr);
    return s;
}

void write(std::ostringstream& o, const Json& j, int indent) {
    const std::string pad(static_cast<std::size_t>(indent), ' '), pad2(static_cast<std::size_t>(indent + 2), ' ');
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, std::nullptr_t>)
                o << "null";
            else if constexpr (std::is_same_v<T, bool>)
                o << (x ? "true" : "false");
            else if constexpr (std::is_same_v<T, double>)
                o << number(x);
            else if constexpr (std::is_same_v<T, std::int64_t>)
                o << x;
            else if constexpr (std::is_same_v<T, std::string>)
                o << quoted(x);
            else if constexpr (std::is_same_v<T, JsonArray>) {
                if (x.empty()) {
                    o << "[]";
                    return;
                }
                o << "[\n";
                for (std::size_t k = 0; k < x.size(); ++k) {
                    o << pad2;
                    write(o, x[k], indent + 2);
                    o << (k + 1 < x.size() ? ",\n" : "\n");
                }
                o << pad << "]";
            } else {
                if (x.empty()) {
                    o << "{}";
                    return;
                }
                o << "{\n";
                for (std::size_t k = 0; k < x.size(); ++k) {
                    o << pad2 << quoted(x[k].first) << ": ";
                    write(o, x[k].second, indent + 2);
                    o << (k + 1 < x.size() ? ",\n" : "\n");
                }
                o << pad << "}";
            }
        },
        j.v);
}

// ---------------------------------------------------------------------------------------
// Schema pieces

const char* ref_pattern = "^\\$\\{[A-Za-z_][A-Za-z0-9_]*\\}$";

Json def_ref(const std::string& def) { return object().set("$ref", "#/$defs/" + def); }

/// A typed value or a "${name}" reference.
Json or_reference(Json typed) { return object().set("anyOf", JsonArray{std::move(typed), def_ref("param_reference")}); }

Json value_json(const ParamValue& v) {
    return std::visit(
        [](const auto& x) -> Json {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, std::vector<double>>) {
                JsonArray a;
                for (double d : x) a.emplace_back(d);
                return Json(std::move(a));
            } else {
                return Json(x);
            }
        },
        v);
}

/// number / integer with the declared range as minimum/maximum or exclusive*.
Json numeric(const char* type, const ParamSpec& s) {
    Json j = object().set("type", type);
    if (std::isfinite(s.min)) j.set(s.min_open ? "exclusiveMinimum" : "minimum", s.min);
    if (std::isfinite(s.max)) j.set(s.max_open ? "exclusiveMaximum" : "maximum", s.max);
    return j;
}

std::string description(const ParamSpec& s) {
    std::string d = s.doc;
    if (!s.unit.empty()) d += " [" + s.unit + "]";
    return d;
}

Json param_schema(const ParamSpec& s) {
    Json j;
    switch (s.type) {
        case ParamType::real: j = or_reference(numeric("number", s)); break;
        case ParamType::integer: j = or_reference(numeric("integer", s)); break;
        case ParamType::boolean: j = or_reference(object().set("type", "boolean")); break;
        case ParamType::string:
            if (s.choices.empty()) {
                j = object().set("type", "string");
            } else {
                JsonArray c;
                for (const auto& x : s.choices) c.emplace_back(x);
                j = or_reference(object().set("enum", std::move(c)));
            }
            break;
        case ParamType::real_list:
            j = or_reference(object().set("type", "array").set("items", or_reference(numeric("number", s))));
            break;
    }
    j.set("description", description(s));
    if (s.default_value) j.set("default", value_json(*s.default_value));
    return j;
}

/// An object with the declared parameters, extra properties, required keys and no others.
Json object_schema(const ParamList& p, const std::string& desc, JsonObject extra = {},
                   std::vector<std::string> extra_required = {}, JsonObject leading = {}) {
    JsonObject props = std::move(leading);
    JsonArray required;
    for (const auto& [k, v] : props) required.emplace_back(k);  // leading keys (`type`) are required
    for (const ParamSpec& s : p.specs()) {
        props.emplace_back(s.name, param_schema(s));
        if (s.required()) required.emplace_back(s.name);
    }
    for (auto& kv : extra) props.push_back(std::move(kv));
    for (auto& r : extra_required) required.emplace_back(std::move(r));
    Json j = object().set("type", "object").set("description", desc).set("properties", Json(std::move(props)));
    if (!required.empty()) j.set("required", Json(std::move(required)));
    j.set("additionalProperties", false);
    return j;
}

Json one_or_many(Json item) {
    return object().set("anyOf", JsonArray{item, object().set("type", "array").set("items", item)});
}

std::string slug(Kind k) {
    std::string s = to_string(k);
    for (char& c : s)
        if (c == ' ') c = '_';
    return s;
}

Json string_schema(const std::string& desc) { return object().set("type", "string").set("description", desc); }

Json string_array(const std::string& desc) {
    return object().set("type", "array").set("items", object().set("type", "string")).set("description", desc);
}

}  // namespace

std::string deck_schema_json(const Registry& registry) {
    JsonObject defs;
    defs.emplace_back("param_reference",
                      string_schema("a reference \"${name}\" to a value of [params]").set("pattern", ref_pattern));

    // One definition per registered type, and per kind a oneOf over them.
    std::vector<std::pair<Kind, JsonArray>> kinds;
    auto kind_list = [&](Kind k) -> JsonArray& {
        for (auto& [kk, a] : kinds)
            if (kk == k) return a;
        kinds.emplace_back(k, JsonArray{});
        return kinds.back().second;
    };
    for (Kind k : {Kind::material, Kind::viscosity, Kind::surface_law, Kind::coupling, Kind::contact,
                   Kind::postprocessor, Kind::body_law})
        kind_list(k);
    for (const TypeEntry* e : registry.entries()) {
        // A plugin section's own keys (the [flow]'s `facets`) join every type of its kind.
        JsonObject extra;
        std::vector<std::string> extra_required;
        for (const Section& sec : deck_sections())
            if (sec.content == SectionContent::plugin && sec.plugin_kind == e->kind)
                for (const ParamSpec& ps : sec.params.specs()) {
                    extra.emplace_back(ps.name, param_schema(ps));
                    if (ps.required()) extra_required.push_back(ps.name);
                }
        JsonObject leading;
        leading.emplace_back("type", object().set("const", e->name).set("description", e->summary));
        const std::string def = slug(e->kind) + "." + e->name;
        defs.emplace_back(
            def, object_schema(e->params, std::string(to_string(e->kind)) + " '" + e->name + "': " + e->summary,
                               std::move(extra), std::move(extra_required), std::move(leading)));
        kind_list(e->kind).push_back(def_ref(def));
    }
    for (auto& [k, refs] : kinds) {
        const std::string desc =
            std::string("a ") + to_string(k) + " table: `type` names one of the registered " + to_string(k) + " types";
        if (refs.empty())
            defs.emplace_back(slug(k), object().set("description", desc + " (none is loaded)").set("not", object()));
        else
            defs.emplace_back(slug(k), object().set("description", desc).set("oneOf", Json(std::move(refs))));
    }

    // Kernel sections, from the section table.
    JsonObject props;
    JsonArray required_sections;
    for (const Section& sec : deck_sections()) {
        const std::string desc = sec.heading() + ": " + sec.doc;
        Json s;
        switch (sec.content) {
            case SectionContent::values:
                s = object()
                        .set("type", "object")
                        .set("description", desc)
                        .set("propertyNames", object().set("pattern", "^[A-Za-z_][A-Za-z0-9_]*$"))
                        .set("additionalProperties",
                             object().set("type", JsonArray{"number", "string", "boolean", "array"}));
                break;
            case SectionContent::libraries: {
                JsonObject lists;
                for (const StringListKey& l : sec.string_lists) lists.emplace_back(l.name, string_array(l.doc));
                s = object()
                        .set("type", "object")
                        .set("description", desc)
                        .set("properties", Json(std::move(lists)))
                        .set("additionalProperties", false);
                break;
            }
            case SectionContent::plugin: s = def_ref(slug(*sec.plugin_kind)); break;
            case SectionContent::keys: {
                JsonObject subs;
                std::vector<std::string> required_subs;
                for (const SubTable& t : sec.sub_tables) {
                    subs.emplace_back(t.key, def_ref(slug(t.kind)));
                    if (t.required) required_subs.push_back(t.key);
                }
                s = object_schema(sec.params, desc, std::move(subs), std::move(required_subs));
                break;
            }
        }
        if (sec.shape == SectionShape::array) s = one_or_many(std::move(s));
        if (sec.required) required_sections.emplace_back(sec.name);
        props.emplace_back(sec.name, std::move(s));
    }

    Json root = object()
                    .set("$schema", "https://json-schema.org/draft/2020-12/schema")
                    .set("title", "vfsim input deck")
                    .set("description",
                         "TOML input deck of vfsim (SI units), as JSON. Generated by `vfsim schema` from the "
                         "parameter declarations of the kernel and of the loaded plugins.")
                    .set("type", "object")
                    .set("properties", Json(std::move(props)))
                    .set("required", Json(std::move(required_sections)))
                    .set("additionalProperties", false)
                    .set("$defs", Json(std::move(defs)));
    std::ostringstream o;
    write(o, root, 0);
    o << "\n";
    return o.str();
}

int schema_command(int argc, char** argv) {
    const char* usage =
        "usage: vfsim schema [-o FILE]\n\n"
        "Writes a JSON Schema (draft 2020-12) of the input deck to FILE (default: standard output),\n"
        "covering the kernel sections and every plugin type found in the plugin folders.\n";
    std::string out;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::cout << usage;
            return 0;
        }
        if ((a == "-o" || a == "--output") && i + 1 < argc)
            out = argv[++i];
        else {
            std::cerr << "vfsim schema: unexpected argument " << a << "\n\n" << usage;
            return 2;
        }
    }
    try {
        PluginManager pm;
        pm.load_default_folders();
        const std::string text = deck_schema_json(pm.registry());
        if (out.empty())
            std::cout << text;
        else
            write_file_atomic(out, text);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "vfsim schema: error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace vfsim
