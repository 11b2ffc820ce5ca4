#include "run/kernel_sections.hpp"

#include <limits>

namespace vfsim::sections {

namespace {
// The kernel keeps counts as int: a larger deck value would wrap (load_steps = 2^32 became 0
// load levels and a "converged" static state that was never solved), so it is out of range.
constexpr double int_max = std::numeric_limits<int>::max();
}  // namespace

ParamList mesh() {
    ParamList p;
    p.string("file", "Gmsh mesh file (MSH 2.2 or 4.1 ASCII), relative to the deck's folder");
    p.real("scale", "m", "length of one mesh unit in metres (0.01 for a mesh drawn in cm)").fallback(1.0).positive();
    return p;
}

ParamList time() {
    ParamList p;
    p.real("dt", "s", "time step Δt").positive();
    p.real("t_end", "s", "final time; 0 solves the static state only").non_negative();
    return p;
}

ParamList newmark() {
    ParamList p;
    p.real("gamma", "1", "Newmark γ (½ = no numerical damping)").fallback(0.5).positive();
    p.real("beta", "1", "Newmark β (¼ = average acceleration)").fallback(0.25).positive();
    return p;
}

ParamList newton() {
    ParamList p;
    p.real("abs_tol", "N/m", "converged when ‖R‖ ≤ abs_tol (residual per unit depth)").fallback(1e-11).positive();
    p.real("rel_tol", "1", "converged when ‖R‖ ≤ rel_tol ‖R₀‖").fallback(1e-10).positive();
    p.integer("max_iterations", "1", "iteration limit per solve").fallback(std::int64_t{50}).range(1, int_max);
    p.integer("divergence_window", "1", "fail when ‖R_k‖ > ‖R_{k−window}‖")
        .fallback(std::int64_t{4})
        .range(1, int_max);
    p.string("jacobian", "time steps: a fresh exact Jacobian every iteration, or reuse the last factorisation")
        .fallback(std::string("exact"))
        .one_of({"exact", "reuse"});
    p.real("refresh_ratio", "1", "with jacobian = \"reuse\": refresh when an iteration reduces ‖R‖ by less")
        .fallback(0.03)
        .range(0.0, 1.0, /*hi_open=*/true, /*lo_open=*/true);
    return p;
}

ParamList statics() {
    ParamList p;
    p.integer("load_steps", "1", "load levels of the static solve (ramp of dead loads and swelling)")
        .fallback(std::int64_t{1})
        .range(1, int_max);
    return p;
}

ParamList dirichlet() {
    ParamList p;
    p.string("facets", "line group whose nodes are fixed").fallback(std::string());
    p.string("points", "point group whose nodes are fixed").fallback(std::string());
    p.string("components", "fixed displacement components (u = 0)")
        .fallback(std::string("xy"))
        .one_of({"x", "y", "xy", "z", "xz", "yz", "xyz"});
    return p;
}

ParamList region() {
    ParamList p;
    p.string("cells", "triangle group of the region; its name prefixes the region's summary keys");
    return p;
}

ParamList surface() {
    ParamList p;
    p.string("facets", "line group the surface law acts on");
    return p;
}

ParamList traction() {
    ParamList p;
    p.string("facets", "line group loaded by a dead traction");
    p.real_list("value", "Pa", "traction vector [t_x, t_y] (force per reference area)");
    p.string("active", "when the load acts").fallback(std::string("always")).one_of({"always", "static", "dynamic"});
    return p;
}

ParamList glottis() {
    ParamList p;
    p.real("half_gap", "m", "symmetry plane above the highest node: Y_mid = y_max + half_gap").fallback(3e-4).positive();
    p.real("contact_offset", "m", "contact plane below the symmetry plane: Y_c = Y_mid − offset; A_lb = 2·offset")
        .fallback(3e-5)
        .positive();
    p.string("y_max_from", "configuration whose highest node sets Y_mid (swollen = constant prephonatory gap)")
        .fallback(std::string("reference"))
        .one_of({"reference", "swollen"});
    return p;
}

ParamList model() {
    ParamList p;
    p.string("density", "mass density in the inertia: the law's current (e.g. swollen) or reference value")
        .fallback(std::string("current"))
        .one_of({"current", "reference"});
    return p;
}

ParamList output() {
    ParamList p;
    p.integer("fields_every", "1", "write ParaView fields every N steps (0: static state and last step only)")
        .fallback(std::int64_t{0})
        .range(0, int_max);
    p.string("probes", "comma-separated point groups whose displacement goes to timeseries.csv")
        .fallback(std::string());
    return p;
}

ParamList failure() {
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

const std::vector<std::string>& top_level_keys() {
    static const std::vector<std::string> keys = {"params",   "plugins", "mesh",    "time",    "newmark",
                                                  "newton",   "static",  "dirichlet", "region", "surface",
                                                  "traction", "flow",    "contact", "glottis", "model",
                                                  "output",   "postprocess", "failure"};
    return keys;
}

}  // namespace vfsim::sections
