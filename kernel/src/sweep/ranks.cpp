// Finding and loading the MPI module of `mpirun -np N vfsim sweep`.
#include "sweep/ranks.hpp"

#include <cstdlib>
#include <filesystem>

#include <boost/dll/shared_library.hpp>

#include <vfsim/error.hpp>

#include "plugins/loader.hpp"

namespace vfsim::sweep {

namespace {

/// The module's ranks plus the library that holds their code: the object goes first.
class LoadedRanks final : public Ranks {
public:
    LoadedRanks(boost::dll::shared_library lib, std::unique_ptr<Ranks> impl)
        : lib_(std::move(lib)), impl_(std::move(impl)) {}
    ~LoadedRanks() override { impl_.reset(); }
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
    boost::dll::shared_library lib_;
    std::unique_ptr<Ranks> impl_;
};

}  // namespace

bool launched_by_mpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
        if (std::getenv(v)) return true;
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
    return std::make_unique<LoadedRanks>(std::move(lib), std::move(impl));
}

}  // namespace vfsim::sweep
