#pragma once
// The input deck: a TOML file in SI units, with command-line `--set` overrides applied and
// `${name}` references to `[params]` substituted, plus validation of one table against a
// plugin's ParamList and the resolved deck writer (design §6).
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include <toml++/toml.h>

#include <vfsim/params.hpp>

namespace vfsim {

/// A TOML input deck (SI units) with `--set` overrides applied and `${name}` references
/// substituted. Move-only: copying a toml++ tree drops its source positions, which every
/// error message needs.
class Deck {
public:
    Deck() = default;
    Deck(Deck&&) = default;
    Deck& operator=(Deck&&) = default;
    Deck(const Deck&) = delete;
    Deck& operator=(const Deck&) = delete;

    /// Parse `file`, then apply each override "dotted.key=value" in order, then substitute
    /// `${name}` references (see parse()). Throws vfsim::Error ("cannot read deck 'X': ...",
    /// TOML syntax errors with file:line:col, malformed overrides, undefined references).
    static Deck load(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

    /// Same from text (for tests); `source_name` is used in messages as the file name.
    ///
    /// Override values are parsed as TOML values (number, bool, "quoted string", [array],
    /// {inline table}), else taken as a bare string. The dotted path may index arrays with
    /// 0-based numbers (`region.1.material.E` is the second [[region]]) and creates missing
    /// tables. A string value anywhere that is exactly "${name}" becomes a copy of
    /// `[params] name` (keeping its type); "${name}" inside a longer string is replaced by
    /// its text. Params may refer to other params; cycles are errors.
    static Deck parse(const std::string& text, const std::string& source_name,
                      const std::vector<std::string>& overrides = {});

    toml::table& root() { return root_; }
    const toml::table& root() const { return root_; }
    const std::filesystem::path& file() const { return file_; }
    /// Directory of the deck ("." for a bare file name): relative paths in the deck are
    /// relative to it.
    std::filesystem::path dir() const;
    /// The overrides as given ("flow.p_sub=400"), in order.
    const std::vector<std::string>& overrides() const { return overrides_; }

    /// "file:line:col" of a node (of its value); "--set flow.p_sub=400" for a value that came
    /// from an override; "file:line:col (${v} from ...)" for a substituted reference; the file
    /// name alone for a node created later (e.g. a filled-in default).
    std::string where(const toml::node& n) const;

    /// Validate table `t` against `spec`. Every key of `t` must be declared in `spec` or be
    /// one of `extra_keys` (e.g. "type", "cells"), types must match (an integer is accepted for
    /// a real, an array of numbers for a real list), reals must be finite and inside the
    /// declared range, strings one of the declared choices, required keys present. Errors name
    /// file:line:col, `context` (e.g. "[[region]] #2 material (linear_elastic)") and what would be
    /// valid. Defaults are filled into the returned values and written back into `t`, so the
    /// resolved deck shows every value.
    ParamValues validate(toml::table& t, const ParamList& spec, const std::string& context,
                         const std::vector<std::string>& extra_keys = {}) const;

    /// The resolved deck as TOML text: every `${...}` substituted and, after validate(), every
    /// default filled in. With `provenance` it starts with comment lines naming the source file
    /// and the overrides (what write_resolved() writes); without, it is the content alone, which
    /// is the same however the deck was reached (a restart compares this text's hash).
    std::string resolved_text(bool provenance = true) const;

    /// Write the resolved deck as TOML to `path`, via a temporary file in the same folder and a
    /// rename, so a file under the final name is always complete.
    void write_resolved(const std::filesystem::path& path) const;

private:
    void apply_override(const std::string& text);
    void substitute();
    void absolute_plugin_files();      ///< plugin keys `*_file`: relative to dir(), made absolute
    void forget(const toml::node& n);  ///< drop origin records of a node about to be replaced

    toml::table root_;
    std::filesystem::path file_;
    std::vector<std::string> overrides_;
    /// Where nodes without a toml++ source came from (override-created tables, substituted
    /// references). Node addresses are stable: a table owns its children through pointers.
    std::unordered_map<const toml::node*, std::string> origin_;
};

}  // namespace vfsim
