#include "run/restart.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <vfsim/error.hpp>

#include "io/text_input.hpp"

namespace vfsim {

namespace fs = std::filesystem;

namespace {

std::string read_whole_file(const fs::path& p) {
    require_regular_file(p, "cannot read", /*allow_fifo=*/false);  // its size bounds the read
    std::ifstream in(p, std::ios::binary);
    if (!in) throw Error("cannot read '" + p.string() + "': " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (!in && !in.eof()) throw Error("cannot read '" + p.string() + "'");
    return std::move(ss).str();
}

/// A word for a shell command line, quoted only when it needs to be.
std::string shell_word(const std::string& w) {
    const bool plain = !w.empty() && w.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-+=.,/:@%") == std::string::npos;
    if (plain) return w;
    std::string q = "'";
    for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

void check_identity(const Checkpoint& ck, const fs::path& file, std::uint64_t deck_hash, std::uint64_t mesh_h) {
    const bool deck_changed = ck.deck_hash != deck_hash, mesh_changed = ck.mesh_hash != mesh_h;
    if (!deck_changed && !mesh_changed) return;
    const std::string what = deck_changed && mesh_changed ? "the resolved deck and the mesh differ"
                             : deck_changed ? "the resolved deck differs (a value in the deck or a --set changed)"
                                            : "the mesh differs (the mesh file changed)";
    throw Error("cannot restart from '" + file.string() + "': " + what +
                " from the run that wrote it; restart with the same deck, mesh and --set options, "
                "or start a new run without --restart");
}

}  // namespace

RestartInput read_restart(const fs::path& out_dir, std::uint64_t deck_hash, std::uint64_t mesh_h) {
    const fs::path file = out_dir / "checkpoint.bin";
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        throw Error("cannot restart: there is no checkpoint '" + file.string() +
                    "' (a run writes one with --checkpoint-every N and when interrupted)");
    RestartInput in;
    in.ck = decode_checkpoint(read_whole_file(file), file);
    const Checkpoint& ck = in.ck;
    check_identity(ck, file, deck_hash, mesh_h);
    // The rows up to the checkpoint: in timeseries.csv.partial if the run was killed, in
    // timeseries.csv if it stopped cleanly. The hash tells which one (if either) is right.
    const fs::path final_file = out_dir / "timeseries.csv";
    fs::path partial = final_file;
    partial += ".partial";
    for (const fs::path& p : {partial, final_file}) {
        if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) < ck.series_bytes) continue;
        std::ifstream f(p, std::ios::binary);
        std::string prefix(static_cast<std::size_t>(ck.series_bytes), '\0');
        if (!f.read(prefix.data(), static_cast<std::streamsize>(prefix.size()))) continue;
        if (text_hash(prefix) != ck.series_hash) continue;
        in.series_prefix = std::move(prefix);
        return in;
    }
    throw Error("cannot restart from '" + file.string() + "': neither '" + partial.string() + "' nor '" +
                final_file.string() + "' starts with the " + std::to_string(ck.series_bytes) + " bytes (" +
                std::to_string(ck.series_rows) + " rows) written up to step " + std::to_string(ck.step) +
                "; was the output folder changed?");
}

std::string resume_command(const Deck& deck, const fs::path& out_dir) {
    std::string resume = "vfsim run " + shell_word(deck.file().string()) + " -o " + shell_word(out_dir.string());
    for (const std::string& o : deck.overrides()) resume += " --set " + shell_word(o);
    return resume + " --restart";
}

}  // namespace vfsim
