#include "run/outputs.hpp"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <sstream>

#include <vfsim/error.hpp>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/printable.hpp"
#include "run/model_checks.hpp"

namespace vfsim {

namespace fs = std::filesystem;

RunLog::RunLog(const fs::path& file, bool append) : file_(file) {
    errno = 0;
    out_.open(file, append ? std::ios::app : std::ios::trunc);
    if (!out_) throw OutputError("cannot write '" + file.string() + "': " + std::strerror(errno));
}

void RunLog::write(const std::string& s) {
    errno = 0;
    out_ << printable(s, true) << "\n";
    out_.flush();
    if (!out_)
        throw OutputError("cannot write '" + file_.string() +
                          "': " + (errno ? std::strerror(errno) : "the stream failed") + " (is the disk full?)");
}

void RunLog::line(const std::string& s) {
    write(s);  // first: nothing is shown as logged that is not in the log
    std::cerr << printable(s, true) << "\n";
}

void RunLog::note(const std::string& s) { write(s); }

void remove_previous_results(const fs::path& out_dir) {
    std::error_code ec;
    for (const char* f :
         {"summary.json", "timing.json", "timeseries.csv", "timeseries.csv.partial", "static_surface.csv",
          "averages.vtu", "fields.pvd", "checkpoint.bin", "checkpoint.bin.partial", "sound.wav"})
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

FieldWriter::FieldWriter(const fs::path& out_dir, const Mesh& mesh, const DofMap& dofs,
                         const std::vector<VtuSeries::Entry>* prior)
    : mesh_(mesh),
      dofs_(dofs),
      series_(prior ? VtuSeries(out_dir, *prior) : VtuSeries(out_dir)),
      disp_(mesh.nodes.size()),
      vel_(mesh.nodes.size()) {}

void FieldWriter::write(int step, double t, const Vector& u, const Vector* v) {
    for (int n = 0; n < static_cast<int>(mesh_.nodes.size()); ++n) {
        disp_[n] = dofs_.node_vector(u, n);
        vel_[n] = v ? dofs_.node_vector(*v, n) : Vec3::Zero();
    }
    FieldData fd;
    fd.point_vectors = {{"displacement_m", &disp_}, {"velocity_m_s", &vel_}};
    fd.cell_scalars = cell_fields_;
    series_.write(step, t, mesh_, fd);
}

LevelRecorder::LevelRecorder(Model& m, SystemStepView& view) : m_(m), view_(view) {
    for (const auto& [name, by] : timeseries_columns(m)) columns_.push_back(name);
    for (const auto& p : m.post) post_columns_.push_back(p->columns().size());
    row_.assign(columns_.size(), 0.0);
}

void LevelRecorder::open(const fs::path& file, const std::string* prefix, std::size_t rows) {
    if (prefix)
        series_.emplace(file, columns_, *prefix, rows);
    else
        series_.emplace(file, columns_);
}

void LevelRecorder::record(const DynamicState& s, int iterations) {
    m_.contacts.measure(*m_.system, s.u, m_.signals);
    size_t k = 0;
    row_[k++] = s.t;
    row_[k++] = iterations;
    for (double x : m_.signals.values()) row_[k++] = x;
    const DofMap& dofs = m_.system->dofs();
    for (const Probe& p : m_.probes)
        for (int i = 0; i < dofs.dim(); ++i) row_[k++] = s.u[dofs.dof(p.node, i)];
    view_.set_level(s.step, s.t, s.u, s.v);
    double* pp = row_.data() + k;
    for (size_t i = 0; i < m_.post.size(); ++i) {
        m_.post[i]->observe(view_, pp);
        pp += post_columns_[i];
    }
    series_->append(row_.data());
}

void LevelRecorder::observe_static(const Vector& u) {
    const Vector zero = Vector::Zero(u.size());
    m_.contacts.measure(*m_.system, u, m_.signals);
    view_.set_level(0, 0.0, u, zero);
    std::vector<double> scratch;
    for (auto& p : m_.post) {
        scratch.assign(p->columns().size(), 0.0);
        p->observe(view_, scratch.data());
    }
}

void RunResults::claim(const std::string& name, const char* what) {
    auto [it, fresh] = written_.emplace(std::string(what) + " " + name, who_);
    if (!fresh && it->second != who_)
        throw Error(who_ + " writes the " + what + " '" + name + "', which " + it->second +
                    " wrote already; give one of the blocks other parameters or remove it");
}

std::string finish_postprocessors(Model& m, Summary& summary, const fs::path& out_dir) {
    RunResults results(summary, out_dir);
    for (size_t i = 0; i < m.post.size(); ++i) {
        results.writer(m.post_context[i]);
        try {
            m.post[i]->finish(results);
        } catch (const OutputError&) {
            throw;
        } catch (const std::exception& e) {  // a clash of names, or the plugin's own error
            const std::string what = e.what();
            return what.rfind(m.post_context[i], 0) == 0 ? what : m.post_context[i] + ": " + what;
        }
    }
    if (results.fields().empty()) return {};
    FieldData fd;
    for (const auto& [name, values] : results.fields()) fd.cell_scalars.emplace_back(name, &values);
    write_vtu(out_dir / "averages.vtu", m.settings.t_end, m.system->mesh(), fd);
    return {};
}

void write_static_surface(const fs::path& out_dir, const Model& m, const Vector& u) {
    for (const CouplingBlock& b : m.couplings.blocks()) {
        if (b.pressure_term < 0) continue;
        const Mesh& msh = m.system->mesh();
        std::ostringstream sc;
        sc.precision(12);
        sc << "index,X_m,Y_m,x_static_m,y_static_m\n";
        for (size_t i = 0; i < b.surface.nodes.size(); ++i) {
            const int nd = b.surface.nodes[i];
            const Vec3 x = msh.nodes[nd] + m.system->dofs().node_vector(u, nd);
            sc << i << ',' << msh.nodes[nd].x() << ',' << msh.nodes[nd].y() << ',' << x.x() << ',' << x.y() << '\n';
        }
        write_file_atomic(out_dir / "static_surface.csv", sc.str());
        return;
    }
}

}  // namespace vfsim
