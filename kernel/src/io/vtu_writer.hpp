#pragma once
/// @file vtu_writer.hpp
/// ParaView output: one ASCII VTK XML UnstructuredGrid (.vtu) per written step under
/// `DIR/fields/`, and the collection `DIR/fields.pvd` that lists them with their times.
///
/// Every .vtu is published with write_file_atomic, and the .pvd is rewritten (atomically)
/// after each one, so a killed run leaves a valid collection naming exactly the finished steps.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <vfsim/types.hpp>

#include "mesh/mesh.hpp"

namespace vfsim {

/// Arrays to attach to one step, by name (names should carry units, e.g. "displacement_m").
/// The pointed-to vectors are only read during VtuSeries::write(). Point arrays need one
/// entry per mesh node, cell arrays one per cell. Vectors always have 3 components (z = 0 in
/// 2D) so that ParaView's Warp By Vector and glyphs work directly.
struct FieldData {
    std::vector<std::pair<std::string, const std::vector<Vec3>*>> point_vectors;
    std::vector<std::pair<std::string, const std::vector<double>*>> point_scalars;
    std::vector<std::pair<std::string, const std::vector<double>*>> cell_scalars;
};

/// A time series of .vtu files plus their .pvd collection.
///
/// Each .vtu holds the reference mesh (points always 3D, z = 0 in 2D; triangles as VTK type 5
/// or tetrahedra as VTK type 10), an Int32 cell array "region" with each cell's physical tag, the FieldData arrays, and
/// the time as a field-data "TimeValue". Values are ASCII with 10 significant digits ("%.9e"). Files from an earlier
/// run in the same directory are not removed, only overwritten. One VTU file (ASCII VTK XML UnstructuredGrid) written
/// atomically; `time` goes into its TimeValue field (s). Arrays are checked for length and unique names.
void write_vtu(const std::filesystem::path& file, double time, const Mesh& mesh, const FieldData& f);

class VtuSeries {
public:
    /// One written step: its number, time (s) and file relative to the .pvd (with '/').
    struct Entry {
        int step;
        double time;
        std::string file;
    };

    /// Creates `out_dir/fields/` if needed and writes an empty `out_dir/fields.pvd`; throws
    /// vfsim::Error when either fails.
    explicit VtuSeries(const std::filesystem::path& out_dir);
    /// Continues a series (a restarted run): the .pvd starts with `prior`, the entries of the
    /// earlier process, whose files are expected to be in `out_dir/fields/` already.
    VtuSeries(const std::filesystem::path& out_dir, std::vector<Entry> prior);

    /// Writes `fields/step_<step, 6+ digits>.vtu`, then rewrites the .pvd. Writing a step
    /// number again replaces that file and its entry. Throws vfsim::Error on a negative step, a
    /// non-finite time, an array of the wrong length, a null or duplicate array, or I/O failure.
    void write(int step, double time, const Mesh& mesh, const FieldData& f);
    /// Rewrites the .pvd one last time; later write() calls throw.
    void finish();

    const std::filesystem::path& pvd_path() const { return pvd_; }
    std::size_t steps_written() const { return entries_.size(); }
    const std::vector<Entry>& entries() const { return entries_; }

private:
    void write_pvd() const;

    std::filesystem::path out_dir_;
    std::filesystem::path pvd_;
    std::vector<Entry> entries_;
    bool finished_ = false;
};

}  // namespace vfsim
