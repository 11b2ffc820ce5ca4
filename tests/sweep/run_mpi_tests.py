#!/usr/bin/python3
"""`vfsim sweep` spread over processes: MPI ranks (`mpirun -np 2 vfsim sweep`) and --shard K/N
(the tasks of a Slurm job array). Python 3 standard library only.

    run_mpi_tests.py VFSIM SOURCE_DIR SCRATCH_DIR

  mpi      mpirun -np 2 on a 2 variants x 2x2 study of 5 ms runs: exit 0, four cases per rank
           dealt round robin, and study.csv / study.json byte for byte those of `-j 2` on one
           machine; a rerun skips all eight; a case whose solver fails gives exit 3 on every rank
           and its row in rank 0's table; --shard under mpirun is refused.
  shards   --shard 0/2 and 1/2 at once: each runs its four cases and writes no table; a last
           plain sweep skips all eight and writes the same bytes; the locks refuse a second copy
           of a shard, a split sharing a running case, and a whole sweep over running shards;
           a bad --shard is a usage error.
"""
import argparse
import csv
import fcntl
import io
import os
import shutil
import subprocess
import sys
import time

EXIT_OK, EXIT_INPUT, EXIT_USAGE, EXIT_FAILED = 0, 1, 2, 3
CASES = [f"{variant}__v={v}__m_slope={m}" for variant in ("base", "no_mass_change")
         for v in ("1.0", "1.2") for m in ("0.0", "-0.8")]
TABLES = ("study.csv", "study.json")

args = None
failures = []


def check(cond, what):
    print(("  ok    " if cond else "  FAIL  ") + what)
    if not cond:
        failures.append(what)
    return cond


def mpi_env():
    env = dict(os.environ)
    # CI runs as root; Open MPI refuses that unless both variables say it is meant.
    env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    return env


def run(cmd, mpi=False, timeout=180):
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=mpi_env() if mpi else None)
    print(f"  $ {' '.join(cmd[-8:])}  -> exit {p.returncode} in {time.time() - t0:.1f} s")
    return p


def mpirun(n, sweep_args):
    return run(["mpirun", "--oversubscribe", "-np", str(n), args.vfsim, "sweep"] + sweep_args, mpi=True)


def sweep(sweep_args):
    return run([args.vfsim, "sweep"] + sweep_args)


def write_study(path, extra=""):
    deck = os.path.join(args.source, "inputs", "decks", "m5_swelling.toml")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(f"""\
deck = "{deck}"
set = ["time.t_end=0.005"]

[grid]
"params.v" = [1.0, 1.2]
params.m_slope = [0.0, -0.8]

[[variant]]
name = "base"

[[variant]]
name = "no_mass_change"
set = ['model.density="reference"']
{extra}""")
    return path


def tables(out):
    return {f: open(os.path.join(out, f), "rb").read() if os.path.exists(os.path.join(out, f)) else None
            for f in TABLES}


def test_mpi(study, local):
    out = os.path.join(args.scratch, "mpi")
    p = mpirun(2, [study, "-o", out])
    check(p.returncode == EXIT_OK, f"mpirun -np 2 vfsim sweep exits 0 (stderr tail {p.stderr[-800:]!r})")
    for rank in (0, 1):
        mine = [c for i, c in enumerate(CASES) if i % 2 == rank]
        lines = [ln for ln in p.stderr.splitlines() if ln.startswith(f"rank {rank}/2: [")]
        check(sorted(ln.split()[4] for ln in lines if "completed in" in ln) == sorted(mine),
              f"rank {rank} ran the cases i with i mod 2 = {rank}: {mine}")
    check(tables(out) == tables(local), "study.csv and study.json are byte for byte the -j 2 sweep's")
    check("8 cases: 8 completed, 0 failed on 2 ranks" in p.stderr, "rank 0 reports the whole study")

    p = mpirun(2, [study, "-o", out])
    check(p.returncode == EXIT_OK and p.stderr.count("skipped (done)") == 8,
          "a rerun under mpirun skips all eight cases")
    check(tables(out) == tables(local), "... and writes the same tables again")

    failing = write_study(os.path.join(args.scratch, "failing", "study.toml"), """
[[variant]]
name = "blowup"
set = ["flow.p_sub=1e5"]             # Newton fails at step 4 (exit 3, summary "failed")
""")
    out = os.path.join(args.scratch, "mpi_failing")
    p = mpirun(2, [failing, "-o", out])
    check(p.returncode == EXIT_FAILED, f"a failing case: mpirun exits 3 (got {p.returncode})")
    rows = list(csv.DictReader(io.StringIO((tables(out)["study.csv"] or b"").decode())))
    status = [(r["variant"], r["status"]) for r in rows]
    check(len(rows) == 12 and status.count(("blowup", "failed")) == 4 and
          sum(st == "completed" for _, st in status) == 8,
          f"rank 0's table has all 12 rows, the 4 blowup cases failed: {status}")
    local_failing = os.path.join(args.scratch, "local_failing")
    p = sweep([failing, "-o", local_failing, "-j", "2"])
    check(p.returncode == EXIT_FAILED and tables(out) == tables(local_failing),
          "... the same bytes as the -j 2 sweep's table of the failing study")

    p = mpirun(2, [study, "-o", os.path.join(args.scratch, "mpi_shard"), "--shard", "0/2"])
    check(p.returncode != EXIT_OK and "--shard and mpirun" in p.stderr,
          f"--shard under mpirun is refused with a message (exit {p.returncode})")


def test_shards(study, local):
    out = os.path.join(args.scratch, "shards")
    procs = [subprocess.Popen([args.vfsim, "sweep", study, "-o", out, "-j", "1", "--shard", f"{k}/2"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for k in (0, 1)]
    results = [p.communicate(timeout=180) for p in procs]
    for k, (p, (_, err)) in enumerate(zip(procs, results)):
        mine = [c for i, c in enumerate(CASES) if i % 2 == k]
        done = sorted(ln.split()[4] for ln in err.splitlines() if ln.startswith(f"shard {k}/2: [") and "completed in" in ln)
        check(p.returncode == EXIT_OK and done == sorted(mine), f"--shard {k}/2 exits 0 and ran {mine} (got {done})")
        check("writes study.csv" in err, f"--shard {k}/2 says how the table gets written")
    check(tables(out) == {f: None for f in TABLES}, "the shards write no table")
    p = sweep([study, "-o", out, "-j", "2"])
    check(p.returncode == EXIT_OK and p.stderr.count("skipped (done)") == 8,
          "the last plain sweep skips all eight cases")
    check(tables(out) == tables(local), "... and writes study.csv and study.json byte for byte as the -j 2 sweep's")

    # Locks: hold them from here as a running sweep would.
    with open(os.path.join(out, ".sweep.0-of-2.lock"), "a") as f:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        p = sweep([study, "-o", out, "--shard", "0/2"])
        check(p.returncode == EXIT_INPUT and "as part 0-of-2 already" in p.stderr,
              f"a second --shard 0/2 on the same folder is refused (exit {p.returncode})")
    with open(os.path.join(out, "cases", CASES[0], ".case.lock"), "a") as f:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        p = sweep([study, "-o", out, "--shard", "0/4"])
        check(p.returncode == EXIT_INPUT and f"is running case {CASES[0]}" in p.stderr,
              f"a split that shares a running case (--shard 0/4 beside 0/2) is refused (exit {p.returncode})")
    with open(os.path.join(out, ".sweep.lock"), "a") as f:
        fcntl.flock(f, fcntl.LOCK_SH | fcntl.LOCK_NB)
        p = sweep([study, "-o", out])
        check(p.returncode == EXIT_INPUT and "another vfsim sweep is writing" in p.stderr,
              f"a whole sweep while shards run is refused (exit {p.returncode})")
    for bad in ("2/2", "-1/2", "1", "a/b", "0/0", "1/2x"):
        p = sweep([study, "-o", out, "--shard", bad])
        check(p.returncode == EXIT_USAGE and "--shard needs K/N" in p.stderr, f"--shard {bad}: usage error (exit 2)")


def main():
    global args
    ap = argparse.ArgumentParser()
    ap.add_argument("vfsim")
    ap.add_argument("source")
    ap.add_argument("scratch")
    args = ap.parse_args()
    args.vfsim = os.path.abspath(args.vfsim)
    args.source = os.path.abspath(args.source)
    args.scratch = os.path.abspath(args.scratch)
    shutil.rmtree(args.scratch, ignore_errors=True)
    os.makedirs(args.scratch)
    t0 = time.time()
    if not check(shutil.which("mpirun") is not None, "mpirun is installed (openmpi-bin, scripts/setup.sh)"):
        return 1
    study = write_study(os.path.join(args.scratch, "study.toml"))
    local = os.path.join(args.scratch, "local")
    print("[local reference: -j 2]")
    p = sweep([study, "-o", local, "-j", "2"])
    if not check(p.returncode == EXIT_OK, "the -j 2 sweep completes"):
        return 1
    for name, fn in (("mpi", test_mpi), ("shards", test_shards)):
        print(f"[{name}]")
        fn(study, local)
    print(f"{len(failures)} failure(s) in {time.time() - t0:.1f} s")
    for f in failures:
        print("  FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
