// Deck → Model, one small reader per deck section (model.hpp).
#include "run/model.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include <vfsim/error.hpp>

#include "input/sections.hpp"
#include "input/suggest.hpp"
#include "mesh/gmsh_reader.hpp"
#include "run/cell_parameter.hpp"
#include "run/deck_tables.hpp"
#include "run/model_checks.hpp"

namespace vfsim {

namespace fs = std::filesystem;

void Model::set_traction_phase(bool dynamic_phase) {
    for (const TractionPhase& t : traction_phases)
        system->tractions()[t.term].active = t.active == "always" || (t.active == "dynamic") == dynamic_phase;
}

void load_deck_plugins(PluginManager& pm, Deck& deck) {
    toml::table* t = table_at(deck, deck.root(), "plugins", "the deck");
    if (!t) return;
    std::vector<std::string> valid;
    for (const StringListKey& l : deck_section("plugins").string_lists) valid.push_back(l.name);
    std::sort(valid.begin(), valid.end());
    for (auto& [k, node] : *t) {
        const std::string key(k.str());
        if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
            auto close = closest_names(key, valid);
            std::string list;
            for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
            throw Error(deck.where(node) + ": unknown key '" + key + "' in [plugins]" +
                        (close.empty() ? "" : "; did you mean '" + close.front() + "'?") + " valid keys: " + list);
        }
        toml::array* arr = node.as_array();
        if (!arr) throw Error(deck.where(node) + ": [plugins] " + key + " must be an array of strings");
        for (auto& e : *arr) {
            auto s = e.value<std::string>();
            if (!s) throw Error(deck.where(e) + ": [plugins] " + key + " must be an array of strings");
            fs::path p(*s);
            if (p.is_relative()) p = deck.dir() / p;
            at_node(deck, e, [&] {
                if (key == "paths")
                    pm.load_folder(p);
                else
                    pm.load_library(p);
                return 0;
            });
        }
    }
}

namespace {

/// The keys a plugin table holds besides the kernel's: "type" and the plugin's parameters.
std::vector<std::string> plugin_keys(const TypeEntry& e) {
    std::vector<std::string> keys = {"type"};
    for (const ParamSpec& p : e.params.specs()) keys.push_back(p.name);
    return keys;
}

/// Builds a Model from a deck, one member function per section.
class ModelReader {
public:
    ModelReader(const Registry& reg, Deck& deck, const BuildOptions& opt)
        : reg_(reg), deck_(deck), root_(deck.root()), opt_(opt) {}
    Model read();

private:
    void check_sections() const;
    void read_mesh();
    void read_settings();
    void read_output();
    void read_regions();
    void read_cell_parameter(toml::table& t, const ParamValues& v, toml::table& mt, size_t index,
                             const std::string& ctx, Region& r);
    void read_dirichlet();
    void read_surfaces();
    void read_tractions();
    void read_couplings();
    void check_coupling_time_step(const toml::table& t, const Coupling& c, const std::string& context);
    void read_contacts();
    void read_postprocessors();
    void check_time_grid() const;
    void resolve_names();
    std::string facets_key(toml::table& t, const std::string& ctx) const;
    /// "file:line:col" of [newton] `key`, or the deck file when the deck does not set it.
    std::string newton_key_where(const char* key);
    void check_moves(const toml::table& t, const std::vector<int>& facets, const std::string& ctx,
                     const std::string& what) const;
    void check_built();

    const Registry& reg_;
    Deck& deck_;
    toml::table& root_;
    const BuildOptions opt_;
    Model m_;
    bool reference_density_ = false;
    std::vector<toml::table*> flow_tables_, contact_tables_;  ///< per block, for the messages
};

Model ModelReader::read() {
    check_sections();
    read_mesh();
    read_settings();
    read_output();
    read_regions();
    read_dirichlet();
    read_surfaces();
    read_tractions();
    read_couplings();
    read_contacts();
    resolve_names();
    read_postprocessors();
    check_time_grid();
    if (m_.settings.dynamic) m_.settings.steps = static_cast<int>(std::llround(m_.settings.t_end / m_.settings.dt));
    m_.system->finalize();
    check_built();
    return std::move(m_);
}

/// A block that loads (or holds a law on) facets whose nodes are all fixed does nothing: it is
/// almost surely placed on the wrong group (e.g. a flow on the clamped wall).
void ModelReader::check_moves(const toml::table& t, const std::vector<int>& facets, const std::string& ctx,
                              const std::string& what) const {
    if (facets.empty() || !all_nodes_fixed(*m_.system, facets)) return;
    const toml::node* f = t.get("facets");
    const std::string group = f ? f->value<std::string>().value_or("") : "";
    throw Error(deck_.where(f ? *f : static_cast<const toml::node&>(t)) + ": " + ctx + " " + what + " facets '" +
                group +
                "', whose nodes are all fixed by [[dirichlet]]: it would have no effect. Name the facet group "
                "of the moving surface");
}

/// The checks that need the whole model: rigid motions, the tolerance against the model's
/// force scale, and the timeseries columns.
void ModelReader::check_built() {
    System& sys = *m_.system;
    if (opt_.require_supports) check_supports(sys, deck_.file().string());
    // An absolute tolerance is in N/m: for a mesh far smaller (or softer) than intended it
    // may be met by u = 0 itself, and the run would "converge" without solving anything.
    const double scale = residual_scale(sys);
    const double tol = m_.settings.newton.abs_tol;
    if (std::isfinite(scale) && !(tol < 1e-6 * scale)) {
        throw Error(newton_key_where("abs_tol") + ": [newton] abs_tol = " + fmt(tol) +
                    " N/m is not small against this model's force scale " + fmt(scale) +
                    " N/m (largest stiffness × mesh extent): the solve would stop without solving. Check [mesh] "
                    "scale (m per mesh unit) and the materials' moduli, or set abs_tol ≤ " +
                    fmt(1e-10 * scale));
    }
    check_timeseries_columns(m_, deck_.file().string());
}

std::string ModelReader::newton_key_where(const char* key) {
    const toml::node* n = root_["newton"].as_table() ? root_["newton"].as_table()->get(key) : nullptr;
    return n ? deck_.where(*n) : deck_.file().string();
}

void ModelReader::check_sections() const {
    const std::vector<std::string> keys = section_names();
    for (auto& [k, node] : root_) {
        const std::string key(k.str());
        if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
        auto close = closest_names(key, keys);
        std::string valid;
        for (const auto& s : keys) valid += (valid.empty() ? "" : ", ") + s;
        throw Error(deck_.where(node) + ": unknown section '" + key + "'" +
                    (close.empty() ? "" : "; did you mean '" + close.front() + "'?") + " valid sections: " + valid);
    }
}

void ModelReader::read_mesh() {
    toml::table* t = table_at(deck_, root_, "mesh", "the deck");
    if (!t) throw Error(deck_.file().string() + ": the deck has no [mesh] section (file = \"...\")");
    ParamValues v = deck_.validate(*t, deck_section("mesh").params, "[mesh]");
    fs::path file = v.string("file");
    if (file.is_relative()) file = deck_.dir() / file;
    Mesh mesh = at_node(deck_, *t->get("file"), [&] { return read_gmsh(file, v.real("scale")); });
    at_node(deck_, *t->get("file"), [&] {
        check_mesh_topology(mesh);
        return 0;
    });
    m_.system = std::make_unique<System>(std::move(mesh));
}

void ModelReader::read_settings() {
    RunSettings& s = m_.settings;
    if (toml::table* t = table_at(deck_, root_, "time", "the deck")) {
        ParamValues v = deck_.validate(*t, deck_section("time").params, "[time]");
        s.dt = v.real("dt");
        s.t_end = v.real("t_end");
        s.dynamic = s.t_end > 0;
    }
    ParamValues v = deck_.validate(section(deck_, root_, "newmark"), deck_section("newmark").params, "[newmark]");
    s.gamma = v.real("gamma"), s.beta = v.real("beta");
    if (s.beta < s.gamma / 2) {
        const toml::node* nm = root_.get("newmark");
        throw Error(deck_.where(nm ? *nm : static_cast<const toml::node&>(root_)) +
                    ": [newmark] beta = " + fmt(s.beta) + " is below gamma/2 = " + fmt(s.gamma / 2) +
                    ": the scheme is then only conditionally stable and the time step is not checked against "
                    "it; use beta ≥ gamma/2 (beta = (gamma + 1/2)²/4 damps the highest frequencies most), e.g. "
                    "gamma = 0.5, beta = 0.25");
    }
    v = deck_.validate(section(deck_, root_, "newton"), deck_section("newton").params, "[newton]");
    s.newton.abs_tol = v.real("abs_tol");
    s.newton.rel_tol = v.real("rel_tol");
    s.newton.max_iterations = static_cast<int>(v.integer("max_iterations"));
    s.newton.divergence_window = static_cast<int>(v.integer("divergence_window"));
    s.newton.reuse_jacobian = v.string("jacobian") == "reuse";
    s.newton.refresh_ratio = v.real("refresh_ratio");
    s.newton.broyden = v.string("secant") == "broyden";
    s.reference_convergence = v.string("convergence") == "reference";
    s.contact_update = v.string("contact_update") == "woodbury";
    if (s.contact_update && (s.newton.broyden || !s.newton.reuse_jacobian)) {
        throw Error(newton_key_where("contact_update") +
                    ": [newton] contact_update = \"woodbury\" corrects a reused factorisation: it needs "
                    "jacobian = \"reuse\" and secant = \"none\"");
    }
    const std::string ordering = v.string("ordering");
    s.ordering =
        ordering == "metis" || (ordering == "auto" && m_.system->dim() == 3) ? LuOrdering::metis : LuOrdering::amd;
    v = deck_.validate(section(deck_, root_, "static"), deck_section("static").params, "[static]");
    s.load_steps = static_cast<int>(v.integer("load_steps"));
    s.static_reuse = v.string("jacobian") == "reuse";
    v = deck_.validate(section(deck_, root_, "failure"), deck_section("failure").params, "[failure]");
    s.cut_step = v.string("policy") == "cut_step";
    s.max_cuts = static_cast<int>(v.integer("max_cuts"));
    v = deck_.validate(section(deck_, root_, "model"), deck_section("model").params, "[model]");
    reference_density_ = v.string("density") == "reference";
}

void ModelReader::read_output() {
    toml::table& ot = section(deck_, root_, "output");
    ParamValues v = deck_.validate(ot, deck_section("output").params, "[output]");
    m_.settings.fields_every = static_cast<int>(v.integer("fields_every"));
    std::stringstream ss(v.string("probes"));
    std::string name;
    const Mesh& msh = m_.system->mesh();
    while (std::getline(ss, name, ',')) {
        name.erase(0, name.find_first_not_of(' '));
        name.erase(name.find_last_not_of(' ') + 1);
        if (name.empty()) continue;
        auto pts = at_node(deck_, *ot.get("probes"), [&] { return msh.nodes_of(name, 0); });
        if (pts.size() != 1)
            throw Error(deck_.where(*ot.get("probes")) + ": probe group '" + name + "' must hold exactly one point");
        m_.probes.push_back({name, pts.front()});
    }
}

void ModelReader::read_regions() {
    auto regions = tables_at(deck_, root_, "region");
    if (regions.empty()) throw Error(deck_.file().string() + ": the deck has no [[region]] (cells + material)");
    for (size_t i = 0; i < regions.size(); ++i) {
        toml::table& t = *regions[i];
        const std::string ctx = "[[region]] #" + std::to_string(i + 1);
        const Section& sec = deck_section("region");
        ParamValues v = deck_.validate(t, sec.params, ctx, sec.own_keys());
        Region r;
        r.name = v.string("cells");
        r.cells = at_node(deck_, *t.get("cells"), [&] { return m_.system->mesh().cells_of(r.name); });
        toml::table* mt = table_at(deck_, t, "material", ctx);
        if (!mt) throw Error(deck_.where(t) + ": " + ctx + " needs a material = { type = \"...\", ... }");
        r.material = make_plugin<Material>(deck_, reg_, *mt, ctx + " material");
        r.material_type = plugin_entry(deck_, reg_, *mt, Kind::material, ctx + " material").name;
        if (toml::table* vt = table_at(deck_, t, "viscosity", ctx)) {
            r.viscosity = make_plugin<Viscosity>(deck_, reg_, *vt, ctx + " viscosity");
            r.viscosity_type = plugin_entry(deck_, reg_, *vt, Kind::viscosity, ctx + " viscosity").name;
        }
        if (toml::table* bt = table_at(deck_, t, "body", ctx)) {
            r.body = make_plugin<BodyLaw>(deck_, reg_, *bt, ctx + " body");
            r.body_type = plugin_entry(deck_, reg_, *bt, Kind::body_law, ctx + " body").name;
        }
        r.density = reference_density_ ? r.material->reference_density() : r.material->current_density();
        read_cell_parameter(t, v, *mt, i, ctx, r);
        m_.system->add_region(std::move(r));
    }
    // The per-cell parameters on the whole mesh, for ParaView: a region without its own
    // values shows its material's value of that parameter (NaN if its law has none).
    for (auto& [name, values] : m_.cell_fields) {
        const std::string param = name.substr(std::string("cell_parameter_").size());
        for (size_t i = 0; i < regions.size(); ++i) {
            const toml::table* mt = (*regions[i])["material"].as_table();
            const auto x = mt ? (*mt)[param].value<double>() : std::nullopt;
            for (int c : m_.system->mesh().cells_of((*regions[i])["cells"].value_or(std::string())))
                if (std::isnan(values[c]) && x) values[c] = *x;
        }
    }
}

/// `cell_parameter = "v"` of a [[region]]: one law per cell with its own value of that
/// parameter, from a cell field of an earlier run (run/cell_parameter.hpp).
void ModelReader::read_cell_parameter(toml::table& t, const ParamValues& v, toml::table& mt, size_t index,
                                      const std::string& ctx, Region& r) {
    const std::string param = v.string("cell_parameter");
    if (param.empty()) return;
    const toml::node& pnode = *t.get("cell_parameter");
    const TypeEntry& e = plugin_entry(deck_, reg_, mt, Kind::material, ctx + " material");
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& ps : e.params.specs())
        if (ps.name == param) spec = &ps;
    if (!spec || spec->type != ParamType::real || !mt[param].is_number()) {
        std::string reals;
        for (const ParamSpec& ps : e.params.specs())
            if (ps.type == ParamType::real) reals += (reals.empty() ? "" : ", ") + ps.name;
        throw Error(deck_.where(pnode) + ": " + ctx + " cell_parameter = \"" + param + "\": the material (" + e.name +
                    ") has no real parameter of that name; its real parameters: " + reals);
    }
    const double mean = *mt[param].value<double>();
    const double base = v.real("cell_parameter_base");
    const bool distribute = v.string("cell_parameter_rule") == "distribute";
    std::vector<double> values;
    std::vector<double> measure(r.cells.size());
    for (size_t k = 0; k < r.cells.size(); ++k) measure[k] = m_.system->cell_measure(r.cells[k]);
    const std::string run_text = v.string("cell_parameter_run");
    fs::path run = run_text;
    if (run.is_relative()) run = deck_.dir() / run;
    std::error_code ec;
    if (v.string("cell_parameter_rule") == "file") {
        const toml::node* fnode = t.get("cell_parameter_file");
        if (!fnode || v.string("cell_parameter_file").empty())
            throw Error(deck_.where(fnode ? *fnode : pnode) + ": " + ctx + " cell_parameter_rule = \"file\" needs " +
                        "cell_parameter_file = \"<file of one " + param + " per mesh cell>\"");
        fs::path file = v.string("cell_parameter_file");
        if (file.is_relative()) file = deck_.dir() / file;
        const std::vector<double> field =
            at_node(deck_, *fnode, [&] { return read_cell_values_file(file, m_.system->mesh().num_cells()); });
        values.resize(r.cells.size());
        for (size_t k = 0; k < r.cells.size(); ++k) values[k] = field[r.cells[k]];
    } else if (distribute && mean == base) {
        values.assign(r.cells.size(), base);  // A11.1: x̄ = base is the uniform field, no earlier run
    } else if (allow_pending_earlier_runs() && !run_text.empty() && !fs::exists(run, ec)) {
        values.assign(r.cells.size(), base);  // a sweep's check before the earlier case has run
    } else {
        const toml::node& rnode = t.get("cell_parameter_run") ? *t.get("cell_parameter_run") : pnode;
        if (run_text.empty())
            throw Error(deck_.where(rnode) + ": " + ctx + " cell_parameter = \"" + param + "\" needs " +
                        "cell_parameter_run = \"<folder of the earlier run>\" (its " +
                        v.string("cell_parameter_field") + " sets " + param + " per cell)" +
                        (distribute ? "; with " + param + " = " + fmt(base) + " (cell_parameter_base) none is needed"
                                    : std::string()));
        run = fs::absolute(run).lexically_normal();
        fs::path mesh_file = deck_.root()["mesh"]["file"].value_or(std::string());
        if (mesh_file.is_relative()) mesh_file = deck_.dir() / mesh_file;
        const std::vector<double> field = at_node(deck_, rnode, [&] {
            return read_earlier_run_field(
                {run, v.string("cell_parameter_field")}, mesh_file, m_.system->mesh().num_cells(),
                distribute ? "region." + std::to_string(index) + ".material." + param : "", base);
        });
        std::vector<double> own(r.cells.size());
        for (size_t k = 0; k < r.cells.size(); ++k) own[k] = field[r.cells[k]];
        values =
            distribute ? at_node(deck_, rnode, [&] { return distribute_by_field(measure, own, mean, base); }) : own;
    }
    // One law per distinct value (cells of equal value share it), each validated as the deck's.
    std::map<double, std::shared_ptr<const Material>> laws;
    r.cell_materials.resize(r.cells.size());
    const bool per_cell_density = v.string("cell_parameter_density") == "per_cell";
    if (per_cell_density) r.cell_densities.resize(r.cells.size());
    for (size_t k = 0; k < r.cells.size(); ++k) {
        auto& law = laws[values[k]];
        if (!law) {
            toml::table copy = mt;
            copy.insert_or_assign(param, values[k]);
            law = at_node(deck_, pnode, [&] {
                return make_plugin<Material>(deck_, reg_, copy,
                                             ctx + " material (" + param + " = " + fmt(values[k], 9) + " in cell " +
                                                 std::to_string(r.cells[k] + 1) + ")");
            });
        }
        r.cell_materials[k] = law;
        if (per_cell_density)
            r.cell_densities[k] = reference_density_ ? law->reference_density() : law->current_density();
    }
    // Summary: the volume mean (the deck's value for rule distribute), min and max.
    double vol = 0, sum = 0, lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < values.size(); ++k) {
        vol += measure[k];
        sum += measure[k] * values[k];
        lo = std::min(lo, values[k]);
        hi = std::max(hi, values[k]);
    }
    m_.summary_scalars.emplace_back(r.name + "_" + param + "_mean", sum / vol);
    m_.summary_scalars.emplace_back(r.name + "_" + param + "_min", lo);
    m_.summary_scalars.emplace_back(r.name + "_" + param + "_max", hi);
    const std::string name = "cell_parameter_" + param;
    auto it =
        std::find_if(m_.cell_fields.begin(), m_.cell_fields.end(), [&](const auto& f) { return f.first == name; });
    if (it == m_.cell_fields.end()) {
        m_.cell_fields.emplace_back(name, std::vector<double>(m_.system->mesh().num_cells(), NAN));
        it = std::prev(m_.cell_fields.end());
    }
    for (size_t k = 0; k < r.cells.size(); ++k) it->second[r.cells[k]] = values[k];
}

void ModelReader::read_dirichlet() {
    auto dirichlet = tables_at(deck_, root_, "dirichlet");
    const Mesh& msh = m_.system->mesh();
    for (size_t i = 0; i < dirichlet.size(); ++i) {
        toml::table& t = *dirichlet[i];
        const std::string ctx = "[[dirichlet]] #" + std::to_string(i + 1);
        ParamValues v = deck_.validate(t, deck_section("dirichlet").params, ctx);
        const toml::node* comp_node = t.get("components");
        const std::array<bool, 3> c = at_node(deck_, comp_node ? *comp_node : static_cast<const toml::node&>(t), [&] {
            // "all": u = 0 in every component of the mesh (xy in 2D, xyz in 3D)
            const std::string& k = v.string("components");
            return m_.system->dofs().components(k != "all" ? k : (msh.dim == 3 ? "xyz" : "xy"));
        });
        if (v.string("facets").empty() == v.string("points").empty())
            throw Error(deck_.where(t) + ": " + ctx + " needs exactly one of 'facets' or 'points'");
        const bool facets = !v.string("facets").empty();
        const std::string group = facets ? v.string("facets") : v.string("points");
        m_.system->constrain(at_node(deck_, *t.get(facets ? "facets" : "points"),
                                     [&] { return msh.nodes_of(group, facets ? msh.dim - 1 : 0); }),
                             c);
    }
    const auto& fixed = m_.system->constrained();
    if (!fixed.empty() && std::all_of(fixed.begin(), fixed.end(), [](char f) { return f != 0; }))
        throw Error(deck_.where(*dirichlet.back()) +
                    ": [[dirichlet]] fixes every degree of freedom of the mesh: nothing can move, so there is "
                    "nothing to solve (e.g. a 3D mesh of one layer between two clamped end faces); fix fewer nodes "
                    "or use more layers");
}

void ModelReader::read_surfaces() {
    auto surfaces = tables_at(deck_, root_, "surface");
    for (size_t i = 0; i < surfaces.size(); ++i) {
        toml::table& t = *surfaces[i];
        const std::string ctx = "[[surface]] #" + std::to_string(i + 1);
        const Section& sec = deck_section("surface");
        ParamValues v = deck_.validate(t, sec.params, ctx, sec.own_keys());
        SurfaceTerm s;
        s.name = v.string("facets");
        s.facets = at_node(deck_, *t.get("facets"), [&] { return m_.system->facet_group(s.name); });
        check_moves(t, s.facets, ctx, "holds its law on");
        toml::table* lt = table_at(deck_, t, "law", ctx);
        if (!lt) throw Error(deck_.where(t) + ": " + ctx + " needs a law = { type = \"...\", ... }");
        s.law = make_plugin<SurfaceLaw>(deck_, reg_, *lt, ctx + " law");
        s.law_type = plugin_entry(deck_, reg_, *lt, Kind::surface_law, ctx + " law").name;
        at_node(deck_, *lt, [&] {
            m_.system->add_surface(std::move(s));
            return 0;
        });
    }
}

void ModelReader::read_tractions() {
    auto tractions = tables_at(deck_, root_, "traction");
    System& sys = *m_.system;
    for (size_t i = 0; i < tractions.size(); ++i) {
        toml::table& t = *tractions[i];
        const std::string ctx = "[[traction]] #" + std::to_string(i + 1);
        ParamValues v = deck_.validate(t, deck_section("traction").params, ctx);
        const auto& val = v.real_list("value");
        const int dim = sys.dim();
        if (val.size() != static_cast<size_t>(dim))
            throw Error(deck_.where(*t.get("value")) + ": 'value' in " + ctx +
                        (dim == 3 ? " needs 3 entries [t_x, t_y, t_z] on a 3D mesh" : " needs 2 entries [t_x, t_y]"));
        TractionTerm tt;
        tt.name = v.string("facets");
        tt.facets = at_node(deck_, *t.get("facets"), [&] { return sys.facet_group(tt.name); });
        check_moves(t, tt.facets, ctx, "loads");
        tt.nodal_traction.assign(sys.mesh().nodes.size(), Vec3::Zero());
        const Vec3 value(val[0], val[1], dim == 3 ? val[2] : 0.0);
        for (int n : sys.mesh().nodes_of(tt.name, dim - 1)) tt.nodal_traction[n] = value;
        m_.traction_phases.push_back({static_cast<int>(sys.tractions().size()), v.string("active")});
        sys.add_traction(std::move(tt));
    }
}

std::string ModelReader::facets_key(toml::table& t, const std::string& ctx) const {
    toml::node* n = t.get("facets");
    if (!n || !n->value<std::string>()) throw Error(deck_.where(t) + ": " + ctx + " needs facets = \"<facet group>\"");
    return *n->value<std::string>();
}

/// A coupling tied to the time step (TimeStepCheck) is asked about [time] dt now, so that
/// `vfsim check` and the run refuse it before the static solve, at the key it blames.
void ModelReader::check_coupling_time_step(const toml::table& t, const Coupling& c, const std::string& context) {
    const auto* tc = dynamic_cast<const TimeStepCheck*>(&c);
    if (!tc || !m_.settings.dynamic) return;
    const TimeStepRefusal r = tc->check_time_step(m_.settings.dt);
    if (r.reason.empty()) return;
    const toml::node* key = r.key.empty() ? nullptr : t.get(r.key);
    std::string dt_at = "[time] dt";
    if (const toml::table* time = root_.get_as<toml::table>("time"))
        if (const toml::node* dt = time->get("dt")) dt_at += " (" + deck_.where(*dt) + ")";
    throw Error(deck_.where(key ? *key : static_cast<const toml::node&>(t)) + ": " + context + ": " +
                (r.key.empty() ? "" : (key ? r.key : r.key + " (default)") + ": ") + r.reason + "; the time step is " +
                dt_at);
}

void ModelReader::read_couplings() {
    auto flows = tables_at(deck_, root_, "flow");
    System& sys = *m_.system;
    for (size_t i = 0; i < flows.size(); ++i) {
        toml::table& t = *flows[i];
        const std::string ctx = flows.size() == 1 ? "[flow]" : "[[flow]] #" + std::to_string(i + 1);
        const TypeEntry& e = plugin_entry(deck_, reg_, t, Kind::coupling, ctx);
        CouplingBlock b;
        b.context = ctx + " (" + e.name + ")";
        b.law = make_plugin<Coupling>(deck_, reg_, t, ctx, deck_section("flow").own_keys());
        check_coupling_time_step(t, *b.law, ctx + " (" + e.name + ")");
        ParamValues v = deck_.validate(t, deck_section("flow").params, ctx, plugin_keys(e));
        b.group = v.string("facets");
        if (b.group.empty() && b.law->loads_surface())
            throw Error(deck_.where(t) + ": " + b.context + " loads a surface and needs facets = \"<facet group>\"");
        if (!b.group.empty()) b.facets = at_node(deck_, *t.get("facets"), [&] { return sys.facet_group(b.group); });
        if (b.law->loads_surface()) check_moves(t, b.facets, b.context, "loads");
        if (b.law->loads_surface()) {
            PressureTerm pt;
            pt.name = b.group;
            pt.facets = b.facets;
            b.pressure_term = static_cast<int>(sys.pressures().size());
            sys.add_pressure(std::move(pt));
        }
        const toml::node& where = t.get("facets") ? *t.get("facets") : static_cast<const toml::node&>(t);
        at_node(deck_, where, [&] {
            m_.couplings.add(sys, std::move(b), m_.signals, m_.constants);
            return 0;
        });
        flow_tables_.push_back(&t);
    }
}

void ModelReader::read_contacts() {
    auto contacts = tables_at(deck_, root_, "contact");
    System& sys = *m_.system;
    for (size_t i = 0; i < contacts.size(); ++i) {
        toml::table& t = *contacts[i];
        const std::string ctx = contacts.size() == 1 ? "[contact]" : "[[contact]] #" + std::to_string(i + 1);
        const TypeEntry& e = plugin_entry(deck_, reg_, t, Kind::contact, ctx);
        // A plane must be given: plane_from, or else plane_at in the deck itself (the default 0 is
        // written back for the resolved deck, which then names both and stays valid).
        const toml::node* from = t.get("plane_from");
        const bool from_given = from && from->value<std::string>() && !from->value<std::string>()->empty();
        if (!from_given && !t.get("plane_at"))
            throw Error(deck_.where(t) + ": " + ctx +
                        " needs its plane: plane_from = \"<constant of another block>\" "
                        "(e.g. a flow's \"y_contact_m\") or plane_at = <position c in m>");
        // The block's own keys and the law's are validated separately: each set names its context.
        ParamList kernel_keys = deck_section("contact").params;
        ParamValues v = deck_.validate(t, kernel_keys, ctx, plugin_keys(e));
        ContactBlock b;
        b.name = v.string("name");
        b.context = ctx + " (" + e.name + ")";
        b.plane_from = v.string("plane_from");
        b.plane_at = v.real("plane_at");
        // [n_x, n_y] or [n_x, n_y, n_z]; in 2D n_z must be 0, in 3D two entries mean n_z = 0.
        const auto& nv = v.real_list("normal");
        const Vec3 normal =
            nv.size() == 2 || nv.size() == 3 ? Vec3(nv[0], nv[1], nv.size() == 3 ? nv[2] : 0.0) : Vec3::Zero();
        if (!(std::abs(normal.norm() - 1.0) < 1e-12) || (sys.dim() == 2 && normal.z() != 0))
            throw Error(deck_.where(*t.get("normal")) + ": 'normal' in " + ctx + " must be a unit vector " +
                        (sys.dim() == 2 ? "[n_x, n_y] in the plane of this 2D mesh" : "[n_x, n_y, n_z]"));
        std::vector<std::string> block_keys;
        for (const ParamSpec& p : kernel_keys.specs()) block_keys.push_back(p.name);
        ContactTerm ct;
        ct.name = facets_key(t, ctx);
        ct.law = make_plugin<Contact>(deck_, reg_, t, ctx, block_keys);
        ct.law_type = e.name;
        ct.block = ctx;
        ct.facets = at_node(deck_, *t.get("facets"), [&] { return sys.facet_group(ct.name); });
        check_moves(t, ct.facets, b.context, "acts on");
        ct.normal = normal;
        b.term = static_cast<int>(sys.contacts().size());
        sys.add_contact(std::move(ct));
        at_node(deck_, t, [&] {
            m_.contacts.add(std::move(b), sys.dim(), m_.signals);
            return 0;
        });
        contact_tables_.push_back(&t);
    }
}

/// What a postprocessor may resolve when it is set up: the model's signals and contact blocks.
class ModelSetup final : public RunSetup {
public:
    ModelSetup(const Model& m, std::string who) : m_(m), who_(std::move(who)) {}
    int signal(const std::string& name) const override { return m_.signals.resolve(name, who_); }
    int contact(const std::string& name) const override {
        try {
            return m_.contacts.index(name);
        } catch (const Error& e) {
            throw Error(who_ + ": " + e.what());
        }
    }

private:
    const Model& m_;
    std::string who_;
};

void ModelReader::read_postprocessors() {
    auto post = tables_at(deck_, root_, "postprocess");
    for (size_t i = 0; i < post.size(); ++i) {
        const std::string ctx = "[[postprocess]] #" + std::to_string(i + 1);
        auto p = make_plugin<Postprocessor>(deck_, reg_, *post[i], ctx, deck_section("postprocess").own_keys());
        const std::string who = ctx + " (" + post[i]->get("type")->value<std::string>().value_or("") + ")";
        // The same block twice writes the same summary keys and fields: the second would
        // silently overwrite the first.
        for (size_t j = 0; j < i; ++j)
            if (*post[j] == *post[i])
                throw Error(deck_.where(*post[i]) + ": " + who + " repeats " + m_.post_context[j] +
                            " with the same parameters: its results would overwrite the other's; remove one");
        at_node(deck_, *post[i], [&] {
            p->setup(ModelSetup(m_, who));
            return 0;
        });
        m_.post.push_back(std::move(p));
        m_.post_context.push_back(who);
    }
}

/// Signals and constants named by the blocks, once every block has published its own (a chain
/// may name a later coupling's signal). Errors point at the naming key.
void ModelReader::resolve_names() {
    auto where = [](toml::table& t, const char* key) -> const toml::node& {
        return t.get(key) ? *t.get(key) : static_cast<const toml::node&>(t);
    };
    for (size_t k = 0; k < flow_tables_.size(); ++k)
        at_node(deck_, *flow_tables_[k], [&] {
            m_.couplings.resolve_inputs(m_.signals, static_cast<int>(k));
            return 0;
        });
    for (size_t k = 0; k < contact_tables_.size(); ++k)
        at_node(deck_, where(*contact_tables_[k], "plane_from"), [&] {
            m_.contacts.resolve(m_.constants, static_cast<int>(k));
            return 0;
        });
}

void ModelReader::check_time_grid() const {
    const RunSettings& s = m_.settings;
    if (!s.dynamic) return;
    if (s.t_end < s.dt)
        throw Error(deck_.where(*root_.get("time")) + ": [time] t_end = " + fmt(s.t_end) +
                    " s is shorter than dt = " + fmt(s.dt) + " s");
    // The step counter is an int: refuse a grid it cannot count rather than wrap to 0 steps.
    if (std::round(s.t_end / s.dt) > static_cast<double>(std::numeric_limits<int>::max()))
        throw Error(deck_.where(*root_.get("time")) + ": [time] t_end / dt = " + fmt(s.t_end / s.dt) +
                    " steps is more than the " + std::to_string(std::numeric_limits<int>::max()) +
                    " a run can take; raise dt or shorten t_end");
    // The run takes round(t_end / dt) steps: a t_end between two steps would silently end the
    // run at another time than the deck says. Refused unless within round-off.
    const double ratio = s.t_end / s.dt, steps = std::round(ratio);
    if (std::abs(ratio - steps) > 1e-9 * steps) {
        const double below = std::floor(ratio) * s.dt, above = std::ceil(ratio) * s.dt;
        throw Error(deck_.where(*root_.get("time")) + ": [time] t_end = " + fmt(s.t_end) +
                    " s is not a whole number of time steps dt = " + fmt(s.dt) + " s (t_end / dt = " + fmt(ratio) +
                    "); the run would end at " + fmt(steps * s.dt) + " s instead. Set t_end to a multiple of dt (" +
                    fmt(below) + " or " + fmt(above) + " s) or choose a dt that divides it");
    }
}

}  // namespace

Model build_model(const Registry& reg, Deck& deck, const BuildOptions& options) {
    return ModelReader(reg, deck, options).read();
}

}  // namespace vfsim
