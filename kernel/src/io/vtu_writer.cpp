// VtuSeries: ASCII VTK XML UnstructuredGrid files and their .pvd collection.
#include "io/vtu_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <string_view>
#include <system_error>

#include <vfsim/error.hpp>

#include "io/atomic_file.hpp"

namespace vfsim {

namespace {

namespace fs = std::filesystem;

constexpr int vtk_triangle = 5;
constexpr int vtk_tetra = 10;

void append_sci(std::string& out, double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, 9);
    out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

// Times in the .pvd round-trip exactly so that ParaView's time steps match the run's.
void append_exact(std::string& out, double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

void append_xml_attr(std::string& out, std::string_view s) {
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
}

void open_array(std::string& out, const char* type, std::string_view name, int components) {
    out += "        <DataArray type=\"";
    out += type;
    out += '"';
    if (!name.empty()) {
        out += " Name=\"";
        append_xml_attr(out, name);
        out += '"';
    }
    if (components > 1) out += " NumberOfComponents=\"" + std::to_string(components) + '"';
    out += " format=\"ascii\">\n";
}

void close_array(std::string& out) { out += "        </DataArray>\n"; }

// One point per line. `planar`: z is written as a plain 0, as in 2D files before 3D meshes.
void vec3_array(std::string& out, std::string_view name, const std::vector<Vec3>& v, bool planar) {
    open_array(out, "Float64", name, 3);
    for (const Vec3& x : v) {
        out += "          ";
        append_sci(out, x.x());
        out += ' ';
        append_sci(out, x.y());
        if (planar) {
            out += " 0\n";
        } else {
            out += ' ';
            append_sci(out, x.z());
            out += '\n';
        }
    }
    close_array(out);
}

// Six values per line keeps lines readable without one line per value.
void scalar_array(std::string& out, std::string_view name, const std::vector<double>& v) {
    open_array(out, "Float64", name, 1);
    for (std::size_t i = 0; i < v.size(); ++i) {
        out += i % 6 == 0 ? "          " : " ";
        append_sci(out, v[i]);
        if (i % 6 == 5 || i + 1 == v.size()) out += '\n';
    }
    close_array(out);
}

template <class F>
void int_array(std::string& out, const char* type, std::string_view name, std::size_t n, F value) {
    open_array(out, type, name, 1);
    for (std::size_t i = 0; i < n; ++i) {
        out += i % 12 == 0 ? "          " : " ";
        out += std::to_string(value(i));
        if (i % 12 == 11 || i + 1 == n) out += '\n';
    }
    close_array(out);
}

std::string step_file_name(int step) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "step_%06d.vtu", step);
    return buf;
}

template <class T>
void check_arrays(const std::vector<std::pair<std::string, const std::vector<T>*>>& arrays, std::size_t expected,
                  const char* what, std::set<std::string>& names, const fs::path& file) {
    for (const auto& [name, data] : arrays) {
        std::string where = "field output '" + file.string() + "': " + what + " '" + name + "'";
        if (name.empty()) throw Error("field output '" + file.string() + "': a " + what + " has an empty name");
        if (data == nullptr) throw Error(where + " has no data (null pointer)");
        if (data->size() != expected)
            throw Error(where + " has " + std::to_string(data->size()) + " values but needs " +
                        std::to_string(expected));
        if (!names.insert(name).second) throw Error(where + " is given twice");
    }
}

std::string vtu_document(const Mesh& mesh, const FieldData& f, double time) {
    const std::size_t np = mesh.nodes.size();
    const std::size_t nc = mesh.cells.size();
    const bool planar = mesh.dim == 2;
    const int per_cell = mesh.nodes_per_cell();

    std::string out;
    // Rough size: ~16 chars per value; avoids most regrowth on big meshes.
    out.reserve(1024 + 16 * (3 * np * (1 + f.point_vectors.size()) + np * f.point_scalars.size() +
                             nc * (5 + f.cell_scalars.size())));
    out += "<?xml version=\"1.0\"?>\n";
    out += "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    out += "  <UnstructuredGrid>\n";
    out += "    <FieldData>\n";
    out +=
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">\n        ";
    append_exact(out, time);
    out += "\n      </DataArray>\n";
    out += "    </FieldData>\n";
    out += "    <Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfCells=\"" + std::to_string(nc) + "\">\n";

    out += "      <PointData>\n";
    for (const auto& [name, data] : f.point_vectors) vec3_array(out, name, *data, planar);
    for (const auto& [name, data] : f.point_scalars) scalar_array(out, name, *data);
    out += "      </PointData>\n";

    out += "      <CellData>\n";
    int_array(out, "Int32", "region", nc, [&](std::size_t i) { return mesh.cell_tag[i]; });
    for (const auto& [name, data] : f.cell_scalars) scalar_array(out, name, *data);
    out += "      </CellData>\n";

    out += "      <Points>\n";
    vec3_array(out, "", mesh.nodes, planar);
    out += "      </Points>\n";

    out += "      <Cells>\n";
    open_array(out, "Int64", "connectivity", 1);
    for (const auto& t : mesh.cells) {
        out += "          " + std::to_string(t[0]);
        for (int k = 1; k < per_cell; ++k) out += ' ' + std::to_string(t[k]);
        out += '\n';
    }
    close_array(out);
    int_array(out, "Int64", "offsets", nc, [&](std::size_t i) { return per_cell * (i + 1); });
    const int type = planar ? vtk_triangle : vtk_tetra;
    int_array(out, "UInt8", "types", nc, [&](std::size_t) { return type; });
    out += "      </Cells>\n";

    out += "    </Piece>\n";
    out += "  </UnstructuredGrid>\n";
    out += "</VTKFile>\n";
    return out;
}

}  // namespace

VtuSeries::VtuSeries(const std::filesystem::path& out_dir) : VtuSeries(out_dir, {}) {}

VtuSeries::VtuSeries(const std::filesystem::path& out_dir, std::vector<Entry> prior)
    : out_dir_(out_dir), pvd_(out_dir / "fields.pvd"), entries_(std::move(prior)) {
    std::error_code ec;
    fs::create_directories(out_dir_ / "fields", ec);
    if (ec)
        throw Error("cannot create field output directory '" + (out_dir_ / "fields").string() + "': " + ec.message());
    // A valid collection from the start (empty, or the restarted run's earlier steps): never a
    // stale one from an earlier run.
    write_pvd();
}

void VtuSeries::write(int step, double time, const Mesh& mesh, const FieldData& f) {
    if (finished_)
        throw Error("field output '" + pvd_.string() + "' was finished; step " + std::to_string(step) +
                    " came too late");
    if (step < 0)
        throw Error("field output '" + pvd_.string() + "': step numbers must be >= 0, got " + std::to_string(step));
    const std::string name = step_file_name(step);
    const fs::path file = out_dir_ / "fields" / name;
    if (!std::isfinite(time)) throw Error("field output '" + file.string() + "': the time is not finite");
    if (mesh.cell_tag.size() != mesh.cells.size())
        throw Error("field output '" + file.string() + "': the mesh has " + std::to_string(mesh.cells.size()) +
                    " cells but " + std::to_string(mesh.cell_tag.size()) + " cell tags");
    write_vtu(file, time, mesh, f);

    std::string rel = "fields/" + name;
    bool replaced = false;
    for (auto& e : entries_)
        if (e.step == step) {
            e.time = time;
            replaced = true;
        }
    if (!replaced) entries_.push_back({step, time, std::move(rel)});
    write_pvd();
}

void write_vtu(const fs::path& file, double time, const Mesh& mesh, const FieldData& f) {
    std::set<std::string> point_names, cell_names{"region"};
    check_arrays(f.point_vectors, mesh.nodes.size(), "point vector", point_names, file);
    check_arrays(f.point_scalars, mesh.nodes.size(), "point scalar", point_names, file);
    check_arrays(f.cell_scalars, mesh.cells.size(), "cell scalar", cell_names, file);
    write_file_atomic(file, vtu_document(mesh, f, time));
}

void VtuSeries::finish() {
    write_pvd();
    finished_ = true;
}

void VtuSeries::write_pvd() const {
    std::string out;
    out += "<?xml version=\"1.0\"?>\n";
    out += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    out += "  <Collection>\n";
    for (const auto& e : entries_) {
        out += "    <DataSet timestep=\"";
        append_exact(out, e.time);
        out += "\" group=\"\" part=\"0\" file=\"";
        append_xml_attr(out, e.file);
        out += "\"/>\n";
    }
    out += "  </Collection>\n";
    out += "</VTKFile>\n";
    write_file_atomic(pvd_, out);
}

}  // namespace vfsim
