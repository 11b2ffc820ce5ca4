// The study table: a small reader for flat JSON objects and the CSV / JSON writers.
#include "sweep/table.hpp"

#include <cstdint>

#include <vfsim/error.hpp>

#include "io/summary.hpp"

namespace vfsim::sweep {

namespace {

// Recursive-descent reader over one JSON text (RFC 8259), enough for summary.json.
class JsonReader {
public:
    explicit JsonReader(const std::string& s) : s_(s) {}

    Record object() {
        Record out;
        skip_ws();
        expect('{');
        skip_ws();
        if (peek() == '}') {
            ++i_;
        } else {
            for (;;) {
                skip_ws();
                std::string key = string();
                skip_ws();
                expect(':');
                skip_ws();
                Cell v = value();
                bool replaced = false;
                for (auto& [k, old] : out)
                    if (k == key) {
                        old = v;
                        replaced = true;
                    }
                if (!replaced) out.emplace_back(std::move(key), std::move(v));
                skip_ws();
                if (peek() == ',') {
                    ++i_;
                    continue;
                }
                expect('}');
                break;
            }
        }
        skip_ws();
        if (i_ != s_.size()) fail("text after the closing '}'");
        return out;
    }

private:
    [[noreturn]] void fail(const std::string& why) const {
        throw Error("malformed JSON at byte " + std::to_string(i_) + ": " + why);
    }
    char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
    void expect(char c) {
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++i_;
    }
    void skip_ws() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    }
    bool literal(const char* word) {
        const std::string w(word);
        if (s_.compare(i_, w.size(), w) != 0) return false;
        i_ += w.size();
        return true;
    }

    Cell value() {
        const char c = peek();
        if (c == '"') return Cell::string(string());
        if (c == '{' || c == '[') return {Cell::Kind::raw, nested()};
        if (literal("true")) return {Cell::Kind::boolean, "true"};
        if (literal("false")) return {Cell::Kind::boolean, "false"};
        if (literal("null")) return {};
        return Cell::number(number());
    }

    // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    std::string number() {
        const std::size_t start = i_;
        auto digits = [&] {
            const std::size_t d = i_;
            while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
            if (i_ == d) fail("expected a digit");
        };
        if (peek() == '-') ++i_;
        if (peek() == '0')
            ++i_;
        else
            digits();
        if (peek() == '.') {
            ++i_;
            digits();
        }
        if (peek() == 'e' || peek() == 'E') {
            ++i_;
            if (peek() == '+' || peek() == '-') ++i_;
            digits();
        }
        return s_.substr(start, i_ - start);
    }

    static void append_utf8(std::string& out, std::uint32_t cp) {
        if (cp < 0x80) {
            out += static_cast<char>(cp);
        } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (cp >> 18));
            out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    std::uint32_t hex4() {
        std::uint32_t v = 0;
        for (int k = 0; k < 4; ++k) {
            const char c = peek();
            v <<= 4;
            if (c >= '0' && c <= '9')
                v |= static_cast<std::uint32_t>(c - '0');
            else if (c >= 'a' && c <= 'f')
                v |= static_cast<std::uint32_t>(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F')
                v |= static_cast<std::uint32_t>(c - 'A' + 10);
            else
                fail("bad \\u escape");
            ++i_;
        }
        return v;
    }

    std::string string() {
        expect('"');
        std::string out;
        for (;;) {
            if (i_ >= s_.size()) fail("unterminated string");
            const char c = s_[i_++];
            if (c == '"') return out;
            if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
            if (c != '\\') {
                out += c;
                continue;
            }
            const char e = peek();
            ++i_;
            switch (e) {
                case '"': out += '"'; break;
                case '\\': out += '\\'; break;
                case '/': out += '/'; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'n': out += '\n'; break;
                case 'r': out += '\r'; break;
                case 't': out += '\t'; break;
                case 'u': {
                    std::uint32_t cp = hex4();
                    if (cp >= 0xD800 && cp < 0xDC00 && literal("\\u")) {  // surrogate pair
                        const std::uint32_t lo = hex4();
                        if (lo < 0xDC00 || lo >= 0xE000) fail("bad surrogate pair");
                        cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                    }
                    append_utf8(out, cp);
                    break;
                }
                default: fail("bad escape");
            }
        }
    }

    // A nested array or object, kept verbatim: skip to the matching bracket.
    std::string nested() {
        const std::size_t start = i_;
        int depth = 0;
        do {
            if (i_ >= s_.size()) fail("unterminated array or object");
            const char c = s_[i_];
            if (c == '"') {
                string();
                continue;
            }
            if (c == '[' || c == '{') ++depth;
            if (c == ']' || c == '}') --depth;
            ++i_;
        } while (depth > 0);
        return s_.substr(start, i_ - start);
    }

    const std::string& s_;
    std::size_t i_ = 0;
};

std::string json_string(const std::string& s) {
    std::string out;
    append_json_string(out, s);
    return out;
}

std::string csv_quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string csv_field(const Cell& c) {
    switch (c.kind) {
        case Cell::Kind::null: return "";
        case Cell::Kind::boolean:
        case Cell::Kind::number: return c.text;
        case Cell::Kind::string:
        case Cell::Kind::raw: return csv_quoted(c.text);
    }
    return "";
}

std::string json_value(const Cell& c) {
    switch (c.kind) {
        case Cell::Kind::null: return "null";
        case Cell::Kind::boolean:
        case Cell::Kind::number:
        case Cell::Kind::raw: return c.text;
        case Cell::Kind::string: return json_string(c.text);
    }
    return "null";
}

}  // namespace

Record parse_flat_json(const std::string& text) { return JsonReader(text).object(); }

const Cell* find(const Record& r, const std::string& key) {
    for (const auto& [k, v] : r)
        if (k == key) return &v;
    return nullptr;
}

std::string to_csv(const Table& t) {
    std::string out;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
        const std::string& name = t.columns[c];
        out += c ? "," : "";
        // Header names are bare unless CSV needs the quotes.
        out += name.find_first_of(",\"\n\r") == std::string::npos ? name : csv_quoted(name);
    }
    out += "\n";
    for (const Record& r : t.rows) {
        for (std::size_t c = 0; c < t.columns.size(); ++c) {
            out += c ? "," : "";
            if (const Cell* v = find(r, t.columns[c])) out += csv_field(*v);
        }
        out += "\n";
    }
    return out;
}

std::string to_json(const Table& t) {
    if (t.rows.empty()) return "[]\n";
    std::string out = "[\n";
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        out += "  {";
        for (std::size_t c = 0; c < t.columns.size(); ++c) {
            const Cell* v = find(t.rows[i], t.columns[c]);
            out += (c ? ", " : "") + json_string(t.columns[c]) + ": " + (v ? json_value(*v) : "null");
        }
        out += i + 1 < t.rows.size() ? "},\n" : "}\n";
    }
    return out + "]\n";
}

}  // namespace vfsim::sweep
