#include "run/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include <vfsim/error.hpp>

#include "drivers/static_solve.hpp"
#include "input/suggest.hpp"
#include "io/atomic_file.hpp"
#include "io/summary.hpp"
#include "io/timeseries.hpp"
#include "io/vtu_writer.hpp"
#include "mesh/gmsh_reader.hpp"
#include "run/kernel_sections.hpp"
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
        v = deck_.validate(section(deck_, root, "static"), sections::statics(), "[static]");
        m.load_steps = static_cast<int>(v.integer("load_steps"));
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
        const std::string& comp = v.string("components");
        std::array<bool, 2> c{comp.find('x') != std::string::npos, comp.find('y') != std::string::npos};
        if (v.string("facets").empty() == v.string("points").empty())
            throw Error(deck_.where(t) + ": " + ctx + " needs exactly one of 'facets' or 'points'");
        if (!v.string("facets").empty())
            sys.constrain(in_deck(*t.get("facets"), [&] { return msh.nodes_of(v.string("facets"), 1); }), c);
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
        sys.add_surface(std::move(s));
    }

    // [[traction]]: dead loads
    auto tractions = tables_at(deck_, root, "traction");
    for (size_t i = 0; i < tractions.size(); ++i) {
        toml::table& t = *tractions[i];
        const std::string ctx = "[[traction]] #" + std::to_string(i + 1);
        ParamValues v = deck_.validate(t, sections::traction(), ctx);
        const auto& val = v.real_list("value");
        if (val.size() != 2) throw Error(deck_.where(*t.get("value")) + ": 'value' in " + ctx + " needs 2 entries [t_x, t_y]");
        TractionTerm tt;
        tt.name = v.string("facets");
        tt.facets = in_deck(*t.get("facets"), [&] { return sys.facet_group(tt.name); });
        tt.nodal_traction.assign(msh.nodes.size(), Vec2::Zero());
        for (int n : msh.nodes_of(tt.name, 1)) tt.nodal_traction[n] = Vec2(val[0], val[1]);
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
        auto [group, node] = facets_key(*flow_t, "[flow]");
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
        auto [group, node] = facets_key(*contact_t, "[contact]");
        ContactTerm ct;
        ct.name = group;
        ct.law = make_plugin<Contact>(deck_, reg, *contact_t, "[contact]", {"facets"});
        ct.facets = in_deck(*node, [&] { return sys.facet_group(group); });
        if (m.chain.empty())
            m.chain = in_deck(*node, [&] { return order_surface_chain(msh, sys.facets(), ct.facets, group); });
        sys.add_contact(std::move(ct));
        m.has_contact = true;
    }
    if (m.dynamic && m.t_end < m.dt)
        throw Error(deck_.where(*root.get("time")) + ": [time] t_end = " + fmt(m.t_end) + " s is shorter than dt = " +
                    fmt(m.dt) + " s");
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
        const Vec2 x = X[n] + Vec2(u[2 * n], u[2 * n + 1]);
        c.law->pressure(x.dot(c.normal) - c.plane, p, dp);
        return p;
    };
    for (int f : c.facets) {
        const auto& of = sys.facets()[f];
        const double pa = p_at(of.a), pb = p_at(of.b);
        cm.force += of.length * 0.5 * (pa + pb);
        if (std::max(pa, pb) > 0) cm.length += of.length;
    }
    return cm;
}

class Log {
public:
    explicit Log(const fs::path& file) : out_(file) {}
    void line(const std::string& s) {
        std::cerr << s << "\n";
        out_ << s << "\n";
        out_.flush();
    }

private:
    std::ofstream out_;
};

std::string residual_history(const NewtonRecord& r) {
    std::string s;
    for (size_t k = 0; k < r.residuals.size(); ++k) s += (k ? ", " : "") + fmt(r.residuals[k], 4);
    return s;
}

}  // namespace

int Simulation::run(const fs::path& out_dir, bool progress) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    Impl& m = *impl_;
    System& sys = *system_;
    const Mesh& msh = sys.mesh();
    fs::create_directories(out_dir);
    Log log(out_dir / "run.log");
    deck_.write_resolved(out_dir / "deck.resolved.toml");
    Summary summary;
    summary.set("status", "running");

    // Areas of the reference configuration, per region and total.
    double total_ref = 0;
    for (const Region& r : sys.regions()) {
        double a = 0;
        for (int c : r.cells) a += sys.cell_area(c);
        summary.set(r.name + "_area_ref_m2", a);
        total_ref += a;
    }
    summary.set("total_area_ref_m2", total_ref);

    SparseMatrix J = sys.pattern();
    KluSolver solver;
    VtuSeries fields(out_dir);
    std::vector<Vec2> disp(msh.nodes.size()), vel(msh.nodes.size());
    auto write_fields = [&](int step, double t, const Vector& u, const Vector* v) {
        for (size_t n = 0; n < msh.nodes.size(); ++n) {
            disp[n] = Vec2(u[2 * n], u[2 * n + 1]);
            vel[n] = v ? Vec2((*v)[2 * n], (*v)[2 * n + 1]) : Vec2::Zero();
        }
        FieldData fd;
        fd.point_vectors = {{"displacement_m", &disp}, {"velocity_m_s", &vel}};
        fields.write(step, t, msh, fd);
    };
    auto finish = [&](const std::string& status, int code) {
        summary.set("status", status);
        summary.set("wall_time_s", std::chrono::duration<double>(clock::now() - t0).count());
        fields.finish();
        summary.write(out_dir / "summary.json");
        return code;
    };

    // Dead loads of the static phase only / the dynamic phase only.
    auto set_traction_phase = [&](bool dynamic_phase) {
        for (const auto& [i, when] : m.traction_phase)
            sys.tractions()[i].active = when == "always" || (when == "dynamic") == dynamic_phase;
    };
    set_traction_phase(false);

    // --- static equilibrium ---
    Vector u;
    StaticResult st = solve_static(sys, u, m.load_steps, J, solver, m.newton);
    int static_iterations = 0;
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
        for (int c : r.cells) a += sys.cell_area(c) * sys.deformation_gradient(c, u).determinant();
        summary.set(r.name + "_area_swollen_m2", a);
        total_sw += a;
    }
    summary.set("total_area_swollen_m2", total_sw);
    write_fields(0, 0.0, u, nullptr);

    // --- glottis: symmetry plane, contact plane, flow set-up ---
    auto glottal_width = [&](const Vector& uu) {
        double w = std::numeric_limits<double>::infinity();
        for (int n : m.chain) w = std::min(w, 2 * (m.y_mid - (msh.nodes[n].y() + uu[2 * n + 1])));
        return w;
    };
    if (m.has_glottis) {
        double y_max = -std::numeric_limits<double>::infinity();
        for (size_t n = 0; n < msh.nodes.size(); ++n)
            y_max = std::max(y_max, msh.nodes[n].y() + (m.y_max_swollen ? u[2 * n + 1] : 0.0));
        m.y_mid = y_max + m.half_gap;
        m.y_contact = m.y_mid - m.contact_offset;
        for (ContactTerm& c : sys.contacts()) c.plane = m.y_contact;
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
            sc << i << ',' << msh.nodes[nd].x() << ',' << msh.nodes[nd].y() << ',' << msh.nodes[nd].x() + u[2 * nd]
               << ',' << msh.nodes[nd].y() + u[2 * nd + 1] << '\n';
        }
        write_file_atomic(out_dir / "static_surface.csv", sc.str());
        if (m.flow) {
            FlowGeometry g;
            for (int n : m.chain) g.reference.push_back(msh.nodes[n]);
            g.named_points = m.chain_points;
            g.y_mid = m.y_mid;
            g.area_floor = 2 * m.contact_offset;
            m.flow->setup(g);
        }
    }

    if (!m.dynamic) {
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
    TimeseriesWriter series(out_dir / "timeseries.csv", cols);
    std::vector<double> row(cols.size());

    DynamicState s;
    s.u = u;
    s.v.setZero(u.size());
    s.a.setZero(u.size());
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
            row[k++] = ds.u[2 * p.node];
            row[k++] = ds.u[2 * p.node + 1];
        }
        series.append(row.data());
    };
    record(s, 0, 0.0);  // q⁰ = 0, p⁰ = 0: the first step is unloaded by the flow

    set_traction_phase(true);
    Newmark newmark(m.gamma, m.beta);
    const int nsteps = static_cast<int>(std::llround(m.t_end / m.dt));
    long total_iterations = 0;
    auto last_report = clock::now();
    AssemblyRequest q;
    q.load = 1.0;  // full eigenstrain and dead loads
    DynamicAssemble assemble = [&](const Vector& uu, const Vector& vv, const Vector& aa, double c_v, double c_a,
                                   Vector& R, SparseMatrix* Jp) {
        q.u = &uu, q.v = &vv, q.a = &aa, q.c_v = c_v, q.c_a = c_a;
        AssemblyStatus as = sys.assemble(q, R, Jp);
        return as.ok() ? std::string() : as.where;
    };
    for (int n = 0; n < nsteps; ++n) {
        NewtonRecord r = newmark.step(assemble, s, m.dt, J, solver, m.newton);
        total_iterations += r.iterations;
        if (!r.converged) {
            const std::string msg = "Newton failed in step " + std::to_string(n + 1) + " (t = " + fmt((n + 1) * m.dt) +
                                    " s): " + r.failure + "; residual history (N/m): " + residual_history(r) +
                                    ". Results up to t = " + fmt(s.t) + " s are written.";
            log.line("vfsim: " + msg);
            summary.set("steps", s.step);
            summary.set("newton_iterations_total", total_iterations);
            summary.set("newton_failures", 1);
            summary.set("failure", msg);
            series.commit();
            write_fields(s.step, s.t, s.u, &s.v);
            return finish("failed", exit_solver_failure);
        }
        double qn = 0;
        if (m.flow) {
            for (size_t i = 0; i < m.chain.size(); ++i) {
                const int nd = m.chain[i];
                x_chain[i] = msh.nodes[nd] + Vec2(s.u[2 * nd], s.u[2 * nd + 1]);
            }
            Status fs_ = m.flow->evaluate(x_chain, flow_out);
            if (fs_ != Status::ok) {
                const std::string msg = "the flow model failed after step " + std::to_string(n + 1) +
                                        " (t = " + fmt(s.t) + " s): " + to_string(fs_);
                log.line("vfsim: " + msg);
                summary.set("failure", msg);
                series.commit();
                return finish("failed", exit_solver_failure);
            }
            auto& p = sys.pressures()[m.pressure_term].nodal_pressure;
            for (size_t i = 0; i < m.chain.size(); ++i) p[m.chain[i]] = flow_out.p[i];
            qn = flow_out.q;
        }
        record(s, r.iterations, qn);
        if (m.fields_every > 0 && s.step % m.fields_every == 0) write_fields(s.step, s.t, s.u, &s.v);
        if (progress && std::chrono::duration<double>(clock::now() - last_report).count() > 2.0) {
            last_report = clock::now();
            const double el = std::chrono::duration<double>(last_report - t0).count();
            const double eta = el / (n + 1) * (nsteps - n - 1);
            std::fprintf(stderr, "vfsim: step %d/%d  t = %.5g s  %.0f%%  elapsed %.1f s  ETA %.1f s\n", n + 1, nsteps,
                         s.t, 100.0 * (n + 1) / nsteps, el, eta);
        }
    }
    series.commit();
    if (m.fields_every == 0 || s.step % m.fields_every != 0) write_fields(s.step, s.t, s.u, &s.v);
    summary.set("steps", s.step);
    summary.set("dt_s", m.dt);
    summary.set("t_end_s", s.t);
    summary.set("newton_iterations_total", total_iterations);
    summary.set("newton_iterations_per_step_mean", nsteps ? static_cast<double>(total_iterations) / nsteps : 0.0);
    summary.set("newton_failures", 0);
    log.line("vfsim: completed " + std::to_string(s.step) + " steps, " + std::to_string(total_iterations) +
             " Newton iterations");
    return finish("completed", exit_ok);
}

}  // namespace vfsim
