// Reading a cell array back from a vfsim .vtu (vtu_reader.hpp). Only the shape vtu_writer.cpp
// writes is understood: one <Piece NumberOfCells="n">, <CellData> with ASCII <DataArray>s.
#include "io/vtu_reader.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include <vfsim/error.hpp>

#include "io/text_input.hpp"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

// The attribute `key="..."` of the tag starting at `tag` (up to its '>'), or "" when absent.
std::string attribute(const std::string& text, std::size_t tag, const std::string& key) {
    const std::size_t end = text.find('>', tag);
    const std::string needle = " " + key + "=\"";
    const std::size_t at = text.find(needle, tag);
    if (at == std::string::npos || at > end) return "";
    const std::size_t from = at + needle.size();
    return text.substr(from, text.find('"', from) - from);
}

// The XML attribute text decoded as vtu_writer.cpp encodes it.
std::string unescape(const std::string& s) {
    static const std::pair<std::string, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        bool done = false;
        if (s[i] == '&')
            for (const auto& [e, c] : entities)
                if (s.compare(i, e.size(), e) == 0) {
                    out += c;
                    i += e.size() - 1;
                    done = true;
                    break;
                }
        if (!done) out += s[i];
    }
    return out;
}

}  // namespace

std::vector<double> read_vtu_cell_array(const fs::path& file, const std::string& name) {
    // averages.vtu of a 3D mesh is a few MB; 256 MiB bounds a wrong path to something huge.
    const std::string text = read_text_input(file, "VTU file", std::size_t{256} << 20);
    const std::string where = "'" + file.string() + "'";
    if (text.find("<VTKFile type=\"UnstructuredGrid\"") == std::string::npos)
        throw Error(where + " is not a VTK XML UnstructuredGrid file");
    const std::size_t piece = text.find("<Piece ");
    if (piece == std::string::npos || text.find("<Piece ", piece + 1) != std::string::npos)
        throw Error(where + " does not hold exactly one <Piece>");
    const std::string count = attribute(text, piece, "NumberOfCells");
    char* end = nullptr;
    const long cells = std::strtol(count.c_str(), &end, 10);
    if (count.empty() || *end != '\0' || cells < 0) throw Error(where + ": no valid NumberOfCells");

    const std::size_t begin = text.find("<CellData>"), stop_data = text.find("</CellData>");
    std::string list;
    if (begin != std::string::npos && stop_data != std::string::npos)
        for (std::size_t at = text.find("<DataArray", begin); at != std::string::npos && at < stop_data;
             at = text.find("<DataArray", at + 1)) {
            const std::string here = unescape(attribute(text, at, "Name"));
            if (!list.empty()) list += ", ";
            list += here;
            if (here != name) continue;
            const std::string array = where + ": cell array '" + name + "'";
            if (attribute(text, at, "format") != "ascii") throw Error(array + " is not ASCII");
            if (const std::string nc = attribute(text, at, "NumberOfComponents"); !nc.empty() && nc != "1")
                throw Error(array + " has " + nc + " components, not 1");
            std::size_t pos = text.find('>', at) + 1;
            const std::size_t stop = text.find("</DataArray>", pos);
            std::vector<double> values;
            values.reserve(static_cast<std::size_t>(cells));
            while (pos < stop) {
                while (pos < stop && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
                if (pos >= stop) break;
                std::size_t word = pos;
                while (word < stop && !std::isspace(static_cast<unsigned char>(text[word]))) ++word;
                double x = 0;
                const auto r = std::from_chars(text.data() + pos, text.data() + word, x);
                if (r.ec != std::errc() || r.ptr != text.data() + word)
                    throw Error(array + " holds '" + text.substr(pos, std::min<std::size_t>(word - pos, 40)) +
                                "', which is not a number");
                values.push_back(x);
                pos = word;
            }
            if (static_cast<long>(values.size()) != cells)
                throw Error(array + " has " + std::to_string(values.size()) + " values for " + std::to_string(cells) +
                            " cells");
            return values;
        }
    if (list.empty()) list = "(none)";
    throw Error(where + " has no cell array '" + name + "'; its cell arrays: " + list);
}

}  // namespace vfsim
