#pragma once
/// @file atomic_file.hpp
/// Output files that never look complete unless they are: small files are written whole to a
/// temporary name and renamed; large streamed files grow under `<name>.partial` and are renamed
/// only by an explicit commit().
///
/// POSIX only (rename(2) onto an existing file is atomic within one file system, which is why
/// every temporary name lives in the same directory as its final name).
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

namespace vfsim {

/// Writes `content` to `path` atomically: readers see either the old file or the whole new one.
///
/// The bytes go to `path` + ".tmp-<pid>" in the same directory, are fsync'ed, and the temporary
/// is renamed onto `path` (the directory is then fsync'ed, best effort). On any failure the
/// temporary is removed and vfsim::OutputError (io/io_error.hpp) names the path and the system's reason (strerror).
/// The directory must exist. Two threads of one process must not write the same path at once
/// (they would share the temporary name); different paths are fine.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

/// A large output file streamed through a buffered std::ofstream and published by commit().
///
/// The constructor creates (truncates) `path` + ".partial". Nothing appears under `path` until
/// commit() flushes, checks the stream, closes, fsyncs and renames `.partial` onto `path`.
///
/// Destroying the object without commit() closes the stream (flushing what was buffered) and
/// deliberately leaves the `.partial` file in place: a run that is interrupted or throws keeps
/// everything it wrote, under a name that does not look finished. An existing file at `path`
/// (e.g. from an earlier run) is left alone until commit() replaces it.
///
/// Not copyable or movable (the stream uses a buffer owned by this object); hold it by
/// std::unique_ptr when it has to move.
class AtomicStream {
public:
    static constexpr std::size_t default_buffer_bytes = std::size_t{1} << 20;

    /// Opens `path.partial` for writing; throws vfsim::Error naming it on failure.
    explicit AtomicStream(std::filesystem::path path, std::size_t buffer_bytes = default_buffer_bytes);
    /// Closes without publishing; see the class comment.
    ~AtomicStream();
    AtomicStream(const AtomicStream&) = delete;
    AtomicStream& operator=(const AtomicStream&) = delete;

    /// The stream to write to; throws vfsim::Error after commit().
    std::ostream& out();
    /// Flush the buffer and fsync `.partial`, without publishing: everything written so far
    /// is then on disk under the partial name (a checkpoint refers to it). Throws vfsim::Error
    /// naming the file on failure or after commit().
    void sync();
    /// Flush, check, close, fsync and rename onto the final path; throws vfsim::Error naming the
    /// file on any failure (the `.partial` file then stays). A second call does nothing.
    void commit();

    const std::filesystem::path& path() const { return path_; }
    const std::filesystem::path& partial_path() const { return partial_; }
    bool committed() const { return committed_; }

private:
    std::filesystem::path path_;
    std::filesystem::path partial_;
    std::unique_ptr<char[]> buffer_;  // declared before stream_ so it outlives it
    std::ofstream stream_;
    bool committed_ = false;
};

}  // namespace vfsim
