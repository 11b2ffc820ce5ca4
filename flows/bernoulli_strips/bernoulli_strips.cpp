// One 2D Bernoulli channel per node plane of an extruded fold; the physics is written out in
// bernoulli_strips.hpp: each strip solved alone from its own nodes, q̄ the trapezoid mean over
// the planes, gw the global minimum width.
#include "bernoulli_strips.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

#include <vfsim/error.hpp>

#include "../bernoulli_fixed_separation/bernoulli_fixed_separation.hpp"
#include "../bernoulli_separation/bernoulli_separation.hpp"

namespace vfsim::laws {

namespace {

/// Drops the scalars of the strips' own setup (the strip flow writes the shared ones itself).
struct Discard final : Results {
    void scalar(const std::string&, double) override {}
    void cell_field(const std::string&, const std::vector<double>&) override {}
};

std::unique_ptr<BernoulliFlow> make_strip_flow(const BernoulliStripsParameters& p) {
    if (p.variant == "separation") {
        BernoulliSeparationParameters s;
        s.p_sub = p.p_sub, s.p_sup = p.p_sup, s.r_sep = p.r_sep, s.rho_air = p.rho_air, s.channel = p.channel;
        return std::make_unique<BernoulliSeparation>(s);
    }
    if (p.variant == "fixed_separation") {
        BernoulliFixedSeparationParameters s;
        s.p_sub = p.p_sub, s.p_sup = p.p_sup, s.rho_air = p.rho_air, s.channel = p.channel;
        s.separation_point = p.separation_point;
        return std::make_unique<BernoulliFixedSeparation>(s);
    }
    throw Error("bernoulli_strips: unknown variant '" + p.variant +
                "'; valid values: separation (area ratio r_sep), fixed_separation (named point)");
}

}  // namespace

BernoulliStrips::BernoulliStrips(const BernoulliStripsParameters& p) : par_(p) {
    if (p.planes < 1) throw Error("bernoulli_strips: planes = " + std::to_string(p.planes) + " must be >= 1");
    for (int j = 0; j < p.planes; ++j) flows_.push_back(make_strip_flow(p));
    q_.assign(p.planes, 0.0);
    gw_.assign(p.planes, NAN);
}

SignalList BernoulliStrips::signals() const {
    SignalList s = {{"glottal_width_m", "m", "global minimum width min over all strips of 2(Y_mid − y), unclamped"},
                    {"flow_rate_m2_s", "m^2/s", "z-averaged flow rate q̄ (trapezoid weights ½, 1, …, 1, ½)"}};
    for (int j = 0; j < par_.planes; ++j)
        s.push_back({"flow_rate_strip" + std::to_string(j) + "_m2_s", "m^2/s",
                     "flow rate per unit depth of strip " + std::to_string(j)});
    for (int j = 0; j < par_.planes; ++j)
        s.push_back({"glottal_width_strip" + std::to_string(j) + "_m", "m",
                     "minimum width of strip " + std::to_string(j) + ", unclamped"});
    return s;
}

std::vector<std::string> BernoulliStrips::input_signals() const {
    return par_.p_sup_from.empty() ? std::vector<std::string>{} : std::vector<std::string>{par_.p_sup_from};
}

void BernoulliStrips::setup(const CouplingSurface& s, Results& r) {
    // On a 2D mesh the whole surface is the one strip of the plane z = 0 (planes = 1).
    if (s.dim != 3 && s.dim != 2)
        throw Error("bernoulli_strips: the mesh is " + std::to_string(s.dim) + "D; the strip flow needs 2D or 3D");
    layout_ = build_strips(s.reference, s.group, "bernoulli_strips");
    const int n_planes = static_cast<int>(layout_.z.size());
    if (n_planes != par_.planes)
        throw Error("bernoulli_strips: planes = " + std::to_string(par_.planes) + " in the deck, but the surface '" +
                    s.group + "' has nodes on " + std::to_string(n_planes) +
                    " planes (NZ + 1); set planes = " + std::to_string(n_planes));
    std::vector<int> strip_of(s.nodes.size()), index_in(s.nodes.size());
    for (int j = 0; j < n_planes; ++j)
        for (size_t i = 0; i < layout_.strips[j].size(); ++i)
            strip_of[layout_.strips[j][i]] = j, index_in[layout_.strips[j][i]] = static_cast<int>(i);
    Discard discard;
    x_strip_.assign(n_planes, {});
    for (int j = 0; j < n_planes; ++j) {
        CouplingSurface sj;
        sj.group = s.group + " (strip " + std::to_string(j) + ")";
        sj.dim = 2;  // each strip is a unit-depth 2D channel
        for (int i : layout_.strips[j]) {
            sj.nodes.push_back(s.nodes[i]);
            sj.reference.push_back(s.reference[i]);
            sj.static_position.push_back(s.static_position[i]);
        }
        for (const auto& [name, i] : s.named_points)
            if (strip_of[i] == j) sj.named_points.emplace_back(name, index_in[i]);
        sj.body_max_reference = s.body_max_reference;  // Y_mid from the whole fold
        sj.body_max_static = s.body_max_static;
        try {
            flows_[j]->setup(sj, discard);
        } catch (const Error& e) {
            throw Error("bernoulli_strips: strip " + std::to_string(j) + " (z = " + std::to_string(layout_.z[j]) +
                        " m): " + e.what());
        }
        x_strip_[j].resize(sj.nodes.size());
    }
    const SymmetricChannel& ch = flows_.front()->channel();
    r.scalar("y_mid_m", ch.y_mid());
    r.scalar("y_contact_m", ch.y_mid() - par_.channel.contact_offset);
    r.scalar("area_lower_bound_m", ch.area_floor());
    r.scalar("prephonatory_gap_m", widths(s.static_position));
    r.scalar("flow_strips", n_planes);
    r.scalar("flow_strip_nodes", layout_.nodes_per_strip());
    ready_ = true;
}

double BernoulliStrips::widths(const std::vector<Vec3>& x) noexcept {
    double gw = std::numeric_limits<double>::infinity();
    const double y_mid = flows_.front()->channel().y_mid();
    for (size_t j = 0; j < layout_.strips.size(); ++j) {
        double w = std::numeric_limits<double>::infinity();
        for (int i : layout_.strips[j]) w = std::min(w, 2 * (y_mid - x[i].y()));
        gw_[j] = w;
        gw = std::min(gw, w);
    }
    return gw;
}

Status BernoulliStrips::start(const CouplingStep& in, CouplingOutput& out) noexcept {
    if (!ready_ || in.x->size() != layout_.strips.size() * layout_.nodes_per_strip()) return Status::failed;
    const int n = par_.planes;
    out.signals[0] = widths(*in.x);
    out.signals[1] = 0.0;
    for (int j = 0; j < n; ++j) out.signals[2 + j] = 0.0, out.signals[2 + n + j] = gw_[j];
    return Status::ok;
}

Status BernoulliStrips::evaluate(const CouplingStep& in, CouplingOutput& out) noexcept {
    if (!ready_) return Status::failed;
    const std::vector<Vec3>& x = *in.x;
    if (x.size() != layout_.strips.size() * layout_.nodes_per_strip()) return Status::failed;
    const double p_sup = par_.p_sup_from.empty() ? par_.p_sup : in.inputs[0];
    const int n = par_.planes;
    for (int j = 0; j < n; ++j) {
        const std::vector<int>& strip = layout_.strips[j];
        std::vector<Vec3>& xs = x_strip_[j];
        for (size_t i = 0; i < strip.size(); ++i) xs[i] = x[strip[i]];
        if (const Status st = flows_[j]->solve(xs, p_sup, work_); st != Status::ok) return st;
        if (out.pressure.size() == x.size())
            for (size_t i = 0; i < strip.size(); ++i) out.pressure[strip[i]] = work_.p[i];
        q_[j] = work_.q;
    }
    out.signals[0] = widths(x);
    out.signals[1] = trapezoid_mean(q_);
    for (int j = 0; j < n; ++j) out.signals[2 + j] = q_[j], out.signals[2 + n + j] = gw_[j];
    return Status::ok;
}

Status BernoulliStrips::pressure_derivative(const CouplingStep& in, std::vector<PressureSensitivity>& out) noexcept {
    if (!ready_) return Status::failed;
    const std::vector<Vec3>& x = *in.x;
    if (x.size() != layout_.strips.size() * layout_.nodes_per_strip()) return Status::failed;
    const double p_sup = par_.p_sup_from.empty() ? par_.p_sup : in.inputs[0];
    try {
        out.clear();
        for (size_t j = 0; j < layout_.strips.size(); ++j) {
            const std::vector<int>& strip = layout_.strips[j];
            std::vector<Vec3>& xs = x_strip_[j];
            for (size_t i = 0; i < strip.size(); ++i) xs[i] = x[strip[i]];
            if (const Status st = flows_[j]->solve(xs, p_sup, work_); st != Status::ok) return st;
            flows_[j]->append_derivative(work_, &strip, out);
        }
    } catch (const std::bad_alloc&) {
        return Status::failed;
    }
    return Status::ok;
}

}  // namespace vfsim::laws
