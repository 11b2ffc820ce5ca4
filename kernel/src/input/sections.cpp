// The deck's section table (see sections.hpp). Each section's keys are declared in one function
// below; deck_sections() puts them together with the rest of each section's description.
#include "input/sections.hpp"

#include <limits>

#include <vfsim/error.hpp>

namespace vfsim {

namespace {
// The kernel keeps counts as int: a larger deck value would wrap (load_steps = 2^32 became 0
// load levels and a "converged" static state that was never solved), so it is out of range.
constexpr double int_max = std::numeric_limits<int>::max();

// --- the keys of each section ---

ParamList mesh_keys() {
    ParamList p;
    p.string("file", "Gmsh mesh file (MSH 2.2 or 4.1 ASCII), relative to the deck's folder");
    p.real("scale", "m", "length of one mesh unit in metres (0.01 for a mesh drawn in cm)").fallback(1.0).positive();
    return p;
}

ParamList time_keys() {
    ParamList p;
    p.real("dt", "s", "time step Δt").positive();
    p.real("t_end", "s", "final time; 0 solves the static state only").non_negative();
    return p;
}

ParamList newmark_keys() {
    ParamList p;
    // Unconditional stability needs γ ≥ ½ and β ≥ γ/2 (the pair is checked by the model);
    // γ > ½ damps, and beyond 1 the scheme is only first-order and absurdly dissipative.
    p.real("gamma", "1", "Newmark γ (½ = no numerical damping; > ½ damps)").fallback(0.5).range(0.5, 1.0);
    p.real("beta", "1", "Newmark β (¼ = average acceleration); needs β ≥ γ/2")
        .fallback(0.25)
        .range(0.0, 1.0, false, true);
    return p;
}

ParamList newton_keys() {
    ParamList p;
    p.real("abs_tol", "N/m", "converged when ‖R‖ ≤ abs_tol (residual per unit depth)").fallback(1e-11).positive();
    p.real("rel_tol", "1", "converged when ‖R‖ ≤ rel_tol ‖R₀‖").fallback(1e-10).positive();
    // physics-spec §5.3: the reference code stacks the Newmark rate rows into its Newton vector,
    // so its relative test is relative to a large start residual; "reference" reproduces it.
    p.string("convergence",
             "time steps: residual = ‖R‖ ≤ abs_tol or ‖R‖ ≤ rel_tol ‖R₀‖ (R₀ at the predictor); reference = "
             "the reference code's test ‖R‖ ≤ max(abs_tol, rel_tol·‖r₀‖) with r₀ its start vector in CGS, "
             "Newmark rate rows included (looser: 3.0 instead of 5.4 solves per step on the validation deck)")
        .fallback(std::string("residual"))
        .one_of({"residual", "reference"});
    p.string("contact_update",
             "with jacobian = \"reuse\": none, or woodbury = the contact stiffness of every iterate added to the "
             "reused factorisation as a low-rank (Woodbury) correction (fewer refactorisations while in contact)")
        .fallback(std::string("none"))
        .one_of({"none", "woodbury"});
    p.integer("max_iterations", "1", "iteration limit per solve").fallback(std::int64_t{50}).range(1, int_max);
    p.integer("divergence_window", "1", "fail when ‖R_k‖ > ‖R_{k−window}‖").fallback(std::int64_t{4}).range(1, int_max);
    p.string("jacobian", "time steps: a fresh exact Jacobian every iteration, or reuse the last factorisation")
        .fallback(std::string("exact"))
        .one_of({"exact", "reuse"});
    p.real("refresh_ratio", "1", "with jacobian = \"reuse\": refresh when an iteration reduces ‖R‖ by less")
        .fallback(0.03)
        .range(0.0, 1.0, /*hi_open=*/true, /*lo_open=*/true);
    // Opt-in: the default keeps the reuse-mode runs (the validation deck's) bitwise as before.
    p.string("secant",
             "with jacobian = \"reuse\": none, or broyden = rank-one secant corrections of the reused "
             "factorisation within each solve (fewer iterations)")
        .fallback(std::string("none"))
        .one_of({"none", "broyden"});
    // Measured in bench/solvers_3d.cpp: METIS fills the 3D tangent less than AMD; in 2D they
    // are alike and AMD keeps the 2D validation runs bitwise as before.
    p.string("ordering", "fill-reducing ordering of the sparse LU: auto = METIS on a 3D mesh, AMD in 2D")
        .fallback(std::string("auto"))
        .one_of({"auto", "amd", "metis"});
    return p;
}

ParamList statics_keys() {
    ParamList p;
    p.integer("load_steps", "1", "load levels of the static solve (ramp of the dead loads and the laws' eigenstrains)")
        .fallback(std::int64_t{1})
        .range(1, int_max);
    // The same converged state to the Newton tolerance either way; reuse costs more iterations
    // but far fewer factorisations (coarse 3D M5: 150 iterations and 31 factorisations instead
    // of 103 and 103, 2.6x less CPU time).
    p.string("jacobian", "static solve: a fresh exact Jacobian every iteration, or reuse the last factorisation")
        .fallback(std::string("exact"))
        .one_of({"exact", "reuse"});
    return p;
}

ParamList dirichlet_keys() {
    ParamList p;
    p.string("facets", "line group whose nodes are fixed").fallback(std::string());
    p.string("points", "point group whose nodes are fixed").fallback(std::string());
    p.string("components", "fixed displacement components (u = 0); z only on a 3D mesh; all = every component")
        .fallback(std::string("all"))
        .one_of({"all", "x", "y", "xy", "z", "xz", "yz", "xyz"});
    return p;
}

ParamList region_keys() {
    ParamList p;
    p.string("cells", "triangle group of the region; its name prefixes the region's summary keys");
    p.string("cell_parameter",
             "a real parameter of the material given per cell (e.g. \"v\"); empty: the same "
             "law in every cell")
        .fallback(std::string());
    p.string("cell_parameter_rule",
             "distribute: x_c = base + κ D_c with the deck's value as the region's volume mean (D = the earlier "
             "run's field); values: x_c = the earlier run's field as it is; file: x_c from cell_parameter_file")
        .fallback(std::string("distribute"))
        .one_of({"distribute", "values", "file"});
    p.string("cell_parameter_run",
             "folder of the earlier vfsim run whose cell field sets the parameter (relative to the deck); not "
             "needed when the deck's value equals cell_parameter_base")
        .fallback(std::string());
    p.string("cell_parameter_file",
             "rule file: text file of one value per mesh cell in the mesh's cell order (relative to the deck; "
             "'#' lines are comments), read exactly (17 significant digits round-trip)")
        .fallback(std::string());
    p.string("cell_parameter_field", "cell array of the earlier run's averages.vtu, e.g. a damage measure")
        .fallback(std::string("viscous_dissipation_mean_w_m3"));
    p.real("cell_parameter_base", "1",
           "value where the field is zero (rule distribute); the earlier run must have had the parameter at it")
        .fallback(1.0);
    p.string("cell_parameter_density",
             "mass density of the cells: that of the region's mean value in every cell (as the reference code), or "
             "each cell's own (the physical choice)")
        .fallback(std::string("mean"))
        .one_of({"mean", "per_cell"});
    return p;
}

ParamList surface_keys() {
    ParamList p;
    p.string("facets", "line group the surface law acts on");
    return p;
}

ParamList traction_keys() {
    ParamList p;
    p.string("facets", "line group loaded by a dead traction");
    p.real_list("value", "Pa", "traction vector [t_x, t_y] (force per reference area)");
    p.string("active", "when the load acts").fallback(std::string("always")).one_of({"always", "static", "dynamic"});
    return p;
}

ParamList flow_keys() {
    ParamList p;
    p.string("facets",
             "facet group the coupling lives on (and loads with its pressure); needed by a coupling "
             "that loads a surface, optional for one that does not (an acoustic duct)")
        .fallback(std::string());
    return p;
}

ParamList contact_keys() {
    ParamList p;
    p.string("facets", "facet group that may touch the rigid plane");
    p.string("name", "name of the block: prefix of its signals <name>_force_n_per_m, <name>_length_m")
        .fallback(std::string("contact"));
    p.real_list("normal", "1", "unit normal n of the rigid plane {x : x·n = c}, pointing from the body to the plane")
        .fallback(std::vector<double>{0.0, 1.0});
    p.real("plane_at", "m", "plane position c when plane_from is empty (0: the plane through the origin)")
        .fallback(0.0);
    p.string("plane_from",
             "constant published by another block that gives c, e.g. a flow's \"y_contact_m\"; "
             "overrides plane_at")
        .fallback(std::string());
    return p;
}

ParamList model_keys() {
    ParamList p;
    p.string("density",
             "mass density in the inertia: the law's current value (e.g. after a volume-changing eigenstrain) or its "
             "reference value")
        .fallback(std::string("current"))
        .one_of({"current", "reference"});
    return p;
}

ParamList output_keys() {
    ParamList p;
    p.integer("fields_every", "1", "write ParaView fields every N steps (0: static state and last step only)")
        .fallback(std::int64_t{0})
        .range(0, int_max);
    p.string("probes", "comma-separated point groups whose displacement goes to timeseries.csv")
        .fallback(std::string());
    return p;
}

ParamList failure_keys() {
    ParamList p;
    p.string("policy",
             "on a failed time step (Newton failure, a non-finite residual or J <= 0 in a cell): stop with the "
             "results so far, or redo the step as two half steps, recursively")
        .fallback(std::string("stop"))
        .one_of({"stop", "cut_step"});
    p.integer("max_cuts", "1", "with policy = \"cut_step\": how many times a step may be halved (Δt / 2^max_cuts)")
        .fallback(std::int64_t{4})
        .range(1, int_max);
    return p;
}

Section make(std::string name, SectionShape shape, SectionContent content, std::string doc, ParamList params = {}) {
    Section s;
    s.name = std::move(name);
    s.shape = shape;
    s.content = content;
    s.doc = std::move(doc);
    s.params = std::move(params);
    return s;
}

std::vector<Section> build_table() {
    using enum SectionShape;
    using C = SectionContent;
    std::vector<Section> t;
    t.push_back(make("params", table, C::values,
                     "named values, referenced elsewhere as \"${name}\" and set with --set params.name=..."));
    t.push_back(make("plugins", table, C::libraries, "plugin libraries to load before the deck is validated"));
    t.back().string_lists = {{"paths", "folders whose libvfsim_*.so are loaded, relative to the deck"},
                             {"load", "single libraries by path, relative to the deck"}};
    t.push_back(make("mesh", table, C::keys, "the Gmsh mesh and its length unit", mesh_keys()));
    t.back().required = true;
    t.push_back(make("time", table, C::keys, "the time grid of the Newmark steps (no [time]: the static state only)",
                     time_keys()));
    t.push_back(make("newmark", table, C::keys, "the Newmark parameters of the time integration", newmark_keys()));
    t.push_back(make("newton", table, C::keys, "Newton's method: tolerances, limits, Jacobian reuse", newton_keys()));
    t.push_back(make("static", table, C::keys, "the static solve before the time steps", statics_keys()));
    t.push_back(make("dirichlet", array, C::keys, "u = 0 on a line or point group", dirichlet_keys()));
    t.push_back(make("region", array, C::keys, "a triangle group with its material (and viscosity)", region_keys()));
    t.back().required = true;
    t.back().sub_tables = {{"material", Kind::material, true, "the hyperelastic law of the region's cells"},
                           {"viscosity", Kind::viscosity, false, "a viscous stress added to the material's"},
                           {"body", Kind::body_law, false,
                            "a body force -(k u + c u̇) per volume (e.g. mass-proportional damping, 2.5D tension)"}};
    t.push_back(make("surface", array, C::keys, "a surface law on a line group", surface_keys()));
    t.back().sub_tables = {{"law", Kind::surface_law, true, "the surface law (e.g. a membrane)"}};
    t.push_back(make("traction", array, C::keys, "a dead traction on a line group", traction_keys()));
    t.push_back(make("flow", array, C::plugin,
                     "a coupling (a channel flow, an acoustic duct …), evaluated after every step in deck order",
                     flow_keys()));
    t.back().plugin_kind = Kind::coupling;
    t.push_back(make("contact", array, C::plugin, "a rigid plane x·n = c against a facet group, with its contact law",
                     contact_keys()));
    t.back().plugin_kind = Kind::contact;
    t.push_back(make("model", table, C::keys, "model-wide choices", model_keys()));
    t.push_back(
        make("output", table, C::keys, "what is written besides summary.json and timeseries.csv", output_keys()));
    t.push_back(make("postprocess", array, C::plugin, "a postprocessor observing the static state and every step"));
    t.back().plugin_kind = Kind::postprocessor;
    t.push_back(make("failure", table, C::keys, "what a failed time step does", failure_keys()));
    return t;
}

}  // namespace

std::string Section::heading() const { return shape == SectionShape::array ? "[[" + name + "]]" : "[" + name + "]"; }

std::vector<std::string> Section::own_keys() const {
    std::vector<std::string> k;
    if (content == SectionContent::plugin) k.push_back("type");
    for (const ParamSpec& s : params.specs()) k.push_back(s.name);
    for (const SubTable& s : sub_tables) k.push_back(s.key);
    for (const StringListKey& s : string_lists) k.push_back(s.name);
    return k;
}

const std::vector<Section>& deck_sections() {
    static const std::vector<Section> table = build_table();
    return table;
}

const Section* find_section(std::string_view name) {
    for (const Section& s : deck_sections())
        if (name == s.name || name == s.heading() || name == "[" + s.name + "]") return &s;
    return nullptr;
}

const Section& deck_section(std::string_view name) {
    for (const Section& s : deck_sections())
        if (name == s.name) return s;
    throw Error("internal: the deck section table has no section '" + std::string(name) + "'");
}

std::vector<std::string> section_names() {
    std::vector<std::string> names;
    for (const Section& s : deck_sections()) names.push_back(s.name);
    return names;
}

}  // namespace vfsim
