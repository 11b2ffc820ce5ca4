#pragma once
// Restarting a run (`vfsim run DECK -o DIR --restart`): the checkpoint and the timeseries text
// it continues, both checked before anything in the output folder is touched; and the command
// line that resumes an interrupted run.
#include <cstdint>
#include <filesystem>
#include <string>

#include "input/deck.hpp"
#include "run/checkpoint.hpp"

namespace vfsim {

struct RestartInput {
    Checkpoint ck;
    std::string series_prefix;  ///< timeseries.csv up to the checkpoint's level
};

/// Read DIR/checkpoint.bin and the timeseries rows it refers to. Throws vfsim::Error when there
/// is none, when it was written for another resolved deck or mesh (saying which), or when no
/// timeseries file in DIR starts with the rows it expects.
RestartInput read_restart(const std::filesystem::path& out_dir, std::uint64_t deck_hash, std::uint64_t mesh_hash);

/// "vfsim run DECK -o DIR --set … --restart", each word quoted for a shell when it needs it.
std::string resume_command(const Deck& deck, const std::filesystem::path& out_dir);

}  // namespace vfsim
