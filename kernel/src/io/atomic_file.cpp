// Atomic publication of output files: temporary name in the same directory, fsync, rename.
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <system_error>

#include "io/io_error.hpp"

namespace vfsim {

namespace {

namespace fs = std::filesystem;

std::string reason(int err) { return err != 0 ? std::generic_category().message(err) : std::string("unknown error"); }

[[noreturn]] void fail(const std::string& what, const fs::path& path, int err) {
    throw OutputError("cannot " + what + " '" + path.string() + "': " + reason(err));
}

// Some file systems (pipes, certain FUSE/network mounts) refuse fsync; that is no reason to
// abandon an otherwise good write, whereas EIO/ENOSPC are real losses.
bool fsync_refused(int err) { return err == EINVAL || err == EROFS || err == ENOTSUP; }

// Makes the rename itself durable; best effort, since the file is already complete either way.
void sync_directory(const fs::path& file) noexcept {
    fs::path dir = file.parent_path();
    if (dir.empty()) dir = ".";
    int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    if (::fsync(fd) != 0) {
        // ignored: see above
    }
    ::close(fd);
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
    fs::path tmp = path;
    tmp += ".tmp-" + std::to_string(::getpid());

    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) fail("write", path, errno);

    // Any failure after the temporary exists: remove it so nothing half-written stays behind.
    auto abandon = [&](const char* what, int err) {
        ::close(fd);
        ::unlink(tmp.c_str());
        fail(std::string(what) + " (temporary file '" + tmp.string() + "') for", path, err);
    };

    const char* p = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            abandon("write", errno);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 && !fsync_refused(errno)) abandon("sync", errno);
    if (::close(fd) != 0) {
        int err = errno;
        ::unlink(tmp.c_str());
        fail("close temporary file '" + tmp.string() + "' for", path, err);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        int err = errno;
        ::unlink(tmp.c_str());
        fail("rename temporary file '" + tmp.string() + "' onto", path, err);
    }
    sync_directory(path);
}

AtomicStream::AtomicStream(std::filesystem::path path, std::size_t buffer_bytes)
    : path_(std::move(path)), partial_(path_) {
    partial_ += ".partial";
    if (buffer_bytes > 0) {
        buffer_ = std::make_unique_for_overwrite<char[]>(buffer_bytes);
        // Must precede open() to take effect with libstdc++'s filebuf.
        stream_.rdbuf()->pubsetbuf(buffer_.get(), static_cast<std::streamsize>(buffer_bytes));
    }
    errno = 0;
    stream_.open(partial_, std::ios::out | std::ios::binary | std::ios::trunc);
    if (!stream_.is_open()) fail("open", partial_, errno);
}

AtomicStream::~AtomicStream() = default;  // ofstream closes and flushes; .partial stays

std::ostream& AtomicStream::out() {
    if (committed_)
        throw OutputError("output file '" + path_.string() +
                          "' was already committed; nothing more "
                          "can be written to it");
    return stream_;
}

void AtomicStream::sync() {
    std::ostream& o = out();  // throws after commit()
    errno = 0;
    o.flush();
    if (!o) fail("write", partial_, errno);
    // The ofstream's descriptor is hidden; fsync through a second one reaches the same inode.
    int fd = ::open(partial_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail("open", partial_, errno);
    if (::fsync(fd) != 0 && !fsync_refused(errno)) {
        int err = errno;
        ::close(fd);
        fail("sync", partial_, err);
    }
    ::close(fd);
}

void AtomicStream::commit() {
    if (committed_) return;
    errno = 0;
    stream_.flush();
    if (!stream_) fail("write", partial_, errno);
    stream_.close();
    if (stream_.fail()) fail("close", partial_, errno);

    // std::ofstream hides its descriptor, so reopen to fsync before publishing.
    int fd = ::open(partial_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
        if (::fsync(fd) != 0 && !fsync_refused(errno)) {
            int err = errno;
            ::close(fd);
            fail("sync", partial_, err);
        }
        ::close(fd);
    }
    if (std::rename(partial_.c_str(), path_.c_str()) != 0)
        fail("rename '" + partial_.string() + "' onto", path_, errno);
    sync_directory(path_);
    committed_ = true;
}

}  // namespace vfsim
