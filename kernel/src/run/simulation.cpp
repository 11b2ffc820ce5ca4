#include "run/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include <vfsim/error.hpp>

#include "drivers/static_solve.hpp"
#include "input/suggest.hpp"
#include "io/atomic_file.hpp"
#include "io/summary.hpp"
#include "io/timeseries.hpp"
#include "io/vtu_writer.hpp"
#include "mesh/gmsh_reader.hpp"
#include "run/checkpoint.hpp"
#include "run/interrupt.hpp"
#include "run/kernel_sections.hpp"
#include "run/step_view.hpp"
#include "run/surface_chain.hpp"

namespace vfsim {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// Deck access helpers: every message names the place in the deck.

namespace {

toml::table* table_at(const Deck& deck, toml::table& parent, const std::string& key, const std::string& context) {
    toml::node* n = parent.get(key);
    if (!n) return nullptr;
    if (!n->is_table()) throw Error(deck.where(*n) + ": '" + key + "' in " + context + " must be a table");
    return n->as_table();
}

std::vector<toml::table*> tables_at(const Deck& deck, toml::table& parent, const std::string& key) {
    std::vector<toml::table*> out;
    toml::node* n = parent.get(key);
    if (!n) return out;
    if (n->is_table()) return {n->as_table()};
    toml::array* arr = n->as_array();
    if (!arr) throw Error(deck.where(*n) + ": '" + key + "' must be an array of tables ([[" + key + "]])");
    for (auto& e : *arr) {
        if (!e.is_table()) throw Error(deck.where(e) + ": every entry of '" + key + "' must be a table");
        out.push_back(e.as_table());
    }
    return out;
}

toml::table empty_table;

/// Section table or an empty one (so defaults apply and are written to the resolved deck).
toml::table& section(const Deck& deck, toml::table& root, const std::string& key) {
    if (toml::table* t = table_at(deck, root, key, "the deck")) return *t;
    root.insert_or_assign(key, toml::table{});
    return *root.get(key)->as_table();
}

/// `type = "..."` of a plugin table, checked against the registry (lists the valid types).
const TypeEntry& plugin_entry(const Deck& deck, const Registry& reg, toml::table& t, Kind kind,
                              const std::string& context) {
    toml::node* n = t.get("type");
    if (!n) throw Error(deck.where(t) + ": " + context + " needs a key 'type' naming a " + to_string(kind) + " law");
    auto name = n->value<std::string>();
    if (!name) throw Error(deck.where(*n) + ": 'type' in " + context + " must be a string");
    if (const TypeEntry* e = reg.find(kind, *name)) return *e;
    std::string msg = deck.where(*n) + ": ";
    try {
        reg.find_or_throw(kind, *name);
    } catch (const Error& err) {
        msg += err.what();
    }
    auto close = closest_names(*name, reg.names(kind));
    if (!close.empty()) msg += "; did you mean '" + close.front() + "'?";
    throw Error(msg);
}

template <class T>
std::shared_ptr<T> make_plugin(const Deck& deck, const Registry& reg, toml::table& t, const std::string& context,
                               const std::vector<std::string>& extra = {}) {
    const TypeEntry& e = plugin_entry(deck, reg, t, KindOf<T>::value, context);
    std::vector<std::string> keys = extra;
    keys.push_back("type");
    ParamValues v = deck.validate(t, e.params, context + " (" + e.name + ")", keys);
    try {
        return reg.create<T>(e.name, v);
    } catch (const Error& err) {
        throw Error(deck.where(t) + ": " + context + " (" + e.name + "): " + err.what());
    }
}

std::string fmt(double x, int digits = 6) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return buf;
}

}  // namespace

void load_deck_plugins(PluginManager& pm, Deck& deck) {
    toml::table* t = table_at(deck, deck.root(), "plugins", "the deck");
    if (!t) return;
    for (auto& [k, node] : *t) {
        const std::string key(k.str());
        if (key != "paths" && key != "load") {
            auto close = closest_names(key, {"paths", "load"});
            throw Error(deck.where(node) + ": unknown key '" + key + "' in [plugins]" +
                        (close.empty() ? "" : "; did you mean '" + close.front() + "'?") + " valid keys: load, paths");
        }
        toml::array* arr = node.as_array();
        if (!arr) throw Error(deck.where(node) + ": [plugins] " + key + " must be an array of strings");
        for (auto& e : *arr) {
            auto s = e.value<std::string>();
            if (!s) throw Error(deck.where(e) + ": [plugins] " + key + " must be an array of strings");
            fs::path p(*s);
            if (p.is_relative()) p = deck.dir() / p;
            try {
                if (key == "paths")
                    pm.load_folder(p);
                else
                    pm.load_library(p);
            } catch (const Error& err) {
                throw Error(deck.where(e) + ": " + err.what());
            }
        }
    }
}

// ---------------------------------------------------------------------------------------

struct Probe {
    std::string name;
    int node;
};

struct Simulation::Impl {
    // settings
    bool dynamic = false;
    double dt = 0, t_end = 0;
    double gamma = 0.5, beta = 0.25;
    NewtonSettings newton;
    bool cut_step = false;  ///< [failure] policy = "cut_step"
    int max_cuts = 4;       ///< [failure] max_cuts
    int load_steps = 1;
    int fields_every = 0;
    std::vector<Probe> probes;
    // glottis
    bool has_glottis = false;
    double half_gap = 3e-4, contact_offset = 3e-5;
    bool y_max_swollen = false;
    double y_mid = NAN, y_contact = NAN;
    // flow
    std::shared_ptr<Flow> flow;
    std::vector<int> chain;  ///< ordered surface nodes of the flow (or contact) group
    std::vector<std::pair<std::string, int>> chain_points;
    int pressure_term = -1;
    // contact
    bool has_contact = false;
    // tractions active only in one phase
    std::vector<std::pair<int, std::string>> traction_phase;
    // postprocessors, in deck order
    std::vector<std::shared_ptr<Postprocessor>> post;
};

Simulation::~Simulation() = default;

Simulation::Simulation(PluginManager& plugins, Deck deck) : deck_(std::move(deck)), impl_(new Impl) {
    const Registry& reg = plugins.registry();
    toml::table& root = deck_.root();
    Impl& m = *impl_;

    for (auto& [k, node] : root) {
        const std::string key(k.str());
        const auto& keys = sections::top_level_keys();
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
            auto close = closest_names(key, keys);
            std::string valid;
            for (const auto& s : keys) valid += (valid.empty() ? "" : ", ") + s;
            throw Error(deck_.where(node) + ": unknown section '" + key + "'" +
                        (close.empty() ? "" : "; did you mean '" + close.front() + "'?") + " valid sections: " + valid);
        }
    }

    // [mesh]
    toml::table* mesh_t = table_at(deck_, root, "mesh", "the deck");
    if (!mesh_t) throw Error(deck_.file().string() + ": the deck has no [mesh] section (file = \"...\")");
    ParamValues mv = deck_.validate(*mesh_t, sections::mesh(), "[mesh]");
    fs::path mesh_file = mv.string("file");
    if (mesh_file.is_relative()) mesh_file = deck_.dir() / mesh_file;
    Mesh mesh;
    try {
        mesh = read_gmsh(mesh_file, mv.real("scale"));
    } catch (const Error& e) {
        throw Error(deck_.where(*mesh_t->get("file")) + ": " + e.what());
    }
    system_ = std::make_unique<System>(std::move(mesh));
    System& sys = *system_;
    const Mesh& msh = sys.mesh();
    auto in_deck = [&](const toml::node& n, auto&& fn) {
        try {
            return fn();
        } catch (const Error& e) {
            throw Error(deck_.where(n) + ": " + e.what());
        }
    };

    // [time], [newmark], [newton], [static], [model], [output]
    if (toml::table* t = table_at(deck_, root, "time", "the deck")) {
        ParamValues v = deck_.validate(*t, sections::time(), "[time]");
        m.dt = v.real("dt");
        m.t_end = v.real("t_end");
        m.dynamic = m.t_end > 0;
    }
    {
        ParamValues v = deck_.validate(section(deck_, root, "newmark"), sections::newmark(), "[newmark]");
        m.gamma = v.real("gamma"), m.beta = v.real("beta");
        v = deck_.validate(section(deck_, root, "newton"), sections::newton(), "[newton]");
        m.newton.abs_tol = v.real("abs_tol");
        m.newton.rel_tol = v.real("rel_tol");
        m.newton.max_iterations = static_cast<int>(v.integer("max_iterations"));
        m.newton.divergence_window = static_cast<int>(v.integer("divergence_window"));
        m.newton.reuse_jacobian = v.string("jacobian") == "reuse";
        m.newton.refresh_ratio = v.real("refresh_ratio");
        v = deck_.validate(section(deck_, root, "static"), sections::statics(), "[static]");
        m.load_steps = static_cast<int>(v.integer("load_steps"));
    }
    {
        ParamValues v = deck_.validate(section(deck_, root, "failure"), sections::failure(), "[failure]");
        m.cut_step = v.string("policy") == "cut_step";
        m.max_cuts = static_cast<int>(v.integer("max_cuts"));
    }
    const bool reference_density =
        deck_.validate(section(deck_, root, "model"), sections::model(), "[model]").string("density") == "reference";
    {
        toml::table& ot = section(deck_, root, "output");
        ParamValues v = deck_.validate(ot, sections::output(), "[output]");
        m.fields_every = static_cast<int>(v.integer("fields_every"));
        std::stringstream ss(v.string("probes"));
        std::string name;
        while (std::getline(ss, name, ',')) {
            name.erase(0, name.find_first_not_of(' '));
            name.erase(name.find_last_not_of(' ') + 1);
            if (name.empty()) continue;
            auto pts = in_deck(*ot.get("probes"), [&] { return msh.nodes_of(name, 0); });
            if (pts.size() != 1)
                throw Error(deck_.where(*ot.get("probes")) + ": probe group '" + name + "' must hold exactly one point");
            m.probes.push_back({name, pts.front()});
        }
    }

    // [[region]]: cells + material (+ viscosity)
    auto regions = tables_at(deck_, root, "region");
    if (regions.empty()) throw Error(deck_.file().string() + ": the deck has no [[region]] (cells + material)");
    for (size_t i = 0; i < regions.size(); ++i) {
        toml::table& t = *regions[i];
        const std::string ctx = "[[region]] #" + std::to_string(i + 1);
        ParamValues v = deck_.validate(t, sections::region(), ctx, {"material", "viscosity"});
        Region r;
        r.name = v.string("cells");
        r.cells = in_deck(*t.get("cells"), [&] { return msh.cells_of(r.name); });
        toml::table* mt = table_at(deck_, t, "material", ctx);
        if (!mt) throw Error(deck_.where(t) + ": " + ctx + " needs a material = { type = \"...\", ... }");
        r.material = make_plugin<Material>(deck_, reg, *mt, ctx + " material");
        if (toml::table* vt = table_at(deck_, t, "viscosity", ctx))
            r.viscosity = make_plugin<Viscosity>(deck_, reg, *vt, ctx + " viscosity");
        r.density = reference_density ? r.material->reference_density() : r.material->current_density();
        sys.add_region(std::move(r));
    }

    // [[dirichlet]]
    auto dirichlet = tables_at(deck_, root, "dirichlet");
    for (size_t i = 0; i < dirichlet.size(); ++i) {
        toml::table& t = *dirichlet[i];
        const std::string ctx = "[[dirichlet]] #" + std::to_string(i + 1);
        ParamValues v = deck_.validate(t, sections::dirichlet(), ctx);
        const toml::node* comp_node = t.get("components");
        const std::array<bool, 3> c = in_deck(comp_node ? *comp_node : static_cast<const toml::node&>(t),
                                              [&] { return sys.dofs().components(v.string("components")); });
        if (v.string("facets").empty() == v.string("points").empty())
            throw Error(deck_.where(t) + ": " + ctx + " needs exactly one of 'facets' or 'points'");
        if (!v.string("facets").empty())
            sys.constrain(in_deck(*t.get("facets"), [&] { return msh.nodes_of(v.string("facets"), msh.dim - 1); }), c);
        else
            sys.constrain(in_deck(*t.get("points"), [&] { return msh.nodes_of(v.string("points"), 0); }), c);
    }

    // [[surface]]: a surface law on a facet group
    auto surfaces = tables_at(deck_, root, "surface");
    for (size_t i = 0; i < surfaces.size(); ++i) {
        toml::table& t = *surfaces[i];
        const std::string ctx = "[[surface]] #" + std::to_string(i + 1);
        ParamValues v = deck_.validate(t, sections::surface(), ctx, {"law"});
        SurfaceTerm s;
        s.name = v.string("facets");
        s.facets = in_deck(*t.get("facets"), [&] { return sys.facet_group(s.name); });
        toml::table* lt = table_at(deck_, t, "law", ctx);
        if (!lt) throw Error(deck_.where(t) + ": " + ctx + " needs a law = { type = \"...\", ... }");
        s.law = make_plugin<SurfaceLaw>(deck_, reg, *lt, ctx + " law");
        in_deck(*lt, [&] { sys.add_surface(std::move(s)); });
    }

    // [[traction]]: dead loads
    auto tractions = tables_at(deck_, root, "traction");
    for (size_t i = 0; i < tractions.size(); ++i) {
        toml::table& t = *tractions[i];
        const std::string ctx = "[[traction]] #" + std::to_string(i + 1);
        ParamValues v = deck_.validate(t, sections::traction(), ctx);
        const auto& val = v.real_list("value");
        if (val.size() != static_cast<size_t>(msh.dim))
            throw Error(deck_.where(*t.get("value")) + ": 'value' in " + ctx +
                        (msh.dim == 3 ? " needs 3 entries [t_x, t_y, t_z] on a 3D mesh" : " needs 2 entries [t_x, t_y]"));
        TractionTerm tt;
        tt.name = v.string("facets");
        tt.facets = in_deck(*t.get("facets"), [&] { return sys.facet_group(tt.name); });
        tt.nodal_traction.assign(msh.nodes.size(), Vec3::Zero());
        const Vec3 value(val[0], val[1], msh.dim == 3 ? val[2] : 0.0);
        for (int n : msh.nodes_of(tt.name, msh.dim - 1)) tt.nodal_traction[n] = value;
        m.traction_phase.emplace_back(static_cast<int>(i), v.string("active"));
        sys.add_traction(std::move(tt));
    }

    // [glottis], [flow], [contact]
    toml::table* flow_t = table_at(deck_, root, "flow", "the deck");
    toml::table* contact_t = table_at(deck_, root, "contact", "the deck");
    m.has_glottis = flow_t || contact_t;
    if (m.has_glottis) {
        ParamValues v = deck_.validate(section(deck_, root, "glottis"), sections::glottis(), "[glottis]");
        m.half_gap = v.real("half_gap");
        m.contact_offset = v.real("contact_offset");
        m.y_max_swollen = v.string("y_max_from") == "swollen";
    } else if (root.get("glottis")) {
        throw Error(deck_.where(*root.get("glottis")) + ": [glottis] is only used with a [flow] or a [contact]");
    }
    auto facets_key = [&](toml::table& t, const std::string& ctx) {
        toml::node* n = t.get("facets");
        if (!n || !n->value<std::string>())
            throw Error(deck_.where(t) + ": " + ctx + " needs facets = \"<line group>\"");
        return std::make_pair(*n->value<std::string>(), n);
    };
    if (flow_t) {
        // Named copies, not a structured binding: C++20 lambdas may not capture bindings in clang 14.
        const auto facets_of_flow = facets_key(*flow_t, "[flow]");
        const std::string group = facets_of_flow.first;
        toml::node* const node = facets_of_flow.second;
        m.flow = make_plugin<Flow>(deck_, reg, *flow_t, "[flow]", {"facets"});
        std::vector<int> facets = in_deck(*node, [&] { return sys.facet_group(group); });
        m.chain = in_deck(*node, [&] { return order_surface_chain(msh, sys.facets(), facets, group); });
        for (const auto& g : msh.groups)
            if (g.dim == 0)
                for (int p : msh.points_of(g.name)) {
                    auto it = std::find(m.chain.begin(), m.chain.end(), msh.points[p]);
                    if (it != m.chain.end()) m.chain_points.emplace_back(g.name, static_cast<int>(it - m.chain.begin()));
                }
        PressureTerm pt;
        pt.name = group;
        pt.facets = facets;
        m.pressure_term = static_cast<int>(sys.pressures().size());
        sys.add_pressure(std::move(pt));
    }
    if (contact_t) {
        const auto facets_of_contact = facets_key(*contact_t, "[contact]");
        const std::string group = facets_of_contact.first;
        toml::node* const node = facets_of_contact.second;
        ContactTerm ct;
        ct.name = group;
        ct.law = make_plugin<Contact>(deck_, reg, *contact_t, "[contact]", {"facets"});
        ct.facets = in_deck(*node, [&] { return sys.facet_group(group); });
        if (m.chain.empty())
            m.chain = in_deck(*node, [&] { return order_surface_chain(msh, sys.facets(), ct.facets, group); });
        sys.add_contact(std::move(ct));
        m.has_contact = true;
    }
    // [[postprocess]]: measures observed at every stored level
    auto post = tables_at(deck_, root, "postprocess");
    for (size_t i = 0; i < post.size(); ++i)
        m.post.push_back(make_plugin<Postprocessor>(deck_, reg, *post[i], "[[postprocess]] #" + std::to_string(i + 1)));

    if (m.dynamic && m.t_end < m.dt)
        throw Error(deck_.where(*root.get("time")) + ": [time] t_end = " + fmt(m.t_end) + " s is shorter than dt = " +
                    fmt(m.dt) + " s");
    // The step counter is an int: refuse a grid it cannot count rather than wrap to 0 steps.
    if (m.dynamic && std::round(m.t_end / m.dt) > static_cast<double>(std::numeric_limits<int>::max()))
        throw Error(deck_.where(*root.get("time")) + ": [time] t_end / dt = " + fmt(m.t_end / m.dt) +
                    " steps is more than the " + std::to_string(std::numeric_limits<int>::max()) +
                    " a run can take; raise dt or shorten t_end");
    sys.finalize();
}

// ---------------------------------------------------------------------------------------

namespace {

struct ContactMeasure {
    double force = 0;   ///< N/m per unit depth
    double length = 0;  ///< m
};

ContactMeasure contact_measure(const System& sys, const ContactTerm& c, const Vector& u) {
    ContactMeasure cm;
    if (!std::isfinite(c.plane)) return cm;
    const auto& X = sys.mesh().nodes;
    auto p_at = [&](int n) {
        double p, dp;
        const Vec3 x = X[n] + sys.dofs().node_vector(u, n);
        c.law->pressure(x.dot(c.normal) - c.plane, p, dp);
        return p;
    };
    for (int f : c.facets) {
        const auto& of = sys.facets()[f];
        const double pa = p_at(of.a), pb = p_at(of.b);
        cm.force += of.measure * 0.5 * (pa + pb);
        if (std::max(pa, pb) > 0) cm.length += of.measure;
    }
    return cm;
}

class Log {
public:
    /// `append`: a restarted run continues the log of the run it continues.
    Log(const fs::path& file, bool append) : out_(file, append ? std::ios::app : std::ios::trunc) {}
    void line(const std::string& s) {
        std::cerr << s << "\n";
        out_ << s << "\n";
        out_.flush();
    }

private:
    std::ofstream out_;
};

/// Postprocessor results into the summary and the averaged-fields file.
class RunResults final : public Results {
public:
    explicit RunResults(Summary& s) : summary_(s) {}
    void scalar(const std::string& key, double value) override { summary_.set(key, value); }
    void cell_field(const std::string& name, const std::vector<double>& values) override {
        fields_.emplace_back(name, values);
    }
    const std::vector<std::pair<std::string, std::vector<double>>>& fields() const { return fields_; }

private:
    Summary& summary_;
    std::vector<std::pair<std::string, std::vector<double>>> fields_;
};

/// A new run into a folder that holds an earlier one's results removes them first, summary.json
/// (the sign of a finished run) before anything else: a run killed early must not leave the
/// old "completed" summary and time series beside its own deck. Only the files a run writes
/// are touched; anything else in the folder stays.
void remove_previous_results(const fs::path& out_dir) {
    std::error_code ec;
    for (const char* f : {"summary.json", "timing.json", "timeseries.csv", "timeseries.csv.partial",
                          "static_surface.csv", "averages.vtu", "fields.pvd", "checkpoint.bin", "checkpoint.bin.partial"})
        fs::remove(out_dir / f, ec);
    const fs::path fields = out_dir / "fields";
    if (!fs::is_directory(fields, ec)) return;
    std::vector<fs::path> old;
    for (const auto& e : fs::directory_iterator(fields, ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("step_", 0) == 0 && e.path().extension() == ".vtu") old.push_back(e.path());
    }
    for (const fs::path& f : old) fs::remove(f, ec);
}

std::string residual_history(const NewtonRecord& r) {
    if (r.residuals.empty()) return "none (the first evaluation failed)";
    std::string s;
    for (size_t k = 0; k < r.residuals.size(); ++k) s += (k ? ", " : "") + fmt(r.residuals[k], 4);
    return s;
}

/// A word for a shell command line, quoted only when it needs to be.
std::string shell_word(const std::string& w) {
    const bool plain = !w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789_-+=.,/:@%") == std::string::npos;
    if (plain) return w;
    std::string q = "'";
    for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string read_whole_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw Error("cannot read '" + p.string() + "': " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (!in && !in.eof()) throw Error("cannot read '" + p.string() + "'");
    return std::move(ss).str();
}

/// What a restart continues: the checkpoint and the timeseries text up to its level, both
/// checked before anything in the output folder is touched.
struct RestartInput {
    Checkpoint ck;
    std::string series_prefix;
};

RestartInput read_restart(const fs::path& out_dir, std::uint64_t deck_hash, std::uint64_t mesh_h) {
    const fs::path file = out_dir / "checkpoint.bin";
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        throw Error("cannot restart: there is no checkpoint '" + file.string() +
                    "' (a run writes one with --checkpoint-every N and when interrupted)");
    RestartInput in;
    in.ck = decode_checkpoint(read_whole_file(file), file);
    const Checkpoint& ck = in.ck;
    const bool deck_changed = ck.deck_hash != deck_hash, mesh_changed = ck.mesh_hash != mesh_h;
    if (deck_changed || mesh_changed) {
        std::string what = deck_changed && mesh_changed ? "the resolved deck and the mesh differ"
                           : deck_changed ? "the resolved deck differs (a value in the deck or a --set changed)"
                                          : "the mesh differs (the mesh file changed)";
        throw Error("cannot restart from '" + file.string() + "': " + what +
                    " from the run that wrote it; restart with the same deck, mesh and --set options, "
                    "or start a new run without --restart");
    }
    // The rows up to the checkpoint: in timeseries.csv.partial if the run was killed, in
    // timeseries.csv if it stopped cleanly. The hash tells which one (if either) is right.
    const fs::path final_file = out_dir / "timeseries.csv";
    fs::path partial = final_file;
    partial += ".partial";
    for (const fs::path& p : {partial, final_file}) {
        if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) < ck.series_bytes) continue;
        std::ifstream f(p, std::ios::binary);
        std::string prefix(static_cast<std::size_t>(ck.series_bytes), '\0');
        if (!f.read(prefix.data(), static_cast<std::streamsize>(prefix.size()))) continue;
        if (text_hash(prefix) != ck.series_hash) continue;
        in.series_prefix = std::move(prefix);
        return in;
    }
    throw Error("cannot restart from '" + file.string() + "': neither '" + partial.string() + "' nor '" +
                final_file.string() + "' starts with the " + std::to_string(ck.series_bytes) + " bytes (" +
                std::to_string(ck.series_rows) + " rows) written up to step " + std::to_string(ck.step) +
                "; was the output folder changed?");
}

}  // namespace

int Simulation::run(const fs::path& out_dir, bool progress) {
    RunOptions opt;
    opt.progress = progress;
    return run(out_dir, opt);
}

int Simulation::run(const fs::path& out_dir, const RunOptions& opt) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    Impl& m = *impl_;
    System& sys = *system_;
    const Mesh& msh = sys.mesh();

    // The identity of the input a checkpoint is valid for. The deck text is the content
    // without the provenance comments, so the same deck reached by another path still matches.
    const std::uint64_t deck_hash = text_hash(deck_.resolved_text(false));
    const std::uint64_t mesh_h = mesh_hash(msh);
    const fs::path checkpoint_file = out_dir / "checkpoint.bin";
    std::optional<RestartInput> restart;
    if (opt.restart) {
        if (!m.dynamic) throw Error("cannot restart: the deck has no time stepping ([time] t_end = 0)");
        restart = read_restart(out_dir, deck_hash, mesh_h);  // before anything in out_dir changes
    }
    const int checkpoint_every =
        opt.checkpoint_every > 0 ? opt.checkpoint_every : restart ? static_cast<int>(restart->ck.checkpoint_every) : 0;
    // A dynamic run stops cleanly on SIGINT/SIGTERM (checked between steps); a static one has
    // nothing to resume and keeps the default behaviour.
    std::optional<InterruptGuard> interrupts;
    if (m.dynamic) interrupts.emplace();

    fs::create_directories(out_dir);
    if (!restart) remove_previous_results(out_dir);
    Log log(out_dir / "run.log", restart.has_value());
    deck_.write_resolved(out_dir / "deck.resolved.toml");
    Summary summary;
    if (restart) {
        // The summary as it stood before the time loop (static results, glottis planes).
        for (const auto& [key, value] : restart->ck.summary)
            std::visit([&, &key = key](const auto& x) { summary.set(key, x); }, value);
    } else {
        summary.set("status", "running");
    }

    SparseMatrix J = sys.pattern();
    KluSolver solver;
    VtuSeries fields = restart ? VtuSeries(out_dir, restart->ck.fields) : VtuSeries(out_dir);
    std::vector<Vec3> disp(msh.nodes.size()), vel(msh.nodes.size());
    auto write_fields = [&](int step, double t, const Vector& u, const Vector* v) {
        for (int n = 0; n < static_cast<int>(msh.nodes.size()); ++n) {
            disp[n] = sys.dofs().node_vector(u, n);
            vel[n] = v ? sys.dofs().node_vector(*v, n) : Vec3::Zero();
        }
        FieldData fd;
        fd.point_vectors = {{"displacement_m", &disp}, {"velocity_m_s", &vel}};
        fields.write(step, t, msh, fd);
    };
    // Measured times go to timing.json, never to summary.json: the summary of a deck is then the
    // same bytes on every run (restarts, sweeps over MPI ranks), so results compare by diff.
    Summary timing;
    auto finish = [&](const std::string& status, int code) {
        summary.set("status", status);
        timing.set("wall_time_s", std::chrono::duration<double>(clock::now() - t0).count());
        fields.finish();
        timing.write(out_dir / "timing.json");
        summary.write(out_dir / "summary.json");  // last: a sweep takes it as the sign of a finished run
        return code;
    };

    // Dead loads of the static phase only / the dynamic phase only.
    auto set_traction_phase = [&](bool dynamic_phase) {
        for (const auto& [i, when] : m.traction_phase)
            sys.tractions()[i].active = when == "always" || (when == "dynamic") == dynamic_phase;
    };
    set_traction_phase(false);

    // --- static equilibrium (a restart has it in its checkpoint: the summary, Y_mid, Y_c) ---
    Vector u;
    int static_iterations = 0;
    if (!restart) {
        // Areas of the reference configuration, per region and total.
        double total_ref = 0;
        for (const Region& r : sys.regions()) {
            double a = 0;
            for (int c : r.cells) a += sys.cell_measure(c);
            summary.set(r.name + "_area_ref_m2", a);
            total_ref += a;
        }
        summary.set("total_area_ref_m2", total_ref);

        NewtonSettings static_newton = m.newton;
        static_newton.reuse_jacobian = false;  // few solves, strongly nonlinear: always exact
        StaticResult st = solve_static(sys, u, m.load_steps, J, solver, static_newton);
        for (const auto& r : st.levels) static_iterations += r.iterations;
        summary.set("static_load_steps", m.load_steps);
        summary.set("static_newton_iterations", static_iterations);
        if (!st.converged) {
            const NewtonRecord& r = st.levels.back();
            const std::string msg = "static solve failed at load level " + std::to_string(st.failed_level) + " of " +
                                    std::to_string(m.load_steps) + ": " + r.failure +
                                    "; residual history (N/m): " + residual_history(r);
            log.line("vfsim: " + msg);
            summary.set("failure", msg);
            return finish("failed", exit_solver_failure);
        }
        double total_sw = 0;
        for (const Region& r : sys.regions()) {
            double a = 0;
            for (int c : r.cells) a += sys.cell_measure(c) * sys.deformation_gradient(c, u).determinant();
            summary.set(r.name + "_area_swollen_m2", a);
            total_sw += a;
        }
        summary.set("total_area_swollen_m2", total_sw);
        write_fields(0, 0.0, u, nullptr);
    }

    // --- glottis: symmetry plane, contact plane, flow set-up ---
    auto glottal_width = [&](const Vector& uu) {
        double w = std::numeric_limits<double>::infinity();
        for (int n : m.chain) w = std::min(w, 2 * (m.y_mid - (msh.nodes[n].y() + uu[sys.dofs().dof(n, 1)])));
        return w;
    };
    if (m.has_glottis) {
        if (restart) {
            m.y_mid = restart->ck.y_mid;
            m.y_contact = restart->ck.y_contact;
        } else {
            double y_max = -std::numeric_limits<double>::infinity();
            for (int n = 0; n < static_cast<int>(msh.nodes.size()); ++n)
                y_max = std::max(y_max, msh.nodes[n].y() + (m.y_max_swollen ? u[sys.dofs().dof(n, 1)] : 0.0));
            m.y_mid = y_max + m.half_gap;
            m.y_contact = m.y_mid - m.contact_offset;
            summary.set("y_mid_m", m.y_mid);
            summary.set("y_contact_m", m.y_contact);
            summary.set("area_lower_bound_m", 2 * m.contact_offset);
            summary.set("prephonatory_gap_m", glottal_width(u));
            // The fluid-facing chain in streamwise order, before and after the static solve.
            std::ostringstream sc;
            sc.precision(12);
            sc << "index,X_m,Y_m,x_static_m,y_static_m\n";
            for (size_t i = 0; i < m.chain.size(); ++i) {
                const int nd = m.chain[i];
                sc << i << ',' << msh.nodes[nd].x() << ',' << msh.nodes[nd].y() << ','
                   << msh.nodes[nd].x() + u[sys.dofs().dof(nd, 0)] << ',' << msh.nodes[nd].y() + u[sys.dofs().dof(nd, 1)]
                   << '\n';
            }
            write_file_atomic(out_dir / "static_surface.csv", sc.str());
        }
        for (ContactTerm& c : sys.contacts()) c.plane = m.y_contact;
        if (m.flow) {
            FlowGeometry g;
            for (int n : m.chain) g.reference.push_back(msh.nodes[n].head<2>());
            g.named_points = m.chain_points;
            g.y_mid = m.y_mid;
            g.area_floor = 2 * m.contact_offset;
            m.flow->setup(g);
        }
    }

    // --- postprocessors observe the static state and every step through one view ---
    const int nsteps = m.dynamic ? static_cast<int>(std::llround(m.t_end / m.dt)) : 0;
    SystemStepView view(sys, m.chain, m.has_contact ? &sys.contacts().front() : nullptr, m.y_mid, nsteps, m.dt);
    auto finish_post = [&]() {
        RunResults results(summary);
        for (auto& p : m.post) p->finish(results);
        if (results.fields().empty()) return;
        FieldData fd;
        for (const auto& [name, values] : results.fields()) fd.cell_scalars.emplace_back(name, &values);
        write_vtu(out_dir / "averages.vtu", m.t_end, msh, fd);
    };

    if (!m.dynamic) {
        Vector zero = Vector::Zero(u.size());
        view.set_level(0, 0.0, u, zero, 0.0);
        std::vector<double> scratch;
        for (auto& p : m.post) {
            scratch.assign(p->columns().size(), 0.0);
            p->observe(view, scratch.data());
        }
        finish_post();
        summary.set("steps", 0);
        log.line("vfsim: static solve converged (" + std::to_string(static_iterations) + " Newton iterations)");
        return finish("completed", exit_ok);
    }

    // --- Newmark time stepping with explicit flow coupling ---
    std::vector<std::string> cols = {"t_s", "newton_iterations"};
    if (m.has_glottis) cols.insert(cols.end(), {"glottal_width_m"});
    if (m.flow) cols.insert(cols.end(), {"flow_rate_m2_s"});
    if (m.has_contact) cols.insert(cols.end(), {"contact_force_n_per_m", "contact_length_m"});
    for (const Probe& p : m.probes) cols.insert(cols.end(), {"u_x_" + p.name + "_m", "u_y_" + p.name + "_m"});
    const size_t kernel_columns = cols.size();
    std::vector<size_t> post_columns;  // per postprocessor, asked once
    for (const auto& p : m.post) {
        const auto c = p->columns();
        post_columns.push_back(c.size());
        cols.insert(cols.end(), c.begin(), c.end());
    }
    std::optional<TimeseriesWriter> series;
    if (restart)
        series.emplace(out_dir / "timeseries.csv", cols, restart->series_prefix,
                       static_cast<std::size_t>(restart->ck.series_rows));
    else
        series.emplace(out_dir / "timeseries.csv", cols);
    std::vector<double> row(cols.size());

    // What a restart takes over as it was; everything else the loop recomputes.
    const std::vector<std::pair<std::string, Summary::Value>> loop_summary = summary.entries();
    DynamicState s;
    NewtonCache newton_cache;
    double flow_s = 0, post_s = 0;  // wall time of the flow updates and of recording/postprocessing
    long total_iterations = 0;
    long cut_steps = 0;
    double q_level = 0;  // q at the current level (m²/s)
    std::vector<double>* flow_pressure = m.flow ? &sys.pressures()[m.pressure_term].nodal_pressure : nullptr;
    if (restart) {
        Checkpoint& ck = restart->ck;
        const auto ndof = static_cast<Eigen::Index>(sys.num_dofs());
        if (ck.u.size() != ndof || ck.v.size() != ndof || ck.a.size() != ndof ||
            (flow_pressure && ck.nodal_pressure.size() != flow_pressure->size()) ||
            ck.post_states.size() != m.post.size() || ck.step < 0 || ck.step > nsteps)
            throw Error("checkpoint '" + checkpoint_file.string() + "' does not fit this model");
        s.u = ck.u, s.v = ck.v, s.a = ck.a;
        s.t = ck.t, s.step = static_cast<int>(ck.step);
        if (flow_pressure) *flow_pressure = ck.nodal_pressure;
        q_level = ck.q;
        newton_cache = ck.newton_cache;
        solver.restore(J, ck.klu);
        total_iterations = static_cast<long>(ck.newton_iterations_total);
        cut_steps = static_cast<long>(ck.cut_steps);
        for (size_t i = 0; i < m.post.size(); ++i) m.post[i]->load_state(ck.post_states[i]);
        log.line("vfsim: restarted from '" + checkpoint_file.string() + "' at step " + std::to_string(s.step) +
                 " (t = " + fmt(s.t) + " s)");
    } else {
        s.u = u;
        s.v.setZero(u.size());
        s.a.setZero(u.size());
    }
    FlowResult flow_out;
    std::vector<Vec2> x_chain(m.chain.size());
    auto record = [&](const DynamicState& ds, int iterations, double q) {
        size_t k = 0;
        row[k++] = ds.t;
        row[k++] = iterations;
        if (m.has_glottis) row[k++] = glottal_width(ds.u);
        if (m.flow) row[k++] = q;
        if (m.has_contact) {
            ContactMeasure cm = contact_measure(sys, sys.contacts().front(), ds.u);
            row[k++] = cm.force;
            row[k++] = cm.length;
        }
        for (const Probe& p : m.probes) {
            row[k++] = ds.u[sys.dofs().dof(p.node, 0)];
            row[k++] = ds.u[sys.dofs().dof(p.node, 1)];
        }
        view.set_level(ds.step, ds.t, ds.u, ds.v, q);
        double* pp_row = row.data() + kernel_columns;
        for (size_t i = 0; i < m.post.size(); ++i) {
            m.post[i]->observe(view, pp_row);
            pp_row += post_columns[i];
        }
        series->append(row.data());
    };
    if (!restart) record(s, 0, 0.0);  // q⁰ = 0, p⁰ = 0: the first step is unloaded by the flow

    // The checkpoint of the current level. The timeseries is synced first, so a checkpoint on
    // disk never refers to rows that are not.
    int checkpoint_step = -1;
    auto write_checkpoint = [&]() {
        series->sync();
        Checkpoint ck;
        ck.deck_hash = deck_hash, ck.mesh_hash = mesh_h;
        ck.checkpoint_every = checkpoint_every;
        ck.step = s.step, ck.t = s.t;
        ck.u = s.u, ck.v = s.v, ck.a = s.a;
        if (flow_pressure) ck.nodal_pressure = *flow_pressure;
        ck.q = q_level;
        ck.newton_cache = newton_cache;
        ck.klu = solver.snapshot();
        ck.newton_iterations_total = total_iterations;
        ck.cut_steps = cut_steps;
        ck.series_bytes = series->bytes(), ck.series_rows = series->rows(), ck.series_hash = series->digest();
        ck.fields = fields.entries();
        ck.summary = loop_summary;
        ck.y_mid = m.y_mid, ck.y_contact = m.y_contact;
        for (const auto& p : m.post) ck.post_states.push_back(p->save_state());
        write_file_atomic(checkpoint_file, encode_checkpoint(ck));
        checkpoint_step = s.step;
    };
    // Summary keys of a run that stopped early, in the order a completed run has them.
    auto stop_counters = [&]() {
        summary.set("steps", s.step);
        summary.set("newton_iterations_total", total_iterations);
    };

    set_traction_phase(true);
    Newmark newmark(m.gamma, m.beta);
    auto last_report = clock::now();
    AssemblyRequest q;
    q.load = 1.0;  // full eigenstrain and dead loads
    DynamicAssemble assemble = [&](const Vector& uu, const Vector& vv, const Vector& aa, double c_v, double c_a,
                                   Vector& R, SparseMatrix* Jp) {
        q.u = &uu, q.v = &vv, q.a = &aa, q.c_v = c_v, q.c_a = c_a;
        AssemblyStatus as = sys.assemble(q, R, Jp);
        return as.ok() ? std::string() : as.where;
    };

    // One Newton solve over h. The integrator's coefficients in the Jacobian depend on h, so a
    // reused factorisation is refreshed whenever h differs from the last solve's; after a
    // failure the factorisation is of a rejected iterate and is refreshed too.
    double solve_h = m.dt;
    int step_iterations = 0;
    auto solve = [&](double h) {
        if (h != solve_h) {
            newton_cache.refresh = true;
            solve_h = h;
        }
        NewtonRecord r = newmark.step(assemble, s, h, J, solver, m.newton, &newton_cache);
        step_iterations += r.iterations;
        total_iterations += r.iterations;
        if (!r.converged) newton_cache.refresh = true;
        return r;
    };
    // The failed solve that ends a step: its record, Δt and start time, and the cut depth.
    struct Failed {
        NewtonRecord r;
        double h = 0, t = 0;
        int depth = 0;
    } failed;
    // Cut policy: advance by h as two halves, recursively down to Δt / 2^max_cuts. The flow
    // pressure is not touched here, so every sub-step sees the one of level n.
    int step_depth = 0;
    auto advance_halves = [&](auto& self, double h, int depth) -> bool {
        step_depth = std::max(step_depth, depth);
        for (int half = 0; half < 2; ++half) {
            const double t_start = s.t;
            NewtonRecord r = solve(h);
            if (r.converged) continue;
            if (depth >= m.max_cuts) {
                failed = {std::move(r), h, t_start, depth};
                return false;
            }
            if (!self(self, h / 2, depth + 1)) return false;
        }
        return true;
    };

    for (int n = s.step; n < nsteps; ++n) {
        if (const int sig = InterruptGuard::signal_received()) {
            if (checkpoint_step != s.step) write_checkpoint();
            series->commit();
            stop_counters();
            summary.set("cut_steps", cut_steps);
            summary.set("jacobian_factorisations", newton_cache.factorisations);
            // The command that continues this run: the same deck and overrides (a restart
            // checks them), the same folder.
            std::string resume = "vfsim run " + shell_word(deck_.file().string()) + " -o " + shell_word(out_dir.string());
            for (const std::string& o : deck_.overrides()) resume += " --set " + shell_word(o);
            resume += " --restart";
            const std::string msg = "interrupted at step " + std::to_string(s.step) + " (t = " + fmt(s.t) +
                                    " s); resume with: " + resume;
            summary.set("interrupted_by", signal_name(sig));
            summary.set("interruption", msg);
            log.line("vfsim: " + msg);
            return finish("interrupted", exit_interrupted);
        }
        step_iterations = 0;
        step_depth = 0;
        NewtonRecord r = solve(m.dt);
        bool ok = r.converged;
        if (!ok) failed = {r, m.dt, s.t, 0};  // copied: r's failure is logged if a cut rescues the step
        if (!ok && m.cut_step) {
            const DynamicState level_n = s;
            ok = advance_halves(advance_halves, m.dt / 2, 1);
            if (ok) {
                // The stored level is t_{n+1} of the nominal grid, bit for bit as without a cut.
                s.t = level_n.t + m.dt;
                s.step = level_n.step + 1;
                ++cut_steps;
                newton_cache.refresh = true, solve_h = m.dt;  // next step: nominal Δt, fresh Jacobian
                log.line("vfsim: step " + std::to_string(n + 1) + " (t = " + fmt((n + 1) * m.dt) +
                         " s) was cut to depth " + std::to_string(step_depth) + " (smallest sub-step " +
                         fmt(m.dt / std::ldexp(1.0, step_depth)) + " s) after: " + r.failure);
            } else {
                s = level_n;
            }
        }
        if (!ok) {
            std::string why = failed.r.failure;
            if (m.cut_step)
                why += " (after " + std::to_string(failed.depth) + (failed.depth == 1 ? " step cut" : " step cuts") +
                       ", in the sub-step of " + fmt(failed.h) + " s from t = " + fmt(failed.t) + " s)";
            const std::string msg = "Newton failed in step " + std::to_string(n + 1) + " (t = " + fmt((n + 1) * m.dt) +
                                    " s): " + why + "; residual history (N/m): " + residual_history(failed.r) +
                                    ". Results up to t = " + fmt(s.t) + " s are written.";
            log.line("vfsim: " + msg);
            stop_counters();
            summary.set("newton_failures", 1);
            summary.set("cut_steps", cut_steps);
            summary.set("failure", msg);
            // No checkpoint here: the solver state has moved on through the rejected attempts,
            // so one of level n would not continue as this run did. The last periodic one does
            // (a restart from it meets the same failure).
            series->commit();
            write_fields(s.step, s.t, s.u, &s.v);
            return finish("failed", exit_solver_failure);
        }
        double qn = 0;
        const auto t_flow = clock::now();
        if (m.flow) {
            for (size_t i = 0; i < m.chain.size(); ++i) {
                const int nd = m.chain[i];
                x_chain[i] = (msh.nodes[nd] + sys.dofs().node_vector(s.u, nd)).head<2>();
            }
            Status fs_ = m.flow->evaluate(x_chain, flow_out);
            if (fs_ != Status::ok) {
                const std::string msg = "the flow model failed after step " + std::to_string(n + 1) +
                                        " (t = " + fmt(s.t) + " s): " + to_string(fs_);
                log.line("vfsim: " + msg);
                summary.set("failure", msg);
                series->commit();
                return finish("failed", exit_solver_failure);
            }
            auto& p = *flow_pressure;
            for (size_t i = 0; i < m.chain.size(); ++i) p[m.chain[i]] = flow_out.p[i];
            qn = flow_out.q;
        }
        q_level = qn;
        flow_s += std::chrono::duration<double>(clock::now() - t_flow).count();
        const auto t_post = clock::now();
        record(s, step_iterations, qn);
        post_s += std::chrono::duration<double>(clock::now() - t_post).count();
        if (m.fields_every > 0 && s.step % m.fields_every == 0) write_fields(s.step, s.t, s.u, &s.v);
        if (checkpoint_every > 0 && s.step % checkpoint_every == 0) write_checkpoint();
        if (opt.progress && std::chrono::duration<double>(clock::now() - last_report).count() > 2.0) {
            last_report = clock::now();
            const double el = std::chrono::duration<double>(last_report - t0).count();
            const int done = n + 1 - (restart ? static_cast<int>(restart->ck.step) : 0);
            const double eta = el / done * (nsteps - n - 1);
            std::fprintf(stderr, "vfsim: step %d/%d  t = %.5g s  %.0f%%  elapsed %.1f s  ETA %.1f s\n", n + 1, nsteps,
                         s.t, 100.0 * (n + 1) / nsteps, el, eta);
        }
    }
    series->commit();
    if (m.fields_every == 0 || s.step % m.fields_every != 0) write_fields(s.step, s.t, s.u, &s.v);
    summary.set("steps", s.step);
    summary.set("dt_s", m.dt);
    summary.set("t_end_s", s.t);
    summary.set("newton_iterations_total", total_iterations);
    summary.set("newton_iterations_per_step_mean", nsteps ? static_cast<double>(total_iterations) / nsteps : 0.0);
    summary.set("newton_failures", 0);
    summary.set("cut_steps", cut_steps);
    summary.set("jacobian_factorisations", newton_cache.factorisations);
    finish_post();
    // Where the time went (bench/run_bench.py reads it); kept out of summary.json because
    // timings differ between otherwise identical runs.
    timing.set("assembly_s", newton_cache.assembly_s);
    timing.set("factorisation_s", newton_cache.factor_s);
    timing.set("solve_s", newton_cache.solve_s);
    timing.set("flow_s", flow_s);
    timing.set("output_s", post_s);
    log.line("vfsim: completed " + std::to_string(s.step) + " steps, " + std::to_string(total_iterations) +
             " Newton iterations" + (cut_steps ? ", " + std::to_string(cut_steps) + " cut steps" : std::string()));
    return finish("completed", exit_ok);
}

}  // namespace vfsim
