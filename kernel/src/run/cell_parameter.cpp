// A material parameter per cell from an earlier run (cell_parameter.hpp).
#include "run/cell_parameter.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include <toml++/toml.h>

#include <vfsim/error.hpp>

#include "io/text_input.hpp"
#include "io/vtu_reader.hpp"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

std::string num(double x) {
    std::ostringstream s;
    s.precision(12);
    s << x;
    return s.str();
}

}  // namespace

bool& allow_pending_earlier_runs() {
    static bool allow = false;
    return allow;
}

std::vector<double> distribute_by_field(const std::vector<double>& measure, const std::vector<double>& damage,
                                        double mean, double base) {
    if (measure.size() != damage.size()) throw Error("internal: distribute_by_field: sizes differ");
    double volume = 0, weighted = 0;
    for (std::size_t k = 0; k < measure.size(); ++k) {
        if (!std::isfinite(damage[k]) || damage[k] < 0)
            throw Error("the field is " + num(damage[k]) + " in cell " + std::to_string(k + 1) +
                        " of the region: a distribution needs a finite field ≥ 0 in every cell (a damage "
                        "measure of a run with time steps)");
        volume += measure[k];
        weighted += measure[k] * damage[k];
    }
    std::vector<double> x(measure.size(), base);
    if (mean == base) return x;
    if (!(weighted > 0))
        throw Error("the field is zero in every cell of the region: it cannot distribute a mean of " + num(mean));
    const double kappa = (mean - base) * volume / weighted;
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = base + kappa * damage[k];
    return x;
}

std::vector<double> read_earlier_run_field(const EarlierRun& run, const fs::path& mesh_file, long num_cells,
                                           const std::string& region_param, double expected) {
    const std::string dir = "the earlier run '" + run.folder.string() + "'";
    std::error_code ec;
    if (!fs::is_directory(run.folder, ec))
        throw Error(dir + " is not a folder: run it first (e.g. the same deck with the parameter at its base value)");
    std::string summary;
    try {
        summary = read_text_input(run.folder / "summary.json", "summary");
    } catch (const Error&) {
        throw Error(dir + " has no summary.json: it has not run (or not finished); run it first");
    }
    if (summary.find("\"status\": \"completed\"") == std::string::npos)
        throw Error(dir + " did not complete (its summary.json does not say \"status\": \"completed\")");
    toml::table deck;
    try {
        deck = toml::parse(read_text_input(run.folder / "deck.resolved.toml", "deck"),
                           (run.folder / "deck.resolved.toml").string());
    } catch (const std::exception& e) {
        throw Error(dir + ": cannot read its deck.resolved.toml: " + e.what());
    }
    const auto their_mesh = deck["mesh"]["file"].value<std::string>();
    const fs::path ours = fs::weakly_canonical(mesh_file, ec);
    if (!their_mesh || fs::weakly_canonical(fs::path(*their_mesh), ec) != ours)
        throw Error(dir + " ran on the mesh '" + their_mesh.value_or("?") + "', this deck on '" + ours.string() +
                    "': a cell field maps only onto the same mesh");
    if (!region_param.empty()) {
        // "region.0.material.v": the [[region]] array, its element, then the keys.
        std::stringstream ss(region_param);
        std::string part;
        std::vector<std::string> parts;
        while (std::getline(ss, part, '.')) parts.push_back(part);
        const toml::node* n = nullptr;
        if (parts.size() == 4)
            if (const toml::array* regions = deck[parts[0]].as_array())
                if (const std::size_t i = std::stoul(parts[1]); i < regions->size())
                    if (const toml::table* r = regions->get(i)->as_table())
                        if (const toml::table* m = r->get(parts[2]) ? r->get(parts[2])->as_table() : nullptr)
                            n = m->get(parts[3]);
        const auto value = n ? n->value<double>() : std::nullopt;
        if (!value || std::abs(*value - expected) > 1e-12 * std::max(1.0, std::abs(expected)))
            throw Error(dir + " has " + region_param + " = " + (value ? num(*value) : std::string("(none)")) +
                        ", not " + num(expected) +
                        ": the field must come from the run with the parameter at its base "
                        "value (the unswollen run), all else equal");
    }
    const fs::path vtu = run.folder / "averages.vtu";
    if (!fs::exists(vtu, ec))
        throw Error(dir +
                    " has no averages.vtu (no postprocessor wrote a cell field): add the [[postprocess]] that "
                    "writes '" +
                    run.field + "' to its deck and run it again");
    std::vector<double> values = read_vtu_cell_array(vtu, run.field);
    if (static_cast<long>(values.size()) != num_cells)
        throw Error(dir + ": its averages.vtu has " + std::to_string(values.size()) + " cells, this mesh " +
                    std::to_string(num_cells));
    return values;
}

std::vector<double> read_cell_values_file(const fs::path& file, long num_cells) {
    std::string text;
    try {
        text = read_text_input(file, "cell values");
    } catch (const Error& e) {
        throw Error("cell_parameter_file '" + file.string() + "': " + e.what());
    }
    std::vector<double> values;
    std::istringstream in(text);
    std::string line;
    for (long number = 1; std::getline(in, line); ++number) {
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        const auto last = line.find_last_not_of(" \t\r");
        const char* b = line.data() + first;
        const char* e = line.data() + last + 1;
        double x = 0;
        const auto r = std::from_chars(b, e, x);
        if (r.ec != std::errc() || r.ptr != e || !std::isfinite(x))
            throw Error(file.string() + ":" + std::to_string(number) + ": expected one finite number per line, got '" +
                        std::string(b, e) + "'");
        values.push_back(x);
    }
    if (static_cast<long>(values.size()) != num_cells)
        throw Error(file.string() + ": " + std::to_string(values.size()) + " values, but the mesh has " +
                    std::to_string(num_cells) + " cells (one value per cell, in the mesh's order)");
    return values;
}

}  // namespace vfsim
