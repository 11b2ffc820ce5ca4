// The corpus test (ctest label "fuzz-corpus"): runs both fuzz harnesses over every file below
// the given folders, with the default compiler and no libFuzzer, so the inputs that once
// crashed a reader keep being checked in CI.
//
//     vfsim_fuzz_corpus FOLDER...
//
// Prints one line per failing file (which harness, what escaped) and exits 1 if any failed.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "harness.hpp"

namespace fs = std::filesystem;

namespace {

using Harness = void (*)(const std::uint8_t*, std::size_t);

// True if the harness returned; otherwise prints what escaped.
bool survives(const char* name, Harness h, const std::string& bytes, const fs::path& file) {
    try {
        h(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        return true;
    } catch (const std::exception& e) {
        std::printf("FAIL  %s harness on %s: %s\n", name, file.c_str(), e.what());
    } catch (...) {
        std::printf("FAIL  %s harness on %s: a non-standard exception\n", name, file.c_str());
    }
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: vfsim_fuzz_corpus FOLDER...\n");
        return 2;
    }
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        std::error_code ec;
        if (!fs::is_directory(argv[i], ec)) {
            std::fprintf(stderr, "vfsim_fuzz_corpus: '%s' is not a folder\n", argv[i]);
            return 2;
        }
        for (const auto& e : fs::recursive_directory_iterator(argv[i]))
            if (e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // a stable order for the log
    int failed = 0;
    for (const fs::path& f : files) {
        std::ifstream in(f, std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        // Both harnesses on every file: a deck seed is also a nonsense mesh and vice versa.
        const bool mesh_ok = survives("mesh", vfsim::fuzz::mesh_input, bytes, f);
        const bool deck_ok = survives("deck", vfsim::fuzz::deck_input, bytes, f);
        failed += mesh_ok && deck_ok ? 0 : 1;
    }
    if (files.empty()) {
        std::printf("vfsim_fuzz_corpus: no files found\n");
        return 1;
    }
    std::printf("%zu corpus files, %d failing\n", files.size(), failed);
    return failed ? 1 : 0;
}
