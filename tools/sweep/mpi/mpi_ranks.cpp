// libvfsim_mpi.so: the ranks of `mpirun -np N vfsim sweep` on MPI_COMM_WORLD. Loaded by
// sweep/ranks.cpp only when an MPI launcher started the sweep; built with the kernel by the
// same compiler, so the C++ interface of sweep/ranks.hpp is its ABI.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <vfsim/error.hpp>

#include "sweep/ranks.hpp"

namespace vfsim::sweep {
namespace {

void check(int rc, const char* what) {
    if (rc == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int len = 0;
    MPI_Error_string(rc, text, &len);
    throw Error(std::string("MPI: ") + what + " failed: " + std::string(text, static_cast<std::size_t>(len)));
}

class MpiRanks final : public Ranks {
public:
    MpiRanks() {
        int initialised = 0;
        MPI_Initialized(&initialised);
        if (!initialised) check(MPI_Init(nullptr, nullptr), "MPI_Init");
        // Errors come back as codes (turned into vfsim::Error) instead of ending the job silently.
        MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }
    ~MpiRanks() override { MPI_Finalize(); }

    int rank() const override { return rank_; }
    int size() const override { return size_; }

    void wait_for_all() override {
        // A blocking MPI_Barrier polls at 100 % of a core; poll a non-blocking one gently.
        MPI_Request req;
        check(MPI_Ibarrier(MPI_COMM_WORLD, &req), "MPI_Ibarrier");
        for (int done = 0;;) {
            check(MPI_Test(&req, &done, MPI_STATUS_IGNORE), "MPI_Test");
            if (done) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    }

    std::vector<std::string> gather(const std::string& mine) override {
        const int len = static_cast<int>(mine.size());
        std::vector<int> lens(rank_ == 0 ? size_ : 0), offsets(rank_ == 0 ? size_ : 0);
        check(MPI_Gather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
        std::string all;
        if (rank_ == 0) {
            long total = 0;
            for (int r = 0; r < size_; ++r) {
                offsets[r] = static_cast<int>(total);
                total += lens[r];
            }
            all.resize(static_cast<std::size_t>(total));
        }
        check(MPI_Gatherv(mine.data(), len, MPI_CHAR, all.data(), lens.data(), offsets.data(), MPI_CHAR, 0,
                          MPI_COMM_WORLD),
              "MPI_Gatherv");
        std::vector<std::string> out;
        for (int r = 0; rank_ == 0 && r < size_; ++r) out.push_back(all.substr(offsets[r], lens[r]));
        return out;
    }

    int broadcast(int value) override {
        check(MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
        return value;
    }

    [[noreturn]] void abort(int status) override {
        std::fflush(stderr);
        MPI_Abort(MPI_COMM_WORLD, status);
        std::_Exit(status);  // MPI_Abort does not return; this keeps [[noreturn]] honest
    }

private:
    int rank_ = 0, size_ = 1;
};

}  // namespace
}  // namespace vfsim::sweep

extern "C" __attribute__((visibility("default"))) vfsim::sweep::Ranks* vfsim_mpi_ranks_v1() {
    return new vfsim::sweep::MpiRanks();
}
