// TimeseriesWriter: CSV rows formatted with std::to_chars into a reused buffer.
#include "io/timeseries.hpp"

#include <charconv>
#include <unordered_set>

#include <vfsim/error.hpp>

namespace vfsim {

namespace {

// "-1.0000000000e-308" is 18 characters; the rest is headroom plus the separator.
constexpr std::size_t chars_per_value = 32;

}  // namespace

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path,
                                   std::vector<std::string> columns)
    : columns_(std::move(columns)) {
    if (columns_.empty())
        throw Error("timeseries '" + path.string() + "' needs at least one column");
    std::unordered_set<std::string> seen;
    for (const auto& c : columns_) {
        if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos)
            throw Error("timeseries '" + path.string() + "': column name '" + c +
                        "' is not valid; names must be non-empty and contain no comma, "
                        "double quote or line break");
        if (!seen.insert(c).second)
            throw Error("timeseries '" + path.string() + "': column '" + c +
                        "' appears twice");
    }
    line_.resize(columns_.size() * chars_per_value);

    stream_ = std::make_unique<AtomicStream>(path);
    std::ostream& out = stream_->out();
    for (std::size_t i = 0; i < columns_.size(); ++i) {
        if (i > 0) out << ',';
        out << columns_[i];
    }
    out << '\n';
}

void TimeseriesWriter::append(std::span<const double> row) {
    if (row.size() != columns_.size())
        throw Error("timeseries '" + path().string() + "': a row has " +
                    std::to_string(row.size()) + " values but the file has " +
                    std::to_string(columns_.size()) + " columns");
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
    std::ostream& out = stream_->out();
    out.write(line_.data(), p - line_.data());
    if (!out)
        throw Error("cannot write timeseries '" + stream_->partial_path().string() +
                    "' (the stream failed; is the disk full?)");
    ++rows_;
}

void TimeseriesWriter::commit() { stream_->commit(); }

}  // namespace vfsim
