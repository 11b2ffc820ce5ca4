#pragma once
/// @file text_input.hpp
/// Whole-file reads of the text inputs (decks, study files, case files, summaries) with
/// bounded memory: a path to /dev/zero, a socket or an endless pipe must be refused, not read
/// until memory runs out.
#include <cstddef>
#include <filesystem>
#include <string>

namespace vfsim {

/// The most bytes a deck, study or summary file may have (64 MiB: decks are kilobytes).
inline constexpr std::size_t max_text_input_bytes = std::size_t{64} << 20;

/// Refuses, with vfsim::Error "<failure> '<path>': it is ...", what is not a regular file: a
/// directory, a character or block device (/dev/zero), a socket, and, unless `allow_fifo`, a
/// FIFO. A missing file is refused as missing. `failure`: "cannot read deck", ...
void require_regular_file(const std::filesystem::path& file, const std::string& failure, bool allow_fifo);

/// The bytes of `file` (`what`: "deck", "study file", ... for messages). Refuses what
/// require_regular_file refuses (FIFOs are allowed: `vfsim run <(...)`) and any file longer
/// than `max_bytes`, after reading at most max_bytes + 1 bytes of it.
std::string read_text_input(const std::filesystem::path& file, const std::string& what,
                            std::size_t max_bytes = max_text_input_bytes);

}  // namespace vfsim
