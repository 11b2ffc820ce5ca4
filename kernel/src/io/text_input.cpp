// Bounded whole-file reads of the text inputs.
#include "io/text_input.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <vfsim/error.hpp>

namespace vfsim {

namespace fs = std::filesystem;

void require_regular_file(const fs::path& file, const std::string& failure, bool allow_fifo) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) {
        const int err = errno;
        if (err == ENOENT) throw Error(failure + " '" + file.string() + "': it does not exist");
        throw Error(failure + " '" + file.string() + "': " + std::strerror(err));
    }
    const char* kind = nullptr;
    if (S_ISDIR(st.st_mode))
        kind = "a directory";
    else if (S_ISCHR(st.st_mode))
        kind = "a character device";
    else if (S_ISBLK(st.st_mode))
        kind = "a block device";
    else if (S_ISSOCK(st.st_mode))
        kind = "a socket";
    else if (S_ISFIFO(st.st_mode) && !allow_fifo)
        kind = "a FIFO (pipe)";
    if (kind) throw Error(failure + " '" + file.string() + "': it is " + kind + ", not a file");
}

std::string read_text_input(const fs::path& file, const std::string& what, std::size_t max_bytes) {
    require_regular_file(file, "cannot read " + what, /*allow_fifo=*/true);
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error("cannot read " + what + " '" + file.string() + "': " + std::strerror(errno));
    std::string text;
    std::size_t got = 0;
    constexpr std::size_t chunk = 1 << 16;
    while (in && got <= max_bytes) {
        text.resize(got + chunk);
        in.read(text.data() + got, static_cast<std::streamsize>(chunk));
        got += static_cast<std::size_t>(in.gcount());
    }
    if (in.bad()) throw Error("cannot read " + what + " '" + file.string() + "': read error");
    if (got > max_bytes)
        throw Error("cannot read " + what + " '" + file.string() + "': it is longer than " +
                    std::to_string(max_bytes >> 20) + " MiB; a " + what + " is a small text file");
    text.resize(got);
    return text;
}

}  // namespace vfsim
