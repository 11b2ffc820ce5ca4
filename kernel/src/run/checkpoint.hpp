#pragma once
// The restart file DIR/checkpoint.bin of `vfsim run --checkpoint-every N` / `--restart`: the
// whole state a run needs to go on from a stored time level as if it had never stopped.
//
// What is in it and why (the time loop is explicit in the couplings, so their output of the
// last level is state; the reusable Jacobian makes the linear solver's factorisation state):
//   identity     hashes of the resolved deck text and of the mesh: a restart with other
//                input is refused, saying which changed
//   time level   step, t (s), u (m), u̇ (m/s), ü (m/s²)
//   static state u of the static solve (m): the couplings are set up on it again, so
//                their constants (a channel's planes) come back as they were
//   couplings    the nodal pressures of every pressure term for the next step (Pa), the
//                signals of the level (lagged inputs of a chain), each coupling's save_state()
//   materials    the committed per-cell history of laws that have one (Material::history_size)
//   Newton       NewtonCache and the KLU pivot/last matrices (KluSnapshot), so that a restart
//                factorises and reuses exactly as the uninterrupted run does
//   counters     Newton iterations, cut steps
//   outputs      timeseries.csv: bytes, rows and FNV-1a of what was written up to this level;
//                the fields.pvd entries; the summary as it stood before the time loop
//   postprocess  each postprocessor's save_state() bytes, in deck order
//
// File layout (host byte order; a file from a machine of the other order is refused):
//   "VFSIMCKP"  u32 format version  u32 0x01020304  u64 payload size  payload  u64 FNV-1a(payload)
// Doubles are stored as their bytes, so every value comes back bit for bit.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fem/system.hpp"
#include "io/summary.hpp"
#include "io/vtu_writer.hpp"
#include "mesh/mesh.hpp"
#include "solve/klu_solver.hpp"
#include "solve/newton.hpp"

namespace vfsim {

struct Checkpoint {
    // 2: couplings and signals (ABI 2); 3: Newton fallbacks; 4: the contact correction's slopes
    static constexpr std::uint32_t format_version = 4;

    std::uint64_t deck_hash = 0, mesh_hash = 0;
    std::int64_t checkpoint_every = 0;  ///< the interval of the run that wrote it (0: none)

    std::int64_t step = 0;
    double t = 0;  ///< s
    Vector u, v, a;

    Vector u_static;                             ///< m, the static state the couplings were set up on
    std::vector<std::vector<double>> pressures;  ///< Pa per node, each pressure term, for the next step
    std::vector<double> signals;                 ///< the signals of this level, by slot

    NewtonCache newton_cache;
    KluSnapshot klu;
    std::vector<double> contact_slopes;  ///< Pa/m, TimeLoop::contact_update_state() (empty: none)

    std::int64_t newton_iterations_total = 0;
    std::int64_t cut_steps = 0;

    std::uint64_t series_bytes = 0, series_rows = 0, series_hash = 0;
    std::vector<VtuSeries::Entry> fields;
    std::vector<std::pair<std::string, Summary::Value>> summary;

    std::vector<std::string> coupling_states;  ///< Coupling::save_state(), deck order
    std::vector<double> history;               ///< the materials' committed per-cell history
    std::vector<std::string> post_states;
};

/// The file's bytes.
std::string encode_checkpoint(const Checkpoint& c);
/// Parse bytes read from `file` (named in messages); throws vfsim::Error on a file that is not
/// a checkpoint, of another format version or byte order, truncated or corrupt.
Checkpoint decode_checkpoint(const std::string& bytes, const std::filesystem::path& file);

/// FNV-1a 64 of the mesh as the kernel uses it: nodes, triangles, lines, points, their tags
/// and the physical groups.
std::uint64_t mesh_hash(const Mesh& m);
/// FNV-1a 64 of a text (the resolved deck).
std::uint64_t text_hash(const std::string& s);

}  // namespace vfsim
