#pragma once
/// @file timeseries.hpp
/// The run's `timeseries.csv`: one header row, then one row per recorded step.
///
/// Convention (design §7): column names carry their SI unit, e.g. `time_s`, `gap_m`,
/// `flow_m2_per_s`, `pressure_pa`. Values are written in scientific notation with 11
/// significant digits (like printf "%.10e"); NaN and infinities appear as `nan`, `-nan`,
/// `inf`, `-inf`, which numpy and pandas read back.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/hash.hpp"

namespace vfsim {

/// Streams CSV rows through an AtomicStream: the file is `path.partial` until commit(), and
/// stays so if the run dies first.
class TimeseriesWriter {
public:
    /// Opens `path.partial` and writes the header row. Column names must be non-empty, unique,
    /// and free of ',', '"' and line breaks; throws vfsim::Error otherwise or if the file
    /// cannot be opened.
    TimeseriesWriter(const std::filesystem::path& path, std::vector<std::string> columns);

    /// Continues a file: opens `path.partial` and writes `prefix`, the first bytes of an
    /// earlier file with the same columns (its header and `rows` whole rows), instead of the
    /// header; later rows follow it. Throws vfsim::Error if the prefix does not start with the
    /// header of `columns` or does not end with a line break.
    TimeseriesWriter(const std::filesystem::path& path, std::vector<std::string> columns, const std::string& prefix,
                     std::size_t rows);

    /// Appends one row of exactly columns().size() values. No allocation; throws vfsim::Error
    /// if the stream has failed (e.g. disk full).
    void append(const double* row);
    /// As above, checking that the row has one value per column.
    void append(std::span<const double> row);
    /// Makes every row so far durable in `path.partial` (AtomicStream::sync()).
    void sync();
    /// Publishes the file under its final name; see AtomicStream::commit().
    void commit();

    /// Bytes written so far, header included (the size the file has after sync()).
    std::uint64_t bytes() const { return bytes_; }
    /// FNV-1a 64 of those bytes: a restart recognises the file it continues by it.
    std::uint64_t digest() const { return hash_.digest(); }

    const std::vector<std::string>& columns() const { return columns_; }
    std::size_t rows() const { return rows_; }
    const std::filesystem::path& path() const { return stream_->path(); }

private:
    std::vector<std::string> columns_;
    std::unique_ptr<AtomicStream> stream_;  // by pointer so that the writer can move
    std::vector<char> line_;                // one formatted row, reused
    std::size_t rows_ = 0;
    std::uint64_t bytes_ = 0;
    Fnv1a64 hash_;
    void put(const char* data, std::size_t n);  // write, count, hash
};

}  // namespace vfsim
