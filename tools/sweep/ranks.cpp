// Finding and loading the MPI module of `mpirun -np N vfsim sweep`.
#include "sweep/ranks.hpp"

#include <cstdlib>
#include <filesystem>

#include <boost/dll/shared_library.hpp>

#include <vfsim/error.hpp>

#include "plugins/loader.hpp"

namespace vfsim::sweep {

namespace {

/// The module's ranks. The library is never unloaded: after MPI_Finalize, Open MPI's threads
/// and exit handlers may still run code of libmpi, which a dlclose would unmap.
class LoadedRanks final : public Ranks {
public:
    explicit LoadedRanks(std::unique_ptr<Ranks> impl) : impl_(std::move(impl)) {}
    int rank() const override { return impl_->rank(); }
    int size() const override { return impl_->size(); }
    void wait_for_all() override { impl_->wait_for_all(); }
    std::vector<std::string> gather(const std::string& mine) override { return impl_->gather(mine); }
    int broadcast(int value) override { return impl_->broadcast(value); }
    [[noreturn]] void abort(int status) override {
        impl_->abort(status);
        std::_Exit(status);  // not reached
    }

private:
    std::unique_ptr<Ranks> impl_;
};

}  // namespace

bool launched_by_mpi() {
    // A size above 1, not just the variable: every srun step (even `srun --pty bash`) sets
    // PMI/PMIx variables, and one process needs no MPI.
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"})
        if (const char* e = std::getenv(v); e && std::atoi(e) > 1) return true;
    if (std::getenv("PMIX_RANK"))
        if (const char* e = std::getenv("SLURM_STEP_NUM_TASKS"); e && std::atoi(e) > 1) return true;
    return false;
}

std::unique_ptr<Ranks> mpi_ranks() {
    const std::filesystem::path file = (executable_dir() / ".." / "lib" / "libvfsim_mpi.so").lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw Error("vfsim sweep was started by an MPI launcher, but this build has no MPI module (" + file.string() +
                    " is missing): install libopenmpi-dev and rebuild (bash scripts/setup.sh), or run the sweep "
                    "without mpirun");
    boost::dll::shared_library lib;
    try {
        // rtld_global: Open MPI's own components resolve libmpi's symbols through the global scope.
        lib.load(file.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_global);
    } catch (const std::exception& e) {
        throw Error("cannot load the MPI module " + file.string() + ": " + e.what());
    }
    auto create = lib.get<Ranks*()>("vfsim_mpi_ranks_v1");
    std::unique_ptr<Ranks> impl(create());
    new boost::dll::shared_library(std::move(lib));  // kept loaded for the life of the process
    return std::make_unique<LoadedRanks>(std::move(impl));
}

}  // namespace vfsim::sweep
