// Claiming an output folder: the marker that says it is a run folder, and the lock on it.
#include "run/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/io_error.hpp"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

const char* const marker_text =
    "This folder holds the results of a vfsim run (vfsim writes this file, recognises the folder by it\n"
    "and locks it during a run). Delete the whole folder to discard the run.\n";

std::string quoted(const fs::path& p) {
    std::string q = "'";
    q += p.string();
    q += '\'';
    return q;
}

// Joined piecewise: with operator+ chains GCC 12 at -O3 reports a bogus -Wrestrict.
template <class... Parts>
std::string cat(const Parts&... parts) {
    std::string s;
    (s += ... += parts);
    return s;
}

}  // namespace

bool RunFolder::recognised(const fs::path& dir) {
    std::error_code ec;
    if (fs::exists(dir / marker, ec)) return true;
    return fs::is_regular_file(dir / "deck.resolved.toml", ec) && fs::is_regular_file(dir / "run.log", ec);
}

void RunFolder::check_usable(const fs::path& dir) {
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (!fs::exists(st)) return;  // created by the run
    if (!fs::is_directory(st))
        throw OutputError(cat("the output folder ", quoted(dir), " exists and is not a folder (it is a file); ",
                              "choose another -o"));
    if (recognised(dir)) return;
    fs::directory_iterator it(dir, ec);
    if (ec) throw OutputError(cat("cannot read the output folder ", quoted(dir), ": ", ec.message()));
    if (it == fs::directory_iterator()) return;  // empty
    throw OutputError(cat("the output folder ", quoted(dir), " is not empty and is not a vfsim run folder (it has no ",
                          std::string(marker), " file, and holds ", quoted(it->path().filename()),
                          "); a run replaces its own files by name and would mix with or overwrite what is there. ",
                          "Choose another -o, or empty the folder"));
}

void RunFolder::mark(const fs::path& dir) {
    const fs::path file = dir / marker;
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        if (errno == EEXIST) return;
        throw OutputError(cat("cannot create ", quoted(file), ": ", std::string(std::strerror(errno))));
    }
    const std::size_t n = std::strlen(marker_text);
    const bool ok = ::write(fd, marker_text, n) == static_cast<ssize_t>(n);
    const int err = errno;
    if (::close(fd) != 0 || !ok) {
        ::unlink(file.c_str());
        throw OutputError(cat("cannot write ", quoted(file), ": ", std::string(std::strerror(ok ? errno : err))));
    }
}

RunFolder::RunFolder(const fs::path& dir) {
    check_usable(dir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw OutputError(cat("cannot create the output folder ", quoted(dir), ": ", ec.message()));
    mark(dir);  // an empty or a recognised folder: it is a run folder from now on
    const fs::path file = dir / marker;
    fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw OutputError(cat("cannot open ", quoted(file), ": ", std::string(std::strerror(errno))));
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
        throw OutputBusy(cat("another vfsim run is writing into ", quoted(dir), " now (it holds the lock on ",
                             quoted(file), "); wait for it to end, or choose another -o"));
    throw OutputError(cat("cannot lock ", quoted(file), ": ", std::string(std::strerror(err)),
                          " (a run needs flock(2) on its output folder; use a folder on a file system that has it)"));
}

RunFolder::~RunFolder() {
    if (fd_ >= 0) ::close(fd_);
}

}  // namespace vfsim
