#pragma once
// "Did you mean" suggestions for misspelt keys, plugin names and ${…} references.
#include <string>
#include <vector>

namespace vfsim {

/// Up to `max` candidates closest to `word` by Damerau–Levenshtein distance (optimal string
/// alignment, case-insensitive), best first; ties keep the order of `candidates`. Only
/// candidates within max(2, len(word)/3) edits count, and never one that would need every
/// character replaced (so "x" does not suggest "nu"). A candidate that `word` starts (or that
/// starts `word`) is also offered when both have at least 3 characters.
std::vector<std::string> closest_names(const std::string& word, const std::vector<std::string>& candidates,
                                       int max = 3);

/// "; did you mean 'a'?" or "; did you mean 'a' or 'b'?" (the nearest of closest_names) — empty
/// when there is no suggestion.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

/// The items joined with ", " (for "valid keys: E, nu, rho").
std::string join_names(const std::vector<std::string>& names, const std::string& sep = ", ");

}  // namespace vfsim
