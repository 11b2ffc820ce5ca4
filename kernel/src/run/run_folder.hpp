#pragma once
// The output folder of one run, held for the whole run.
//
// A vfsim run folder is recognised by its marker file `.vfsim-run` (written when the folder
// becomes one; a folder of an earlier version, without the marker, is recognised by the
// deck.resolved.toml and run.log every run writes). A new run deletes the files of an
// earlier run by name, so it must never do that in a folder that is not a run folder: a
// non-empty folder without the marker is refused. The marker is also the lock: the run
// holds an exclusive flock(2) on it until it ends, and a second run into the same folder
// at the same time is refused (OutputBusy) before it touches anything.
#include <filesystem>
#include <string>

namespace vfsim {

class RunFolder {
public:
    /// The marker's file name inside a run folder.
    static constexpr const char* marker = ".vfsim-run";

    /// Creates `dir` if missing and claims it: throws OutputError when `dir` is a file, cannot
    /// be created, or is a non-empty folder that is not a vfsim run folder (the message says
    /// to choose another -o or empty it), OutputBusy when another run holds the lock.
    explicit RunFolder(const std::filesystem::path& dir);
    ~RunFolder();  // releases the lock
    RunFolder(const RunFolder&) = delete;
    RunFolder& operator=(const RunFolder&) = delete;

    /// Whether `dir` (existing) is a vfsim run folder: it has the marker, or the files every
    /// run writes first (deck.resolved.toml and run.log) from a version without one.
    static bool recognised(const std::filesystem::path& dir);
    /// Makes `dir` (existing) a run folder by writing the marker; a sweep does it for the case
    /// folders it creates (they hold case.toml and case.log before the run starts).
    static void mark(const std::filesystem::path& dir);
    /// Throws OutputError when `dir` exists and is a file, or is a non-empty folder that is not
    /// a run folder (a missing `dir` is fine: the run creates it).
    static void check_usable(const std::filesystem::path& dir);

private:
    int fd_ = -1;
};

}  // namespace vfsim
