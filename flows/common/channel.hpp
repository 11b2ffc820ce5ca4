#pragma once
/// @file channel.hpp
/// The symmetric glottal channel both quasi-steady Bernoulli flows live in, physics-spec §5–6:
/// one fold is modelled, the other is its mirror image about the symmetry plane y = Y_mid.
///
///     y_max  = max nodal y of the whole fold, reference (default) or static (swollen)
///              configuration (`y_max_from` = "reference" or "swollen")
///     Y_mid  = y_max + half_gap                 symmetry plane (m)
///     Y_c    = Y_mid − contact_offset           contact plane (m), a constant `y_contact_m`
///                                               that a [contact] block names as plane_from
///     A_lb   = 2 contact_offset                 area floor (m; the channel's full width)
///     A_i    = max(2 (Y_mid − y_i), A_lb)       safe width at surface node i (m, per unit depth)
///     gw     = min_i 2 (Y_mid − y_i)            glottal width, unclamped (signal glottal_width_m)
///
/// At setup the flow publishes y_mid_m, y_contact_m, area_lower_bound_m and the prephonatory
/// gap (gw of the static state, prephonatory_gap_m) into summary.json.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include <vfsim/coupling.hpp>
#include <vfsim/error.hpp>
#include <vfsim/params.hpp>

namespace vfsim::laws {

/// Parameters of the channel geometry (shared by the flows' declarations).
struct ChannelParameters {
    double half_gap = 3e-4;        ///< Y_mid − y_max (m)
    double contact_offset = 3e-5;  ///< Y_mid − Y_c (m)
    bool y_max_static = false;     ///< y_max from the static (swollen) state instead of the reference
};

/// Declares half_gap, contact_offset and y_max_from in a flow's ParamList.
inline void declare_channel_params(ParamList& p) {
    p.real("half_gap", "m", "symmetry plane above the fold's highest node: Y_mid = y_max + half_gap")
        .fallback(3e-4)
        .positive();
    p.real("contact_offset", "m",
           "contact plane below the symmetry plane: Y_c = Y_mid − offset (constant y_contact_m); area floor 2·offset")
        .fallback(3e-5)
        .positive();
    p.string("y_max_from",
             "configuration whose highest node sets Y_mid (swollen: the static state, a constant prephonatory gap)")
        .fallback(std::string("reference"))
        .one_of({"reference", "swollen"});
}

inline ChannelParameters read_channel_params(const ParamValues& v) {
    ChannelParameters c;
    c.half_gap = v.real("half_gap");
    c.contact_offset = v.real("contact_offset");
    c.y_max_static = v.string("y_max_from") == "swollen";
    // Y_c below y_max puts the contact plane inside the fold before anything moves: the first
    // step would fail as an inadmissible state without saying why.
    if (c.contact_offset > c.half_gap) {
        std::ostringstream m;
        m << "contact_offset = " << c.contact_offset << " m is larger than half_gap = " << c.half_gap
          << " m: the contact plane Y_c = Y_mid − contact_offset would lie below the fold's highest node "
             "(inside the fold at rest). Use contact_offset < half_gap (the study: 3e-5 < 3e-4)";
        throw Error(m.str());
    }
    return c;
}

/// The channel of a set-up flow.
class SymmetricChannel {
public:
    explicit SymmetricChannel(const ChannelParameters& p = {}) : par_(p) {}

    /// The constants the channel publishes (declared by the flow's constants()).
    static SignalList constants() {
        return {{"y_mid_m", "m", "symmetry plane Y_mid = y_max + half_gap"},
                {"y_contact_m", "m", "contact plane Y_c = Y_mid − contact_offset"},
                {"area_lower_bound_m", "m", "area floor A_lb = 2 contact_offset"}};
    }

    /// Y_mid, Y_c, A_lb from the surface's body extent; writes them and the prephonatory gap
    /// into r. Throws vfsim::Error for a surface without nodes or a non-finite result; `law`
    /// names the plugin in the message.
    void setup(const CouplingSurface& s, Results& r, const std::string& law) {
        std::ostringstream why;
        if (s.nodes.empty()) why << "the flow surface '" << s.group << "' has no nodes. ";
        if (s.dim != 2) why << "this flow is 2D (a chain of surface nodes); the mesh is " << s.dim << "D. ";
        const double y_max = par_.y_max_static ? s.body_max_static.y() : s.body_max_reference.y();
        y_mid_ = y_max + par_.half_gap;
        area_floor_ = 2.0 * par_.contact_offset;
        if (!std::isfinite(y_mid_)) why << "Y_mid = " << y_mid_ << " m must be finite. ";
        if (!(area_floor_ >= 0) || !std::isfinite(area_floor_))
            why << "the area floor 2 contact_offset = " << area_floor_ << " m must be finite and >= 0. ";
        if (!why.str().empty()) throw Error(law + ": " + why.str());
        n_nodes_ = s.nodes.size();
        r.scalar("y_mid_m", y_mid_);
        r.scalar("y_contact_m", y_mid_ - par_.contact_offset);
        r.scalar("area_lower_bound_m", area_floor_);
        r.scalar("prephonatory_gap_m", width(s.static_position));
    }

    /// Unclamped glottal width min_i 2 (Y_mid − y_i) of positions x (m).
    double width(const std::vector<Vec3>& x) const noexcept {
        double w = std::numeric_limits<double>::infinity();
        for (const Vec3& xi : x) w = std::min(w, 2 * (y_mid_ - xi.y()));
        return w;
    }

    /// Sizes `area` for the surface nodes x (current positions, m) and fills the safe widths
    /// A_i = max(2 (Y_mid − y_i), A_lb); i_min is the first index of the smallest. Returns
    /// failed for a wrong node count or no memory, inadmissible for a non-finite position.
    Status areas(const std::vector<Vec3>& x, std::vector<double>& area, std::size_t& i_min) const noexcept {
        if (x.size() != n_nodes_) return Status::failed;
        for (const Vec3& xi : x)
            if (!xi.allFinite()) return Status::inadmissible;
        try {
            area.resize(x.size());
        } catch (const std::bad_alloc&) {
            return Status::failed;
        }
        i_min = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            area[i] = std::max(2.0 * (y_mid_ - x[i].y()), area_floor_);
            if (area[i] < area[i_min]) i_min = i;  // strict: the first index wins ties
        }
        return Status::ok;
    }

    double y_mid() const { return y_mid_; }
    double area_floor() const { return area_floor_; }
    std::size_t nodes() const { return n_nodes_; }

private:
    ChannelParameters par_;
    double y_mid_ = NAN, area_floor_ = NAN;
    std::size_t n_nodes_ = 0;
};

}  // namespace vfsim::laws
