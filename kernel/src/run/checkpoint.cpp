#include "run/checkpoint.hpp"

#include <cstring>
#include <type_traits>

#include <vfsim/error.hpp>

#include "io/hash.hpp"

namespace vfsim {

namespace {

constexpr char magic[8] = {'V', 'F', 'S', 'I', 'M', 'C', 'K', 'P'};
constexpr std::uint32_t byte_order_mark = 0x01020304u;

class Writer {
public:
    template <class T>
    requires std::is_trivially_copyable_v<T>
    void pod(const T& x) {
        const auto* p = reinterpret_cast<const char*>(&x);
        out_.append(p, sizeof x);
    }
    void text(const std::string& s) {
        pod(static_cast<std::uint64_t>(s.size()));
        out_.append(s);
    }
    void doubles(const double* p, std::size_t n) {
        pod(static_cast<std::uint64_t>(n));
        out_.append(reinterpret_cast<const char*>(p), n * sizeof(double));
    }
    void doubles(const std::vector<double>& v) { doubles(v.data(), v.size()); }
    void vector(const Vector& v) { doubles(v.data(), static_cast<std::size_t>(v.size())); }
    std::string& str() { return out_; }

private:
    std::string out_;
};

class Reader {
public:
    Reader(const std::string& bytes, std::size_t begin, std::size_t end, const std::filesystem::path& file)
        : s_(bytes), pos_(begin), end_(end), file_(file) {}
    template <class T>
    requires std::is_trivially_copyable_v<T> T pod() {
        T x;
        need(sizeof x);
        std::memcpy(&x, s_.data() + pos_, sizeof x);
        pos_ += sizeof x;
        return x;
    }
    std::string text() {
        const auto n = count(1);
        std::string t = s_.substr(pos_, n);
        pos_ += n;
        return t;
    }
    std::vector<double> doubles() {
        const auto n = count(sizeof(double));
        std::vector<double> v(n);
        if (n) std::memcpy(v.data(), s_.data() + pos_, n * sizeof(double));
        pos_ += n * sizeof(double);
        return v;
    }
    Vector vector() {
        const std::vector<double> d = doubles();
        return Eigen::Map<const Vector>(d.data(), static_cast<Eigen::Index>(d.size()));
    }
    void done() const {
        if (pos_ != end_) corrupt("unexpected bytes after the last field");
    }
    [[noreturn]] void corrupt(const std::string& why) const {
        throw Error("checkpoint '" + file_.string() + "' is corrupt: " + why);
    }

private:
    void need(std::size_t n) const {
        if (n > end_ - pos_) corrupt("it ends early");
    }
    std::size_t count(std::size_t elem) {
        const auto n = pod<std::uint64_t>();
        if (n > (end_ - pos_) / elem) corrupt("a length runs past the end");
        return static_cast<std::size_t>(n);
    }
    const std::string& s_;
    std::size_t pos_, end_;
    const std::filesystem::path& file_;
};

std::uint64_t payload_hash(const char* p, std::size_t n) {
    Fnv1a64 h;
    h.bytes(p, n);
    return h.digest();
}

}  // namespace

std::string encode_checkpoint(const Checkpoint& c) {
    Writer w;
    w.pod(c.deck_hash), w.pod(c.mesh_hash), w.pod(c.checkpoint_every);
    w.pod(c.step), w.pod(c.t);
    w.vector(c.u), w.vector(c.v), w.vector(c.a);
    w.vector(c.u_static);
    w.pod(static_cast<std::uint64_t>(c.pressures.size()));
    for (const auto& p : c.pressures) w.doubles(p);
    w.doubles(c.signals);
    w.pod(static_cast<std::uint8_t>(c.newton_cache.factorised));
    w.pod(static_cast<std::uint8_t>(c.newton_cache.refresh));
    w.pod(static_cast<std::int64_t>(c.newton_cache.factorisations));
    w.pod(static_cast<std::int64_t>(c.newton_cache.fallbacks));
    w.doubles(c.klu.pivot_values), w.doubles(c.klu.last_values);
    w.pod(static_cast<std::int64_t>(c.klu.full)), w.pod(static_cast<std::int64_t>(c.klu.refactor));
    w.doubles(c.contact_slopes);
    w.pod(c.newton_iterations_total), w.pod(c.cut_steps);
    w.pod(c.series_bytes), w.pod(c.series_rows), w.pod(c.series_hash);
    w.pod(static_cast<std::uint64_t>(c.fields.size()));
    for (const auto& e : c.fields) w.pod(static_cast<std::int64_t>(e.step)), w.pod(e.time), w.text(e.file);
    w.pod(static_cast<std::uint64_t>(c.summary.size()));
    for (const auto& [key, value] : c.summary) {
        w.text(key);
        w.pod(static_cast<std::uint8_t>(value.index()));
        std::visit(
            [&w](const auto& x) {
                using T = std::decay_t<decltype(x)>;
                if constexpr (std::is_same_v<T, std::string>)
                    w.text(x);
                else if constexpr (std::is_same_v<T, bool>)
                    w.pod(static_cast<std::uint8_t>(x));
                else
                    w.pod(x);
            },
            value);
    }
    w.pod(static_cast<std::uint64_t>(c.coupling_states.size()));
    for (const auto& s : c.coupling_states) w.text(s);
    w.doubles(c.history);
    w.pod(static_cast<std::uint64_t>(c.post_states.size()));
    for (const auto& s : c.post_states) w.text(s);

    const std::string& payload = w.str();
    Writer file;
    file.str().append(magic, sizeof magic);
    file.pod(Checkpoint::format_version), file.pod(byte_order_mark);
    file.pod(static_cast<std::uint64_t>(payload.size()));
    file.str() += payload;
    file.pod(payload_hash(payload.data(), payload.size()));
    return std::move(file.str());
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::filesystem::path& file) {
    constexpr std::size_t head = sizeof magic + 4 + 4 + 8;
    if (bytes.size() < head || std::memcmp(bytes.data(), magic, sizeof magic) != 0)
        throw Error("'" + file.string() + "' is not a vfsim checkpoint");
    Reader h(bytes, sizeof magic, head, file);
    const auto version = h.pod<std::uint32_t>();
    if (version != Checkpoint::format_version)
        throw Error("checkpoint '" + file.string() + "' has format version " + std::to_string(version) +
                    "; this vfsim reads version " + std::to_string(Checkpoint::format_version));
    if (h.pod<std::uint32_t>() != byte_order_mark)
        throw Error("checkpoint '" + file.string() + "' was written on a machine of another byte order");
    const auto size = h.pod<std::uint64_t>();
    const std::size_t have = bytes.size() >= head + 8 ? bytes.size() - head - 8 : 0;
    if (bytes.size() < head + 8 || size != have)
        throw Error("checkpoint '" + file.string() + "' is truncated or corrupt (" + std::to_string(have) +
                    " payload bytes; the header says " + std::to_string(size) + ")");
    const std::size_t end = head + static_cast<std::size_t>(size);
    std::uint64_t stored;
    std::memcpy(&stored, bytes.data() + end, sizeof stored);
    if (stored != payload_hash(bytes.data() + head, static_cast<std::size_t>(size)))
        throw Error("checkpoint '" + file.string() + "' is corrupt (its checksum does not match)");

    Reader r(bytes, head, end, file);
    Checkpoint c;
    c.deck_hash = r.pod<std::uint64_t>(), c.mesh_hash = r.pod<std::uint64_t>();
    c.checkpoint_every = r.pod<std::int64_t>();
    c.step = r.pod<std::int64_t>(), c.t = r.pod<double>();
    c.u = r.vector(), c.v = r.vector(), c.a = r.vector();
    c.u_static = r.vector();
    const auto npt = r.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < npt; ++i) c.pressures.push_back(r.doubles());
    c.signals = r.doubles();
    c.newton_cache.factorised = r.pod<std::uint8_t>() != 0;
    c.newton_cache.refresh = r.pod<std::uint8_t>() != 0;
    c.newton_cache.factorisations = static_cast<long>(r.pod<std::int64_t>());
    c.newton_cache.fallbacks = static_cast<long>(r.pod<std::int64_t>());
    c.klu.pivot_values = r.doubles(), c.klu.last_values = r.doubles();
    c.klu.full = static_cast<int>(r.pod<std::int64_t>()), c.klu.refactor = static_cast<int>(r.pod<std::int64_t>());
    c.contact_slopes = r.doubles();
    c.newton_iterations_total = r.pod<std::int64_t>(), c.cut_steps = r.pod<std::int64_t>();
    c.series_bytes = r.pod<std::uint64_t>(), c.series_rows = r.pod<std::uint64_t>();
    c.series_hash = r.pod<std::uint64_t>();
    const auto nf = r.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < nf; ++i) {
        VtuSeries::Entry e;
        e.step = static_cast<int>(r.pod<std::int64_t>());
        e.time = r.pod<double>();
        e.file = r.text();
        c.fields.push_back(std::move(e));
    }
    const auto ns = r.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < ns; ++i) {
        std::string key = r.text();
        switch (r.pod<std::uint8_t>()) {
            case 0: c.summary.emplace_back(std::move(key), r.pod<double>()); break;
            case 1: c.summary.emplace_back(std::move(key), r.pod<std::int64_t>()); break;
            case 2: c.summary.emplace_back(std::move(key), r.text()); break;
            case 3: c.summary.emplace_back(std::move(key), r.pod<std::uint8_t>() != 0); break;
            default: r.corrupt("a summary value of unknown type");
        }
    }
    const auto nc = r.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < nc; ++i) c.coupling_states.push_back(r.text());
    c.history = r.doubles();
    const auto np = r.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < np; ++i) c.post_states.push_back(r.text());
    r.done();
    return c;
}

std::uint64_t mesh_hash(const Mesh& m) {
    Fnv1a64 h;
    h.value(static_cast<std::uint64_t>(m.nodes.size()));
    // The used entries only, and z and the dimension only in 3D: a 2D mesh hashes as it did
    // before meshes had a dimension, so its checkpoints stay valid.
    const bool solid = m.dim == 3;
    if (solid) h.value(static_cast<std::int64_t>(m.dim));
    for (const Vec3& x : m.nodes) {
        h.value(x.x()), h.value(x.y());
        if (solid) h.value(x.z());
    }
    h.value(static_cast<std::uint64_t>(m.cells.size()));
    for (const auto& t : m.cells) h.bytes(t.data(), sizeof(int) * static_cast<std::size_t>(m.nodes_per_cell()));
    h.values(m.cell_tag);
    h.value(static_cast<std::uint64_t>(m.facets.size()));
    for (const auto& l : m.facets) h.bytes(l.data(), sizeof(int) * static_cast<std::size_t>(m.nodes_per_facet()));
    h.values(m.facet_tag);
    h.values(m.points);
    h.values(m.point_tag);
    h.value(static_cast<std::uint64_t>(m.groups.size()));
    for (const PhysicalGroup& g : m.groups) h.text(g.name), h.value(g.dim), h.value(g.tag);
    return h.digest();
}

std::uint64_t text_hash(const std::string& s) {
    Fnv1a64 h;
    h.bytes(s.data(), s.size());
    return h.digest();
}

}  // namespace vfsim
