#pragma once
// The fuzz harnesses as plain functions. The libFuzzer targets (clang, VFSIM_FUZZ=ON) call
// them on generated inputs; the corpus test (any compiler, label "fuzz-corpus") calls them on
// every file of tests/fuzz/corpus, so an input that once crashed a reader stays fixed in CI.
//
// Contract: the readers refuse bad input with vfsim::Error, which the harnesses swallow.
// Anything else that escapes (another exception, a broken invariant reported as
// std::logic_error, a sanitizer report) is a bug in the reader, not in the input.
#include <cstddef>
#include <cstdint>

namespace vfsim::fuzz {

/// parse_gmsh of the bytes with scale 1; a mesh it accepts is checked for consistency
/// (indices in range, positively oriented non-degenerate cells, groups resolvable).
void mesh_input(const std::uint8_t* data, std::size_t size);

/// Deck::parse of the bytes as text without overrides, with two fixed overrides, and with the
/// first line used as an override of the rest; every deck that parses is then walked:
/// the kernel sections are validated against their ParamLists, [flow], [contact] and the
/// region materials against a ParamList that has every parameter type; the resolved deck must
/// then read back (as TOML) to the same tree.
void deck_input(const std::uint8_t* data, std::size_t size);

}  // namespace vfsim::fuzz
