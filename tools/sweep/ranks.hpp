#pragma once
// The processes one sweep is spread over: this process alone, or the ranks of an MPI job
// (`mpirun -np N vfsim sweep STUDY.toml`). The MPI side lives in libvfsim_mpi.so
// (tools/sweep/mpi/), loaded only by a sweep that an MPI launcher started, so `vfsim run` and
// the SDK never depend on an MPI library.
#include <memory>
#include <string>
#include <vector>

namespace vfsim::sweep {

/// A group of cooperating sweep processes; rank 0 writes the study table.
class Ranks {
public:
    virtual ~Ranks() = default;
    /// This process's number, 0 ≤ rank() < size().
    virtual int rank() const = 0;
    /// The number of processes.
    virtual int size() const = 0;
    /// Returns once every rank has called it; waits without spinning a core, so a rank that is
    /// done leaves the CPU to the cases still running on the others.
    virtual void wait_for_all() = 0;
    /// Collective: rank 0 gets every rank's text in rank order, the other ranks an empty vector.
    virtual std::vector<std::string> gather(const std::string& mine) = 0;
    /// Collective: every rank gets rank 0's value.
    virtual int broadcast(int value) = 0;
    /// Ends every rank with this exit status (a rank that cannot go on must not leave the
    /// others waiting in a collective).
    [[noreturn]] virtual void abort(int status) = 0;
};

/// True when an MPI launcher (mpirun/mpiexec of Open MPI or MPICH, srun with PMI/PMIx) started
/// this process: one of its environment variables is set.
bool launched_by_mpi();

/// The MPI ranks of this job, from libvfsim_mpi.so beside libvfsim_kernel (build/lib or
/// PREFIX/lib). Call it with SIGINT, SIGTERM and SIGCHLD blocked: the MPI library's threads
/// inherit the mask, so those signals stay for the sweep's own wait loop. Throws vfsim::Error
/// when this build has no MPI module.
std::unique_ptr<Ranks> mpi_ranks();

}  // namespace vfsim::sweep
