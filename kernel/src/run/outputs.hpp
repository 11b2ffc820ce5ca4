#pragma once
// What a run writes besides the summary's keys: run.log, timeseries.csv (one row per stored
// level: t_s, newton_iterations, the published signals, the probes, the postprocessors'
// columns), the ParaView fields, static_surface.csv, and the postprocessors' end results.
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "drivers/newmark.hpp"
#include "io/summary.hpp"
#include "io/timeseries.hpp"
#include "io/vtu_writer.hpp"
#include "run/model.hpp"
#include "run/step_view.hpp"

namespace vfsim {

/// run.log: the run's log. Every line is written and flushed at once, and checked: a log
/// that cannot be written is an OutputError (exit status 6), never a silent loss.
class RunLog {
public:
    /// `append`: a restarted run continues the log of the run it continues.
    RunLog(const std::filesystem::path& file, bool append);
    /// A message for the user: into run.log, then echoed on stderr (control bytes escaped).
    void line(const std::string& s);
    /// A line for run.log only (the run's record: settings, sizes, per-step counts).
    void note(const std::string& s);

private:
    void write(const std::string& s);
    std::filesystem::path file_;
    std::ofstream out_;
};

/// Postprocessor and coupling results into the summary and the averaged-fields file.
class RunResults final : public Results {
public:
    explicit RunResults(Summary& s, std::filesystem::path folder = {}) : summary_(s), folder_(std::move(folder)) {}
    /// The block whose results follow ("[[postprocess]] #2 (<type>)"): a key or field that
    /// another block wrote already is an error naming both, never a silent overwrite.
    void writer(const std::string& who) { who_ = who; }
    void scalar(const std::string& key, double value) override {
        claim(key, "summary key");
        summary_.set(key, value);
    }
    void cell_field(const std::string& name, const std::vector<double>& values) override {
        claim(name, "field");
        fields_.emplace_back(name, values);
    }
    const std::vector<std::pair<std::string, std::vector<double>>>& fields() const { return fields_; }
    std::string output_folder() const override { return folder_.string(); }

private:
    void claim(const std::string& name, const char* what);
    Summary& summary_;
    std::filesystem::path folder_;
    std::string who_;
    std::map<std::string, std::string> written_;  ///< name → the block that wrote it
    std::vector<std::pair<std::string, std::vector<double>>> fields_;
};

/// A new run into a folder that holds an earlier one's results removes them first,
/// summary.json (the sign of a finished run) before anything else; only the files a run
/// writes are touched.
void remove_previous_results(const std::filesystem::path& out_dir);

/// The displacement and velocity fields of a level into fields/ (ParaView series).
class FieldWriter {
public:
    /// `prior`: the entries of the run a restart continues (null for a new run).
    FieldWriter(const std::filesystem::path& out_dir, const Mesh& mesh, const DofMap& dofs,
                const std::vector<VtuSeries::Entry>* prior);
    void write(int step, double t, const Vector& u, const Vector* v);
    /// A constant cell array (one value per cell, e.g. a per-cell material parameter) written
    /// into every step's file; `values` must outlive the writer.
    void add_cell_field(const std::string& name, const std::vector<double>* values) {
        cell_fields_.emplace_back(name, values);
    }
    void finish() { series_.finish(); }
    std::vector<VtuSeries::Entry> entries() const { return series_.entries(); }

private:
    const Mesh& mesh_;
    const DofMap& dofs_;
    VtuSeries series_;
    std::vector<Vec3> disp_, vel_;
    std::vector<std::pair<std::string, const std::vector<double>*>> cell_fields_;
};

/// The rows of timeseries.csv: one per stored level, through the step view.
class LevelRecorder {
public:
    LevelRecorder(Model& m, SystemStepView& view);
    const std::vector<std::string>& columns() const { return columns_; }
    /// Open timeseries.csv, new or continuing `prefix` (its header and `rows` rows).
    void open(const std::filesystem::path& file, const std::string* prefix, std::size_t rows);
    /// Measure the contacts, point the view at the level, let the postprocessors observe it
    /// and append the row. The couplings' signals of the level must be on the bus already.
    void record(const DynamicState& s, int iterations);
    /// The static state of a run without time steps: the postprocessors observe it only.
    void observe_static(const Vector& u);
    TimeseriesWriter& series() { return *series_; }

private:
    Model& m_;
    SystemStepView& view_;
    std::vector<std::string> columns_;
    std::vector<size_t> post_columns_;
    std::vector<double> row_;
    std::optional<TimeseriesWriter> series_;
};

/// The postprocessors' end results: scalars into the summary, cell fields into averages.vtu.
/// Returns why a postprocessor failed (two writing one key, or its own error), naming it; empty
/// on success. The run then ends "failed" with its summary, series and fields kept.
std::string finish_postprocessors(Model& m, Summary& summary, const std::filesystem::path& out_dir);

/// static_surface.csv: the surface of the first surface-loading coupling, in its order,
/// before and after the static solve.
void write_static_surface(const std::filesystem::path& out_dir, const Model& m, const Vector& u);

}  // namespace vfsim
