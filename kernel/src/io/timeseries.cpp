// TimeseriesWriter: CSV rows formatted with std::to_chars into a reused buffer.
#include "io/timeseries.hpp"

#include <charconv>
#include <string>
#include <unordered_set>

#include <cerrno>
#include <cstring>

#include <vfsim/error.hpp>

#include "io/io_error.hpp"

namespace vfsim {

namespace {

// "-1.0000000000e-308" is 18 characters; the rest is headroom plus the separator.
constexpr std::size_t chars_per_value = 32;

void check_columns(const std::filesystem::path& path, const std::vector<std::string>& columns) {
    if (columns.empty()) throw Error("timeseries '" + path.string() + "' needs at least one column");
    std::unordered_set<std::string> seen;
    for (const auto& c : columns) {
        if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos)
            throw Error("timeseries '" + path.string() + "': column name '" + c +
                        "' is not valid; names must be non-empty and contain no comma, "
                        "double quote or line break");
        if (!seen.insert(c).second) throw Error("timeseries '" + path.string() + "': column '" + c + "' appears twice");
    }
}

std::string header_line(const std::vector<std::string>& columns) {
    std::string h;
    for (std::size_t i = 0; i < columns.size(); ++i) h += (i > 0 ? "," : "") + columns[i];
    return h + '\n';
}

}  // namespace

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : columns_(std::move(columns)) {
    check_columns(path, columns_);
    line_.resize(columns_.size() * chars_per_value);
    stream_ = std::make_unique<AtomicStream>(path);
    const std::string h = header_line(columns_);
    put(h.data(), h.size());
}

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path, std::vector<std::string> columns,
                                   const std::string& prefix, std::size_t rows)
    : columns_(std::move(columns)), rows_(rows) {
    check_columns(path, columns_);
    const std::string h = header_line(columns_);
    if (prefix.compare(0, h.size(), h) != 0 || prefix.back() != '\n')
        throw Error("timeseries '" + path.string() + "': the file to continue does not start with the header " +
                    h.substr(0, h.size() - 1) + " or does not end with a whole row");
    line_.resize(columns_.size() * chars_per_value);
    stream_ = std::make_unique<AtomicStream>(path);
    put(prefix.data(), prefix.size());
}

void TimeseriesWriter::put(const char* data, std::size_t n) {
    std::ostream& out = stream_->out();
    errno = 0;
    out.write(data, static_cast<std::streamsize>(n));
    if (!out)
        throw OutputError("cannot write timeseries '" + stream_->partial_path().string() +
                          "': " + (errno ? std::strerror(errno) : "the stream failed") + " (is the disk full?)");
    bytes_ += n;
    hash_.bytes(data, n);
}

void TimeseriesWriter::append(std::span<const double> row) {
    if (row.size() != columns_.size())
        throw Error("timeseries '" + path().string() + "': a row has " + std::to_string(row.size()) +
                    " values but the file has " + std::to_string(columns_.size()) + " columns");
    append(row.data());
}

void TimeseriesWriter::append(const double* row) {
    char* p = line_.data();
    char* const end = p + line_.size();
    const std::size_t n = columns_.size();
    for (std::size_t i = 0; i < n; ++i) {
        // Cannot fail: each value has chars_per_value bytes of room.
        p = std::to_chars(p, end, row[i], std::chars_format::scientific, 10).ptr;
        *p++ = i + 1 < n ? ',' : '\n';
    }
    put(line_.data(), static_cast<std::size_t>(p - line_.data()));
    ++rows_;
}

void TimeseriesWriter::sync() { stream_->sync(); }

void TimeseriesWriter::commit() { stream_->commit(); }

}  // namespace vfsim
