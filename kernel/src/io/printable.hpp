#pragma once
/// @file printable.hpp
/// Text from a file shown in a message: control bytes (an ESC sequence in a corrupt mesh
/// would drive the terminal) are written as \xNN, and a long token is cut with "...", so a
/// message shows what was found without replaying the file into the terminal.
#include <cstddef>
#include <string>
#include <string_view>

namespace vfsim {

/// `s` with every C0 control byte, DEL and UTF-8-encoded C1 control as \xNN; '\n' and '\t'
/// are kept when `keep_layout` (a whole message), escaped otherwise (a token). At most
/// `max_bytes` bytes of `s` are shown, then "..." and the total length.
inline std::string printable(std::string_view s, bool keep_layout = false, std::size_t max_bytes = std::string::npos) {
    static const char hex[] = "0123456789abcdef";
    std::string out;
    const std::size_t n = s.size() < max_bytes ? s.size() : max_bytes;
    out.reserve(n + 8);
    auto escape = [&](unsigned char c) {
        out += "\\x";
        out += hex[c >> 4];
        out += hex[c & 15];
    };
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (keep_layout && (c == '\n' || c == '\t'))
            out += static_cast<char>(c);
        else if (c < 0x20 || c == 0x7f)
            escape(c);
        else if (c == 0xc2 && i + 1 < n && static_cast<unsigned char>(s[i + 1]) >= 0x80 &&
                 static_cast<unsigned char>(s[i + 1]) <= 0x9f) {  // C1 controls (CSI is U+009B)
            escape(c);
            escape(static_cast<unsigned char>(s[++i]));
        } else
            out += static_cast<char>(c);
    }
    if (n < s.size()) out += "... (" + std::to_string(s.size()) + " bytes)";
    return out;
}

/// A token of an input file quoted for a message: 'abc', control bytes escaped, at most 40 bytes.
inline std::string shown_token(std::string_view t) { return "'" + printable(t, false, 40) + "'"; }

}  // namespace vfsim
