#include "analysis/modal_outputs.hpp"

#include <algorithm>
#include <cstdio>

#include "io/atomic_file.hpp"
#include "io/vtu_writer.hpp"

namespace vfsim::analysis {

namespace fs = std::filesystem;

void remove_previous_modal_results(const fs::path& out_dir) {
    std::error_code ec;
    for (const char* f : {"modes.csv", "modes.pvd"}) fs::remove(out_dir / f, ec);
    const fs::path dir = out_dir / "modes";
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> old;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("mode_", 0) == 0 && e.path().extension() == ".vtu") old.push_back(e.path());
    }
    for (const fs::path& f : old) fs::remove(f, ec);
}

std::vector<double> component_shares(const System& sys, const ReducedSolid& s, const Eigen::VectorXd& shape) {
    const int dim = sys.dim();
    std::vector<double> share(dim, 0.0);
    const Eigen::VectorXd Mphi = s.M * shape;
    double total = 0;
    for (size_t i = 0; i < s.free_dofs.size(); ++i) {
        const double w = shape[static_cast<Eigen::Index>(i)] * Mphi[static_cast<Eigen::Index>(i)];
        share[sys.dofs().component_of(s.free_dofs[i])] += w;
        total += w;
    }
    for (double& x : share) x = total > 0 ? x / total : 0.0;
    return share;
}

void write_modes_csv(const fs::path& file, const System& sys, const ReducedSolid& s, const ModalResult& r) {
    std::string out = "mode,eigenvalue_rad2_s2,frequency_hz,share_x,share_y";
    if (sys.dim() == 3) out += ",share_z";
    out += '\n';
    char buf[64];
    for (int i = 0; i < r.eigenvalues.size(); ++i) {
        out += std::to_string(i + 1);
        for (double x : {r.eigenvalues[i], frequency_hz(r.eigenvalues[i])}) {
            std::snprintf(buf, sizeof buf, ",%.10e", x);
            out += buf;
        }
        for (double x : component_shares(sys, s, r.shapes.col(i))) {
            std::snprintf(buf, sizeof buf, ",%.6f", x);
            out += buf;
        }
        out += '\n';
    }
    write_file_atomic(file, out);
}

void write_mode_shapes(const fs::path& out_dir, const System& sys, const ReducedSolid& s, const ModalResult& r,
                       const Vector& u0) {
    fs::create_directories(out_dir / "modes");
    const Mesh& mesh = sys.mesh();
    const DofMap& dofs = sys.dofs();
    const int nn = static_cast<int>(mesh.nodes.size());
    std::vector<Vec3> shape(nn), disp(nn);
    for (int n = 0; n < nn; ++n) {
        disp[n] = Vec3::Zero();
        for (int i = 0; i < sys.dim(); ++i) disp[n][i] = u0[dofs.dof(n, i)];
    }
    std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    char name[32];
    for (int k = 0; k < r.eigenvalues.size(); ++k) {
        const Vector phi = expand(s, r.shapes.col(k), sys.num_dofs());
        double peak = 0;
        for (int n = 0; n < nn; ++n) {
            shape[n] = Vec3::Zero();
            for (int i = 0; i < sys.dim(); ++i) shape[n][i] = phi[dofs.dof(n, i)];
            peak = std::max(peak, shape[n].norm());
        }
        for (Vec3& x : shape) x /= peak > 0 ? peak : 1.0;
        FieldData f;
        f.point_vectors = {{"mode_shape", &shape}, {"static_displacement_m", &disp}};
        std::snprintf(name, sizeof name, "mode_%03d.vtu", k + 1);
        write_vtu(out_dir / "modes" / name, k + 1, mesh, f);
        pvd += "    <DataSet timestep=\"" + std::to_string(k + 1) + "\" file=\"modes/" + name + "\"/>\n";
    }
    pvd += "  </Collection>\n</VTKFile>\n";
    write_file_atomic(out_dir / "modes.pvd", pvd);
}

}  // namespace vfsim::analysis
