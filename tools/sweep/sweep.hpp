#pragma once
// `vfsim sweep STUDY.toml [-o DIR] [-j N]`: every case of a study (sweep/study.hpp) checked
// first, then run as child processes `vfsim run`, at most N at once, and one table of all their
// summaries.
//
//   DIR/cases/<case>/          the case's `vfsim run` output, plus
//       case.toml              the base deck and the overrides of the case
//       case.log               the child's stdout and stderr
//   DIR/study.csv, study.json  one row per case: case, variant, the grid keys, status, then
//                              every key of the cases' summary.json (union, first appearance)
//
// Spread over processes: `mpirun -np R vfsim sweep …` deals case i to rank i mod R and rank 0
// gathers the rows (sweep/ranks.hpp); `--shard K/N` runs the cases i mod N = K and leaves the
// table to a last plain sweep. Either way the table is the one-process sweep's, byte for byte.
//
// Resumable: a case whose summary.json says "completed" and whose case.toml holds the same
// deck and overrides is not run again. SIGINT/SIGTERM are passed on to the running cases; the
// sweep waits for them, writes the table of what is finished and exits with 128 + the signal
// number (a second signal kills the cases outright). Exit status otherwise: 0 when every case
// completed, 3 when any failed (also when its deck was rejected before running), 1 for a bad
// study file, 2 for a usage error.
namespace vfsim::sweep {

/// The usage text of `vfsim sweep` (printed by --help and with usage errors).
extern const char* const usage;

/// Run `vfsim sweep` with the arguments after the word "sweep"; returns the exit status.
/// Messages go to stderr; nothing is thrown.
int sweep_command(int argc, char** argv);

}  // namespace vfsim::sweep
