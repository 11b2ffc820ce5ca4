#pragma once
/// @file vtu_reader.hpp
/// Reads one cell array back from a .vtu file that vfsim wrote (io/vtu_writer.hpp: ASCII VTK
/// XML UnstructuredGrid), e.g. a per-cell average of an earlier run's `averages.vtu`.
#include <filesystem>
#include <string>
#include <vector>

namespace vfsim {

/// The values of the cell array `name` (one per cell, in the mesh's cell order) of `file`.
/// Throws vfsim::Error naming the file when it cannot be read, is not an ASCII UnstructuredGrid
/// of one piece, has no cell array of that name (the message lists the ones it has), or the
/// array does not hold one number (or nan) per cell.
std::vector<double> read_vtu_cell_array(const std::filesystem::path& file, const std::string& name);

}  // namespace vfsim
