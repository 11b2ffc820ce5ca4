// Gmsh ASCII MSH 2.2 / 4.1 reader. Whitespace-separated tokens are read the way gmsh itself
// reads them, but each token remembers its line so every message can say file:line.
#include "mesh/gmsh_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <vfsim/error.hpp>

#include "io/printable.hpp"
#include "io/text_input.hpp"

namespace vfsim {
namespace {

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}

class Lexer {
public:
    Lexer(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {
        // The size of a seekable stream (a file, a string) bounds every count a section
        // header announces; a pipe leaves it unknown.
        const std::streampos start = in_.tellg();
        if (start != std::streampos(-1)) {
            if (in_.seekg(0, std::ios::end)) {
                const std::streampos end = in_.tellg();
                if (end != std::streampos(-1) && end >= start) size_ = static_cast<std::uint64_t>(end - start);
            }
            in_.clear();
            in_.seekg(start);
        }
        in_.clear();
    }

    /// Next token, crossing line ends; nullopt at end of input.
    std::optional<std::string_view> next() {
        while (pos_ >= toks_.size())
            if (!next_line()) return std::nullopt;
        auto [b, n] = toks_[pos_++];
        return std::string_view(line_).substr(b, n);
    }

    /// A double-quoted name that starts at the next token of the current line (names may hold
    /// spaces, so this works on the raw line rather than on tokens).
    std::string quoted(const std::string& what) {
        if (pos_ >= toks_.size() || line_[toks_[pos_].first] != '"')
            fail("expected " + what + " as a double-quoted string");
        std::size_t open = toks_[pos_].first;
        std::size_t close = line_.find('"', open + 1);
        if (close == std::string::npos) fail("unterminated quoted string in " + what);
        while (pos_ < toks_.size() && toks_[pos_].first <= close) ++pos_;
        return line_.substr(open + 1, close - open - 1);
    }

    int line() const { return line_no_; }
    /// Bytes from the start of the current line to the end of the input (an upper bound on
    /// what the remaining entries can occupy); the maximum when the size is unknown.
    std::uint64_t bytes_left() const {
        if (!size_) return std::numeric_limits<std::uint64_t>::max();
        return *size_ > line_start_ ? *size_ - line_start_ : 0;
    }
    const std::string& source() const { return source_; }
    std::string where(int line) const { return source_ + ":" + std::to_string(line); }

    [[noreturn]] void fail(const std::string& msg) const { fail_at(line_no_, msg); }
    [[noreturn]] void fail_at(int line, const std::string& msg) const { throw Error(where(line) + ": " + msg); }

private:
    /// No line of a Gmsh file comes near this (names are at most a few hundred bytes): a
    /// longer one is binary or garbage (/dev/zero, a file of NULs) and is refused before it
    /// fills memory.
    static constexpr std::size_t max_line_bytes = std::size_t{1} << 20;

    bool next_line() {
        line_start_ += line_.size() + (line_no_ > 0 ? 1 : 0);  // the previous line and its '\n'
        if (!bounded_getline()) return false;
        ++line_no_;
        toks_.clear();
        pos_ = 0;
        // '\r' counts as whitespace so files written on Windows read the same.
        auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
        for (std::size_t i = 0; i < line_.size();) {
            while (i < line_.size() && space(line_[i])) ++i;
            std::size_t b = i;
            while (i < line_.size() && !space(line_[i])) ++i;
            if (i > b) toks_.emplace_back(b, i - b);
        }
        return true;
    }

    // std::getline with a length limit: false at end of input with nothing read.
    bool bounded_getline() {
        line_.clear();
        std::streambuf* sb = in_.rdbuf();
        bool any = false;
        for (;;) {
            const int c = sb ? sb->sbumpc() : std::char_traits<char>::eof();
            if (c == std::char_traits<char>::eof()) {
                in_.setstate(std::ios::eofbit);
                return any;
            }
            any = true;
            if (c == '\n') return true;
            line_.push_back(static_cast<char>(c));
            if (line_.size() > max_line_bytes)
                fail_at(line_no_ + 1, "a line longer than " + std::to_string(max_line_bytes >> 20) +
                                          " MiB: this is not a Gmsh ASCII mesh (binary data, or a corrupt file)");
        }
    }

    std::istream& in_;
    std::string source_;
    std::string line_;
    std::vector<std::pair<std::size_t, std::size_t>> toks_;  // (offset, length) in line_
    std::size_t pos_ = 0;
    int line_no_ = 0;
    std::optional<std::uint64_t> size_;  // bytes from the stream's start position, if seekable
    std::uint64_t line_start_ = 0;       // offset of the current line from that position
};

int nodes_per_element(int type) {
    switch (type) {
        case 1: return 2;
        case 2: return 3;
        case 4: return 4;
        case 15: return 1;
        default: return 0;
    }
}

std::string element_type_name(long long type) {
    switch (type) {
        case 3: return " (4-node quadrangle)";
        case 5: return " (8-node hexahedron)";
        case 6: return " (6-node prism)";
        case 7: return " (5-node pyramid)";
        case 8: return " (3-node second-order line)";
        case 9: return " (6-node second-order triangle)";
        case 10: return " (9-node second-order quadrangle)";
        case 11: return " (10-node second-order tetrahedron)";
        case 16: return " (8-node second-order quadrangle)";
        default: return "";
    }
}

class Parser {
public:
    Parser(std::istream& in, const std::string& source, double scale) : lx_(in, source), scale_(scale) {
        mesh_.source = source;
    }

    Mesh run() {
        auto first = lx_.next();
        if (!first || *first != "$MeshFormat")
            lx_.fail("expected $MeshFormat at the start of a Gmsh MSH file, found " + shown(first) +
                     " (is this a Gmsh .msh file?)");
        read_format();
        while (auto t = lx_.next()) {
            std::string_view s = *t;
            if (s[0] != '$') lx_.fail("expected a section header such as $Nodes or $Elements, found " + shown_token(s));
            std::string name(s.substr(1));
            if (name == "PhysicalNames")
                read_physical_names();
            else if (name == "Entities" && version_ == 4)
                read_entities();
            else if (name == "Nodes")
                read_nodes();
            else if (name == "Elements")
                read_elements();
            else if (name == "PartitionedEntities")
                lx_.fail("partitioned meshes are not supported; save the mesh unpartitioned");
            else if (name == "MeshFormat")
                lx_.fail("second $MeshFormat section");
            else if (name.starts_with("End"))
                lx_.fail(shown_token(s) + " without a matching opening section");
            else
                skip_section(name);
        }
        if (!have_nodes_) lx_.fail("the file has no $Nodes section");
        if (!have_elements_) lx_.fail("the file has no $Elements section");
        assemble_mesh();
        mesh_.orient_cells();
        return std::move(mesh_);
    }

private:
    static std::string shown(const std::optional<std::string_view>& t) { return t ? shown_token(*t) : "end of file"; }

    // Position inside the current section, kept as plain numbers so the hot loops build no
    // strings; only a failure turns them into words.
    std::string context() const {
        if (entries_ <= 0) return "";
        return " (entry " + std::to_string(entry_ + 1) + " of " + std::to_string(entries_) + ")";
    }

    std::string_view token(const char* what) {
        auto t = lx_.next();
        if (!t || (*t)[0] == '$')
            lx_.fail("$" + section_ + " section is truncated: expected " + what + context() + ", found " + shown(t));
        return *t;
    }

    long long integer(const char* what, long long lo = LLONG_MIN, long long hi = LLONG_MAX) {
        std::string_view t = token(what);
        long long v = 0;
        auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || end != t.data() + t.size())
            lx_.fail("expected " + std::string(what) + context() + " as an integer in $" + section_ + ", found " +
                     shown_token(t));
        if (v < lo || v > hi)
            lx_.fail(std::string(what) + context() + " in $" + section_ + " is " + std::to_string(v) +
                     ", outside the valid range " + std::to_string(lo) + ".." + std::to_string(hi));
        return v;
    }

    int small_int(const char* what, int lo = INT_MIN) { return static_cast<int>(integer(what, lo, INT_MAX)); }

    double real(const char* what) {
        std::string_view t = token(what);
        std::string_view num = t;
        if (!num.empty() && num[0] == '+') num.remove_prefix(1);  // from_chars refuses a leading '+'
        double v = 0;
        auto [end, ec] = std::from_chars(num.data(), num.data() + num.size(), v);
        if (ec != std::errc() || end != num.data() + num.size() || !std::isfinite(v))
            lx_.fail("expected " + std::string(what) + context() + " as a finite number in $" + section_ + ", found " +
                     shown_token(t));
        return v;
    }

    void begin(const char* section, long long entries = 0) {
        section_ = section;
        entries_ = entries;
        entry_ = 0;
    }

    // A header count that the rest of the file cannot hold is corrupt: refuse it before
    // anything is sized by it. Each entry has at least `tokens` tokens of at least one
    // character and one separator each (the very last one may lack its separator).
    void check_count(long long n, long long tokens, const char* what) {
        const std::uint64_t left = lx_.bytes_left();
        if (left == std::numeric_limits<std::uint64_t>::max()) return;
        const auto per_entry = static_cast<std::uint64_t>(2 * tokens);
        if (static_cast<std::uint64_t>(n) > (left + 1) / per_entry)
            lx_.fail("the $" + section_ + " header announces " + std::to_string(n) + " " + what + ", but only " +
                     std::to_string(left) + " bytes are left in the file and each needs at least " +
                     std::to_string(per_entry) + ": the count is corrupt or the file is truncated");
    }

    void expect_end() {
        entries_ = 0;
        std::string end = "$End" + section_;
        auto t = lx_.next();
        if (!t) lx_.fail("$" + section_ + " section is truncated: expected " + end + ", found end of file");
        if (*t != end)
            lx_.fail("expected " + end + " after the entries announced by the $" + section_ + " header, found " +
                     shown_token(*t) + " (the header count and the entries disagree)");
    }

    void skip_section(const std::string& name) {
        int start = lx_.line();
        std::string end = "$End" + name;
        while (auto t = lx_.next())
            if (*t == end) return;
        lx_.fail_at(start, "section $" + name + " is truncated: expected " + end + " before the end of file");
    }

    void read_format() {
        begin("MeshFormat");
        double version = real("the format version");
        int file_type = small_int("the file type (0 = ASCII, 1 = binary)");
        small_int("the data size");
        if (file_type != 0)
            lx_.fail(
                "binary MSH files are not supported; save the mesh as ASCII (gmsh: Mesh.Binary = 0, or "
                "-format msh41 without -bin)");
        if (std::abs(version - 2.2) < 1e-9)
            version_ = 2;
        else if (std::abs(version - 4.1) < 1e-9)
            version_ = 4;
        else
            lx_.fail("unsupported MSH version " + fmt(version) +
                     "; vfsim reads ASCII MSH 2.2 and 4.1 (gmsh -format msh22 or -format msh41)");
        expect_end();
    }

    void read_physical_names() {
        begin("PhysicalNames");
        long long n = integer("the number of physical names", 0);
        check_count(n, 3, "physical names");
        begin("PhysicalNames", n);
        for (; entry_ < n; ++entry_) {
            int dim = small_int("the dimension of a physical name", 0);
            int tag = small_int("the tag of a physical name");
            if (dim > 3) lx_.fail("physical name dimension " + std::to_string(dim) + " is not 0, 1, 2 or 3");
            std::string name = lx_.quoted("the physical name");
            for (const auto& g : mesh_.groups)
                if (g.dim == dim && (g.tag == tag || g.name == name))
                    lx_.fail("physical group " + shown_token(name) + " (dimension " + std::to_string(dim) + ", tag " +
                             std::to_string(tag) + ") clashes with group " + shown_token(g.name) + " (tag " +
                             std::to_string(g.tag) + ")");
            mesh_.groups.push_back({name, dim, tag});
        }
        expect_end();
    }

    void read_entities() {
        begin("Entities");
        long long count[4];
        count[0] = integer("the number of point entities", 0);
        count[1] = integer("the number of curve entities", 0);
        count[2] = integer("the number of surface entities", 0);
        count[3] = integer("the number of volume entities", 0);
        for (int dim = 0; dim < 4; ++dim) check_count(count[dim], dim == 0 ? 5 : 9, "entities of one dimension");
        for (int dim = 0; dim < 4; ++dim) {
            begin("Entities", count[dim]);
            for (; entry_ < count[dim]; ++entry_) {
                int tag = small_int("an entity tag");
                // Points give a position, higher entities a bounding box; neither is needed.
                for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) real("an entity coordinate");
                long long nphys = integer("the number of physical tags of an entity", 0);
                int phys = 0;  // 0: no physical group, the entity's elements are skipped
                for (long long k = 0; k < nphys; ++k) {
                    int p = small_int("a physical tag");
                    if (k == 0) phys = p;
                }
                if (dim > 0) {
                    long long nb = integer("the number of bounding entities", 0);
                    for (long long k = 0; k < nb; ++k) small_int("a bounding entity tag");
                }
                entity_phys_[{dim, tag}] = phys;
            }
        }
        have_entities_ = true;
        expect_end();
    }

    void add_node_id(long long id) {
        auto [it, fresh] = node_index_.emplace(id, static_cast<int>(node_line_.size()));
        if (!fresh)
            lx_.fail("duplicate node id " + std::to_string(id) + " in $Nodes (first defined at line " +
                     std::to_string(node_line_[it->second]) + ")");
        node_line_.push_back(lx_.line());
        mesh_.node_id.push_back(id);
    }

    void add_coordinates(long long id, double x, double y, double z) {
        if (std::abs(z) > max_abs_z_) {
            max_abs_z_ = std::abs(z);
            max_z_id_ = id;
            max_z_line_ = lx_.line();
        }
        lo_ = lo_.cwiseMin(Vec3(x, y, z));
        hi_ = hi_.cwiseMax(Vec3(x, y, z));
        const Vec3 p(x * scale_, y * scale_, z * scale_);
        if (!p.allFinite())
            lx_.fail("node " + std::to_string(id) + " at (" + fmt(x) + ", " + fmt(y) + ") times the scale " +
                     fmt(scale_) + " is not a finite number of metres");
        mesh_.nodes.push_back(p);
    }

    // Counts are checked against the file size first; the cap covers input of unknown size
    // (a pipe), where a corrupt count must not allocate gigabytes up front.
    void reserve_nodes(long long n) {
        const auto k = static_cast<std::size_t>(std::min(n, 1LL << 20));
        mesh_.nodes.reserve(k);
        mesh_.node_id.reserve(k);
        node_line_.reserve(k);
    }

    void read_nodes() {
        if (have_nodes_) lx_.fail("second $Nodes section");
        begin("Nodes");
        lo_ = Vec3::Constant(std::numeric_limits<double>::infinity());
        hi_ = -lo_;
        if (version_ == 2) {
            long long n = integer("the number of nodes", 0);
            check_count(n, 4, "nodes");
            begin("Nodes", n);
            reserve_nodes(n);
            for (; entry_ < n; ++entry_) {
                long long id = integer("a node id", 1);
                add_node_id(id);
                double x = real("a node x coordinate");
                double y = real("a node y coordinate");
                double z = real("a node z coordinate");
                add_coordinates(id, x, y, z);
            }
        } else {
            long long blocks = integer("the number of node blocks", 0);
            long long total = integer("the number of nodes", 0);
            integer("the minimum node tag");
            integer("the maximum node tag");
            check_count(blocks, 4, "node blocks");
            check_count(total, 4, "nodes");
            reserve_nodes(total);
            std::vector<long long> ids;
            for (long long b = 0; b < blocks; ++b) {
                begin("Nodes");
                int dim = small_int("the entity dimension of a node block", 0);
                small_int("the entity tag of a node block");
                int parametric = small_int("the parametric flag of a node block", 0);
                long long n = integer("the number of nodes in a block", 0);
                check_count(n, 4, "nodes in a block");
                if (dim > 3 || parametric > 1)
                    lx_.fail("bad node block header (entity dimension " + std::to_string(dim) + ", parametric " +
                             std::to_string(parametric) + ")");
                begin("Nodes", n);
                ids.clear();
                for (; entry_ < n; ++entry_) {
                    ids.push_back(integer("a node id", 1));
                    add_node_id(ids.back());
                }
                for (entry_ = 0; entry_ < n; ++entry_) {
                    double x = real("a node x coordinate");
                    double y = real("a node y coordinate");
                    double z = real("a node z coordinate");
                    // Parametric nodes carry one coordinate per dimension of their entity.
                    for (int k = 0; k < (parametric ? dim : 0); ++k) real("a node parametric coordinate");
                    add_coordinates(ids[static_cast<std::size_t>(entry_)], x, y, z);
                }
            }
            if (static_cast<long long>(mesh_.nodes.size()) != total)
                lx_.fail("the $Nodes header announces " + std::to_string(total) + " nodes but its blocks hold " +
                         std::to_string(mesh_.nodes.size()));
        }
        expect_end();
        have_nodes_ = true;
    }

    // The mesh's dimension is that of its highest cells: with tetrahedra it is 3D (cells are
    // the tetrahedra, facets the triangles; lines are not used and dropped), else 2D (cells
    // the triangles, facets the lines), which needs every node in the plane z = 0.
    void assemble_mesh() {
        const bool solid = saw_tetrahedra_;
        mesh_.dim = solid ? 3 : 2;
        if (!solid) {
            // Relative to the mesh's size, so the test is the same in mm or m.
            double extent = mesh_.nodes.empty() ? 0.0 : (hi_ - lo_).maxCoeff();
            if (max_abs_z_ > 1e-12 * extent)
                lx_.fail_at(max_z_line_, "node " + std::to_string(max_z_id_) + " has z = " + fmt(max_abs_z_) +
                                             " while the mesh spans " + fmt(extent) +
                                             ": not a 2D mesh (vfsim needs every node in the plane z = 0 "
                                             "when the mesh has no tetrahedra)");
            for (Vec3& x : mesh_.nodes) x.z() = 0.0;
        }
        Elements& cells = solid ? tets_ : triangles_;
        Elements& facets = solid ? triangles_ : lines_;
        mesh_.cells = std::move(cells.nodes);
        mesh_.cell_tag = std::move(cells.tag);
        mesh_.cell_id = std::move(cells.id);
        mesh_.facets.reserve(facets.nodes.size());
        for (const auto& v : facets.nodes) mesh_.facets.push_back({v[0], v[1], v[2]});
        mesh_.facet_tag = std::move(facets.tag);
        // Groups of a dimension whose elements are not kept (volumes of a 2D mesh, curves of
        // a 3D one) would name nothing.
        const int unused = solid ? 1 : 3;
        std::erase_if(mesh_.groups, [&](const PhysicalGroup& g) { return g.dim == unused; });
    }

    // `who` is built only on failure: this runs once per element.
    template <class Who>
    void check_type(long long type, Who who) {
        if (type == 1 || type == 2 || type == 4 || type == 15) return;
        lx_.fail(who() + " has type " + std::to_string(type) + element_type_name(type) +
                 "; only linear triangles (type 2), linear tetrahedra (type 4), 2-node lines (type 1) and points "
                 "(type 15) are supported");
    }

    // Reads the element's node ids and files it under its physical tag (0: none, skipped).
    void read_element(int type, int phys, long long id) {
        int n = nodes_per_element(type);
        std::array<int, 4> v{-1, -1, -1, -1};
        for (int k = 0; k < n; ++k) {
            long long nid = integer("an element node id");
            auto it = node_index_.find(nid);
            if (it == node_index_.end())
                lx_.fail("element " + std::to_string(id) + " references node id " + std::to_string(nid) +
                         ", which is not in $Nodes (unknown node)");
            v[static_cast<std::size_t>(k)] = it->second;
        }
        if (type == 4) saw_tetrahedra_ = true;  // also without a group: the file is a 3D mesh
        if (phys == 0) return;
        if (type == 4 || type == 2 || type == 1) {
            Elements& e = type == 4 ? tets_ : type == 2 ? triangles_ : lines_;
            e.nodes.push_back(v);
            e.tag.push_back(phys);
            e.id.push_back(id);
        } else {
            mesh_.points.push_back(v[0]);
            mesh_.point_tag.push_back(phys);
        }
    }

    void read_elements() {
        if (have_elements_) lx_.fail("second $Elements section");
        if (!have_nodes_) lx_.fail("$Elements comes before $Nodes; the elements cannot refer to their nodes");
        begin("Elements");
        if (version_ == 2) {
            long long n = integer("the number of elements", 0);
            check_count(n, 4, "elements");
            begin("Elements", n);
            for (; entry_ < n; ++entry_) {
                long long id = integer("an element id");
                long long type = integer("an element type");
                check_type(type, [&] { return "element " + std::to_string(id); });
                long long ntags = integer("the number of element tags", 0, 1000);
                int phys = 0;
                for (long long k = 0; k < ntags; ++k) {
                    int t = small_int("an element tag");
                    if (k == 0) phys = t;
                }
                read_element(static_cast<int>(type), phys, id);
            }
        } else {
            if (!have_entities_)
                lx_.fail("no $Entities section before $Elements; an MSH 4.1 file needs it to give the physical tags");
            long long blocks = integer("the number of element blocks", 0);
            long long total = integer("the number of elements", 0);
            integer("the minimum element tag");
            integer("the maximum element tag");
            check_count(blocks, 4, "element blocks");
            check_count(total, 2, "elements");
            long long seen = 0;
            for (long long b = 0; b < blocks; ++b) {
                begin("Elements");
                int dim = small_int("the entity dimension of an element block", 0);
                int tag = small_int("the entity tag of an element block");
                long long type = integer("the element type of a block");
                long long n = integer("the number of elements in a block", 0);
                check_count(n, 2, "elements in a block");
                check_type(type, [&] {
                    return "the element block of entity (dimension " + std::to_string(dim) + ", tag " +
                           std::to_string(tag) + ")";
                });
                auto it = entity_phys_.find({dim, tag});
                if (it == entity_phys_.end())
                    lx_.fail("element block refers to entity (dimension " + std::to_string(dim) + ", tag " +
                             std::to_string(tag) + "), which is not in $Entities");
                begin("Elements", n);
                for (; entry_ < n; ++entry_) {
                    long long id = integer("an element id");
                    read_element(static_cast<int>(type), it->second, id);
                }
                seen += n;
            }
            if (seen != total)
                lx_.fail("the $Elements header announces " + std::to_string(total) + " elements but its blocks hold " +
                         std::to_string(seen));
        }
        expect_end();
        have_elements_ = true;
    }

    // Elements of one type as read, before the mesh's dimension decides what they are.
    struct Elements {
        std::vector<std::array<int, 4>> nodes;  // unused entries -1
        std::vector<int> tag;
        std::vector<long long> id;
    };

    Lexer lx_;
    double scale_;
    Mesh mesh_;
    Elements tets_, triangles_, lines_;
    bool saw_tetrahedra_ = false;
    int version_ = 0;  // 2 or 4
    std::string section_;
    long long entries_ = 0, entry_ = 0;
    bool have_nodes_ = false, have_elements_ = false, have_entities_ = false;
    std::unordered_map<long long, int> node_index_;   // file node id → 0-based index
    std::vector<int> node_line_;                      // line each node id was read from
    std::map<std::pair<int, int>, int> entity_phys_;  // (dim, entity tag) → first physical tag
    Vec3 lo_, hi_;
    double max_abs_z_ = 0;
    long long max_z_id_ = 0;
    int max_z_line_ = 0;
};

}  // namespace

Mesh parse_gmsh(std::istream& in, const std::string& source_name, double scale) {
    if (!(scale > 0) || !std::isfinite(scale))
        throw Error("mesh " + source_name + ": the scale must be a positive number, got " + fmt(scale));
    return Parser(in, source_name, scale).run();
}

Mesh read_gmsh(const std::filesystem::path& file, double scale) {
    // Only a regular file: its size bounds every count and every line (a device such as
    // /dev/zero or an endless pipe has no size to bound them by).
    require_regular_file(file, "cannot open mesh file", /*allow_fifo=*/false);
    std::ifstream in(file);
    if (!in) throw Error("cannot open mesh file '" + file.string() + "' (check its permissions)");
    return parse_gmsh(in, file.string(), scale);
}

}  // namespace vfsim
