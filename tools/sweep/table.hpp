#pragma once
// The study table: one row per case, written as study.csv and study.json, and the reader of
// the flat summary.json files its rows are made of.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vfsim::sweep {

/// One value of the table. Numbers keep their text exactly as read (summary.json writes 17
/// significant digits, and re-printing would only risk changing them).
struct Cell {
    enum class Kind { null, boolean, number, string, raw };
    Kind kind = Kind::null;
    /// number: its literal; boolean: "true"/"false"; string: the decoded text; raw: a nested
    /// JSON array or object, verbatim (summary.json is flat, but a reader should not choke).
    std::string text;

    static Cell string(std::string s) { return {Kind::string, std::move(s)}; }
    static Cell number(std::string literal) { return {Kind::number, std::move(literal)}; }
    bool operator==(const Cell&) const = default;
};

/// Ordered key → value pairs (a summary.json, or a row of the table).
using Record = std::vector<std::pair<std::string, Cell>>;

/// Parse a JSON object of scalars such as summary.json. Throws vfsim::Error (with the byte
/// offset) on anything that is not one well-formed JSON object; repeated keys keep the last.
Record parse_flat_json(const std::string& text);

/// The value of `key` in `r`, or nullptr.
const Cell* find(const Record& r, const std::string& key);

/// Columns and rows; a row may lack a column (an empty CSV field, null in JSON).
struct Table {
    std::vector<std::string> columns;
    std::vector<Record> rows;
};

/// CSV (RFC 4180): a header row, then one row per record. Strings are always quoted (doubling
/// inner quotes); numbers and booleans are bare; null and missing values are empty fields.
std::string to_csv(const Table& t);

/// A JSON array with one object per row, one row per line, every column present (null when
/// missing), in column order.
std::string to_json(const Table& t);

}  // namespace vfsim::sweep
