// Contact measures, physics-spec §7.7 over W_A (written out in collision.hpp):
//   F = Σ L(p_a+p_b)/2 (N/m), A_c = Σ_{max(p_a,p_b)>0} L (m), P = F/A_c if F > 0 (Pa);
//   cq = #{P > 0}/#W_A; p̂_c = [trapz(P)/(t_last − t_first)]/cq; max of the cell pressure;
//   Ã_c = mean(A_c)/cq; field: mean_{W_A} p_c(cell) / cq_all, cq_all over all samples.
#include "collision.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <string>

#include <vfsim/error.hpp>

namespace vfsim::post {

Collision::Collision(std::string contact) : contact_name_(std::move(contact)) {}

void Collision::setup(const RunSetup& s) { contact_ = s.contact(contact_name_); }

void Collision::observe(const StepView& s, double*) {
    if (contact_ < 0) throw Error("collision: observe() before setup()");
    const int nf = s.num_contact_facets(contact_);
    if (s.step() == 0) {
        if (nf == 0)
            throw Error("collision: the contact block '" + contact_name_ +
                        "' has no facets, "
                        "so there are no collisions to measure");
        num_cells_ = s.num_cells();
        facet_slot_.assign(static_cast<size_t>(nf), -1);
        slot_cell_.clear();
        slot_length_.clear();
        std::map<int, int> slot_of;
        for (int i = 0; i < nf; ++i) {
            const ContactFacet f = s.contact_facet(contact_, i);
            if (f.cell < 0 || f.cell >= num_cells_ || !(f.length > 0))
                throw Error("collision: contact facet " + std::to_string(i) + " has no valid cell or length");
            auto [it, added] = slot_of.emplace(f.cell, static_cast<int>(slot_cell_.size()));
            if (added) {
                slot_cell_.push_back(f.cell);
                slot_length_.push_back(0.0);
            }
            facet_slot_[i] = it->second;
            slot_length_[it->second] += f.length;
        }
        slot_force_.assign(slot_cell_.size(), 0.0);
        slot_sum_.assign(slot_cell_.size(), 0.0);
        samples_all_ = contact_all_ = samples_ = closed_ = 0;
        length_sum_ = max_pressure_ = 0;
        pressure_ = TrapezoidMean{};
    }
    if (nf != static_cast<int>(facet_slot_.size()))
        throw Error("collision: the number of contact facets changed during the run");

    double force = 0, length = 0;
    std::fill(slot_force_.begin(), slot_force_.end(), 0.0);
    for (int i = 0; i < nf; ++i) {
        const ContactFacet f = s.contact_facet(contact_, i);
        const double fi = f.length * 0.5 * (f.pressure_a + f.pressure_b);
        force += fi;
        if (std::max(f.pressure_a, f.pressure_b) > 0) length += f.length;
        slot_force_[facet_slot_[i]] += fi;
    }
    const double P = force > 0 && length > 0 ? force / length : 0.0;
    ++samples_all_;
    if (length > 0) ++contact_all_;
    if (!in_window(s)) return;

    ++samples_;
    if (P > 0) ++closed_;
    pressure_.add(s.time(), P);
    length_sum_ += length;
    for (size_t k = 0; k < slot_cell_.size(); ++k) {
        const double pc = slot_force_[k] / slot_length_[k];
        slot_sum_[k] += pc;
        max_pressure_ = std::max(max_pressure_, pc);
    }
}

void Collision::finish(Results& r) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    const double cq = samples_ > 0 ? static_cast<double>(closed_) / static_cast<double>(samples_) : nan;
    r.scalar("closed_quotient", cq);
    const bool contact = cq > 0;
    r.scalar("collision_pressure_mean_pa", contact ? pressure_.mean() / cq : nan);
    r.scalar("collision_pressure_max_pa", contact ? max_pressure_ : nan);
    r.scalar("contact_length_mean_m", contact ? length_sum_ / static_cast<double>(samples_) / cq : nan);

    std::vector<double> field(static_cast<size_t>(num_cells_), 0.0);
    const double cq_all = samples_all_ > 0 ? static_cast<double>(contact_all_) / static_cast<double>(samples_all_) : 0;
    if (cq_all > 0 && samples_ > 0)
        for (size_t k = 0; k < slot_cell_.size(); ++k)
            field[slot_cell_[k]] = slot_sum_[k] / static_cast<double>(samples_) / cq_all;
    r.cell_field("contact_pressure_mean_pa", field);
}

std::string Collision::save_state() const {
    StateWriter w("collision/1");
    w.pod(num_cells_);
    w.vec(facet_slot_);
    w.vec(slot_cell_);
    w.vec(slot_length_);
    w.vec(slot_sum_);
    w.pod(samples_all_), w.pod(contact_all_), w.pod(samples_), w.pod(closed_);
    w.pod(length_sum_), w.pod(max_pressure_);
    pressure_.save(w);
    return w.bytes();
}

void Collision::load_state(const std::string& state) {
    StateReader r(state, "collision/1", "collision");
    num_cells_ = r.pod<int>();
    facet_slot_ = r.vec<int>();
    slot_cell_ = r.vec<int>();
    slot_length_ = r.vec<double>();
    slot_sum_ = r.vec<double>();
    samples_all_ = r.pod<long>(), contact_all_ = r.pod<long>(), samples_ = r.pod<long>(), closed_ = r.pod<long>();
    length_sum_ = r.pod<double>(), max_pressure_ = r.pod<double>();
    pressure_.load(r);
    r.done();
    const size_t slots = slot_cell_.size();
    bool ok = slot_length_.size() == slots && slot_sum_.size() == slots;
    for (int s : facet_slot_) ok = ok && s >= 0 && static_cast<size_t>(s) < slots;
    for (int c : slot_cell_) ok = ok && c >= 0 && c < num_cells_;
    if (!ok) throw Error("collision: cannot restart: inconsistent contact-cell state in the checkpoint");
    slot_force_.assign(slots, 0.0);
}

}  // namespace vfsim::post
