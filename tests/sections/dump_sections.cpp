// dump_sections: the kernel's deck section table (kernel/src/input/sections.hpp) as JSON on
// stdout, read straight from the table rather than through any of its readers, so that
// check_sections.py can hold `vfsim schema`, `vfsim describe` and the deck validation against it.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <variant>

#include "input/sections.hpp"

namespace {

std::string quoted(const std::string& s) {
    std::string o = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            o += '\\';
            o += static_cast<char>(c);
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            o += buf;
        } else {
            o += static_cast<char>(c);
        }
    }
    o += '"';
    return o;
}

std::string real(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

std::string value(const vfsim::ParamValue& v) {
    return std::visit(
        [](const auto& x) -> std::string {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, std::string>)
                return quoted(x);
            else if constexpr (std::is_same_v<T, bool>)
                return x ? "true" : "false";
            else if constexpr (std::is_same_v<T, double>)
                return real(x);
            else if constexpr (std::is_same_v<T, std::int64_t>)
                return std::to_string(x);
            else {
                std::string a = "[";
                for (std::size_t i = 0; i < x.size(); ++i) a += (i ? ", " : "") + real(x[i]);
                return a + "]";
            }
        },
        v);
}

const char* content(vfsim::SectionContent c) {
    switch (c) {
        case vfsim::SectionContent::keys: return "keys";
        case vfsim::SectionContent::plugin: return "plugin";
        case vfsim::SectionContent::values: return "values";
        case vfsim::SectionContent::libraries: return "libraries";
    }
    return "?";
}

}  // namespace

int main() {
    std::ostringstream o;
    o << "[\n";
    bool first = true;
    for (const vfsim::Section& s : vfsim::deck_sections()) {
        o << (first ? "" : ",\n") << "{\"name\": " << quoted(s.name) << ", \"heading\": " << quoted(s.heading())
          << ", \"array\": " << (s.shape == vfsim::SectionShape::array ? "true" : "false")
          << ", \"content\": " << quoted(content(s.content)) << ", \"required\": " << (s.required ? "true" : "false")
          << ", \"plugin_kind\": " << (s.plugin_kind ? quoted(vfsim::to_string(*s.plugin_kind)) : "null")
          << ", \"params\": [";
        first = false;
        bool f = true;
        for (const vfsim::ParamSpec& p : s.params.specs()) {
            o << (f ? "" : ", ") << "{\"name\": " << quoted(p.name)
              << ", \"type\": " << quoted(vfsim::to_string(p.type))
              << ", \"default\": " << (p.default_value ? value(*p.default_value) : "null") << "}";
            f = false;
        }
        o << "], \"sub_tables\": [";
        f = true;
        for (const vfsim::SubTable& t : s.sub_tables) {
            o << (f ? "" : ", ") << "{\"key\": " << quoted(t.key) << ", \"kind\": " << quoted(vfsim::to_string(t.kind))
              << ", \"required\": " << (t.required ? "true" : "false") << "}";
            f = false;
        }
        o << "], \"string_lists\": [";
        f = true;
        for (const vfsim::StringListKey& l : s.string_lists) {
            o << (f ? "" : ", ") << quoted(l.name);
            f = false;
        }
        o << "], \"own_keys\": [";
        f = true;
        for (const std::string& k : s.own_keys()) {
            o << (f ? "" : ", ") << quoted(k);
            f = false;
        }
        o << "]}";
    }
    o << "\n]\n";
    std::cout << o.str();
    return 0;
}
