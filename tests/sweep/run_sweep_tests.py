#!/usr/bin/python3
"""End-to-end tests of `vfsim sweep` (parameter studies) on the M5 deck, shortened in time.

    run_sweep_tests.py VFSIM SOURCE_DIR SCRATCH_DIR [-k SUBSTRING]

VFSIM        the built executable
SOURCE_DIR   the source tree (inputs/decks/m5_swelling.toml, inputs/studies/)
SCRATCH_DIR  emptied and refilled: study files and one output folder per sweep

Every case runs 400 steps (t_end = 5 ms at dt = 1.25e-5 s), about a second each.
  study_errors    bad study files (also a misspelt params.x): file:line:col, did-you-mean,
                  exit 1; usage errors exit 2
  shipped         the study files of inputs/studies expand to 35, 21, 15, 8 and 8 valid cases
                  (--check: every deck is validated, nothing runs)
  complete        2 variants × 2×2 grid with -j 2: every case completed, one row each in
                  study.csv / study.json with the grid keys and the summary keys
  rerun           the same command again: every case "skipped (done)", identical tables
  failures        a variant rejected before running and one whose solver fails: reported
                  with their logs, the other cases complete, exit status 3; a changed
                  study-wide override reruns the cases it changes
  interrupt       SIGINT once a case is done: exit 130, unfinished cases in the table; the
                  rerun finishes the rest and its table is byte for byte an uninterrupted
                  sweep's (measured times live in each case's timing.json, not in the table)
  mpi             mpirun -np 2 on the study of complete: exit 0, four cases per rank dealt
                  round robin, study.csv / study.json byte for byte complete's (-j 2); a
                  rerun skips all eight; a failing case gives exit 3 and the same table as
                  -j 2; --shard under mpirun is refused
  shards          --shard 0/2 and 1/2 at once: each runs its four cases and writes no table;
                  --table writes complete's bytes (and marks a case without summary
                  "pending", exit 3); a last plain sweep runs only what is missing; the locks
                  refuse a second copy of a shard, a split sharing a running case and a whole
                  sweep over running shards; a bad --shard is a usage error
  reference       [reference_case] (physics-spec-3d-growth.md A11): a 2×2 grid whose v = 1.1
                  cases read the damage field of their v = 1.0 case (listed after them):
                  those run first (the dependent cases start after their summary.json is
                  written), get its folder as cell_parameter_run, and distribute v (cover
                  mean 1.1, min < max, field cell_parameter_v in fields/*.vtu); bad
                  [reference_case] tables are refused with file:line:col; a failed reference
                  case fails its dependents without running them; main_3d.toml
                  --check lists 21 valid cases with the setup cases' folders as overrides
Python 3 standard library only.
"""
import argparse
import csv
import fcntl
import glob
import io
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import traceback

EXIT_OK, EXIT_INPUT, EXIT_USAGE, EXIT_FAILED = 0, 1, 2, 3
EXIT_BUSY = 7  # the output folder is in use by another sweep or run (the run's status)
# Measured times (wall_time_s, assembly_s, ...) are in timing.json, never in a summary or table.
TIMING_KEY = re.compile(r"^(wall_time_s|assembly_s|factorisation_s|solve_s|flow_s|output_s)$")

args = None
failures = []


def check(cond, what):
    print(("  ok    " if cond else "  FAIL  ") + what)
    if not cond:
        failures.append(what)
    return cond


def run(cmd_args, timeout=300):
    p = subprocess.run([args.vfsim] + cmd_args, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def deck_rel(study_dir):
    """The M5 deck relative to the study's folder (the study file resolves it from there)."""
    return os.path.relpath(os.path.join(args.source, "inputs", "decks", "m5_swelling.toml"), study_dir)


def small_study(path, extra_variants="", t_end="0.005"):
    write(path, f"""\
# 2 variants × 2×2 grid of short runs
deck = "{deck_rel(os.path.dirname(path))}"
set = ["time.t_end={t_end}"]

[grid]
"params.v" = [1.0, 1.2]
params.m_slope = [0.0, -0.8]          # an unquoted dotted key works as well

[[variant]]
name = "base"

[[variant]]
name = "no_mass_change"
set = ['model.density="reference"']
{extra_variants}""")
    return path


GRID_NAMES = ["v=1.0__m_slope=0.0", "v=1.0__m_slope=-0.8", "v=1.2__m_slope=0.0", "v=1.2__m_slope=-0.8"]
CASES = [f"{var}__{g}" for var in ("base", "no_mass_change") for g in GRID_NAMES]


# ---------------------------------------------------------------------------------------------

def test_study_errors():
    d = os.path.join(args.scratch, "errors")
    deck = deck_rel(d)
    bad = {
        "unknown_top": (f'deck = "{deck}"\ngrdi = 1\n',
                        r"unknown_top\.toml:2:1: unknown key 'grdi' in the study file; did you mean 'grid'\?"),
        "unknown_variant_key": (f'deck = "{deck}"\n[[variant]]\nname = "a"\nsett = ["x=1"]\n',
                                r"unknown_variant_key\.toml:4:1: unknown key 'sett' in \[\[variant\]\] #1; "
                                r"did you mean 'set'\?"),
        "grid_not_list": (f'deck = "{deck}"\n[grid]\n"params.v" = 1.2\n',
                          r"grid_not_list\.toml:3:\d+: grid key 'params.v' must be a list of values"),
        "grid_empty": (f'deck = "{deck}"\n[grid]\n"params.v" = []\n', r":3:\d+: grid key 'params.v' has no values"),
        "grid_repeated": (f'deck = "{deck}"\n[grid]\n"params.v" = [1.0, 1.0]\n',
                          r":3:\d+: grid key 'params.v' lists the value 1.0 twice"),
        "grid_in_set": (f'deck = "{deck}"\nset = ["params.v=1.1"]\n[grid]\n"params.v" = [1.0]\n',
                        r"sets 'params.v', which is a grid key"),
        "no_deck": ('[grid]\n"params.v" = [1.0]\n', r"needs deck = "),
        "missing_deck": ('deck = "nowhere.toml"\n', r"missing_deck\.toml:1:\d+: the base deck 'nowhere.toml'.*does not exist"),
        "bad_set": (f'deck = "{deck}"\nset = ["time.t_end"]\n', r":2:\d+: malformed override 'time.t_end'"),
        "variant_name": (f'deck = "{deck}"\n[[variant]]\nname = "a b"\n', r":3:\d+: the name of \[\[variant\]\] #1"),
        "variant_twice": (f'deck = "{deck}"\n[[variant]]\nname = "a"\n[[variant]]\nname = "a"\n',
                          r":5:\d+: two variants are named 'a'"),
        "params_typo": (f'deck = "{deck}"\n[grid]\n"params.vv" = [1.0, 1.1]\n',
                        r"params_typo\.toml:3:\d+: 'params.vv': the base deck .* has no named value 'vv' in \[params\]; "
                        r"did you mean 'v'\?"),
        "grid_twice": (f'deck = "{deck}"\n[grid]\n"params.v" = [1.0]\nparams.v = [1.1]\n',
                       r":4:\d+: grid key 'params.v' is given twice"),
        "syntax": (f'deck = "{deck}"\n[grid\n', r"syntax\.toml:2:\d+: TOML syntax error"),
    }
    for name, (text, pattern) in bad.items():
        path = os.path.join(d, name + ".toml")
        write(path, text)
        code, _, err = run(["sweep", path, "-o", os.path.join(d, "out_" + name)])
        check(code == EXIT_INPUT and re.search(pattern, err) is not None,
              f"study error {name}: exit {code}, stderr {err.strip()!r}")
    for argv, what in ((["sweep"], "no study file"), (["sweep", "x.toml", "-j", "0"], "-j 0"),
                       (["sweep", "x.toml", "--frobnicate"], "unknown option")):
        code, _, err = run(argv)
        check(code == EXIT_USAGE and "usage" in err, f"usage error ({what}): exit {code}")
    code, out, _ = run(["sweep", "--help"])
    check(code == EXIT_OK and "sweep STUDY.toml" in out, "vfsim sweep --help")


def test_shipped():
    """The paper's study files: the right number of cases, each deck valid (--check)."""
    studies = os.path.join(args.source, "inputs", "studies")
    expect = {"paper_grid.toml": 35, "paper_isolation.toml": 21, "independence.toml": 15, "onset_grid.toml": 8,
              "modal_grid.toml": 8}
    listed = {}
    for name, n in expect.items():
        code, out, err = run(["sweep", os.path.join(studies, name), "--check"], timeout=600)
        lines = out.splitlines()
        listed[name] = lines
        check(code == EXIT_OK and len(lines) == n and f"{n} cases, all valid" in err,
              f"{name}: {n} cases, every deck valid (exit {code}, {len(lines)} listed)"
              + ("" if code == EXIT_OK else f"; stderr: {err[-800:]}"))
    grid = listed["paper_grid.toml"]
    check(grid[:2] == ["base__v=1.0__m_slope=0.0  params.v=1.0  params.m_slope=0.0",
                       "base__v=1.0__m_slope=-0.4  params.v=1.0  params.m_slope=-0.4"] and
          grid[-1].startswith("base__v=1.3__m_slope=-1.6"), f"paper_grid: case order {grid[:2]} … {grid[-1:]}")
    iso = [l.split()[0] for l in listed["paper_isolation.toml"]]
    check([c.split("__")[0] for c in iso] == ["no_mass_change"] * 7 + ["no_gap_change"] * 7 + ["geometry_only"] * 7,
          "paper_isolation: variants in file order, 7 values of v each")
    geo = [l for l in listed["paper_isolation.toml"] if l.startswith("geometry_only__v=1.3 ")]
    check(geo == ['geometry_only__v=1.3  params.m_slope=-0.8  model.density="reference"  '
                  'flow.y_max_from="swollen"  params.m_slope=0  params.v=1.3'],
          f"geometry_only: the variant's m_slope=0 after the study-wide -0.8, the grid value last: {geo}")
    ind = listed["independence.toml"]
    check(bool(ind) and ind[0] == "base__file=m5_ga3_cl1.00.msh__dt=5e-05  params.v=1.3  params.m_slope=-1.6  "
          'mesh.file="../m5/m5_ga3_cl1.00.msh"  time.dt=5e-05', f"independence: first case {ind[:1]}")


def test_complete():
    study = small_study(os.path.join(args.scratch, "small.toml"))
    out = os.path.join(args.scratch, "complete")
    t0 = time.time()
    code, _, err = run(["sweep", study, "-o", out, "-j", "2"])
    print(f"  (8 cases in {time.time() - t0:.1f} s)")
    check(code == EXIT_OK, f"sweep -j 2 exits 0 (got {code}; stderr tail {err[-600:]!r})")
    header, rows = read_csv(os.path.join(out, "study.csv"))
    check(header[:5] == ["case", "variant", "params.v", "params.m_slope", "status"],
          f"study.csv columns start with case, variant, the grid keys, status: {header[:5]}")
    for key in ("steps", "prephonatory_gap_m", "cover_area_swollen_m2", "newton_iterations_total"):
        check(key in header, f"study.csv has the summary key {key}")
    check(not [h for h in header if TIMING_KEY.match(h)], "study.csv holds no measured time (they are in timing.json)")
    check("status" not in header[5:], "the summary's own 'status' is not repeated")
    check([r[0] for r in rows] == CASES, f"one row per case, in variant then grid order: {[r[0] for r in rows]}")
    col = {h: i for i, h in enumerate(header)}
    check(all(r[col["status"]] == "completed" and r[col["steps"]] == "400" for r in rows),
          "every case completed its 400 steps")
    check([r[col["params.v"]] for r in rows[:4]] == ["1.0", "1.0", "1.2", "1.2"] and
          [r[col["params.m_slope"]] for r in rows[:4]] == ["0.0", "-0.8", "0.0", "-0.8"], "grid values in the table")
    # The overrides reached the case: the resolved deck and a v-dependent result.
    with open(os.path.join(out, "cases", "no_mass_change__v=1.2__m_slope=-0.8", "deck.resolved.toml")) as f:
        resolved = f.read()
    check(re.search(r"^v = 1\.2\s*$", resolved, re.M) and 'density = "reference"' in resolved,
          "the case's resolved deck has v = 1.2 and the variant's density")
    area = [float(r[col["cover_area_swollen_m2"]]) for r in rows]
    check(area[2] > 1.1 * area[0], "the swollen cover area grows with v")
    for name in CASES:
        d = os.path.join(out, "cases", name)
        check(all(os.path.isfile(os.path.join(d, f)) for f in ("case.toml", "case.log", "summary.json")),
              f"{name}: case.toml, case.log, summary.json")
    with open(os.path.join(out, "study.json")) as f:
        js = json.load(f)
    check(len(js) == 8 and list(js[0].keys()) == header and js[3]["params.v"] == 1.2 and js[3]["steps"] == 400
          and js[0]["case"] == CASES[0], "study.json: the same rows and columns, typed values")
    check(len(re.findall(r"^\[\d/8\] case \S+ completed in \d+\.\d s$", err, re.M)) == 8,
          "progress: eight '[k/8] case … completed in … s' lines")


def test_rerun():
    study = os.path.join(args.scratch, "small.toml")
    out = os.path.join(args.scratch, "complete")
    before = {f: open(os.path.join(out, f)).read() for f in ("study.csv", "study.json")}
    t0 = time.time()
    code, _, err = run(["sweep", study, "-o", out, "-j", "2"])
    check(code == EXIT_OK and len(re.findall(r"^\[\d/8\] case \S+ skipped \(done\)$", err, re.M)) == 8,
          f"rerun: every case skipped as done ({time.time() - t0:.1f} s; exit {code})")
    after = {f: open(os.path.join(out, f)).read() for f in ("study.csv", "study.json")}
    check(after == before, "rerun: study.csv and study.json unchanged")


def test_failures():
    extra = """
[[variant]]
name = "bad_dt"
set = ["time.dt=-1"]                 # rejected by the deck's validation

[[variant]]
name = "blowup"
set = ["flow.p_sub=1e5"]             # Newton fails at step 4 (exit 3, summary "failed")
"""
    d = os.path.join(args.scratch, "failures")
    study = os.path.join(d, "study.toml")
    write(study, f"""\
deck = "{deck_rel(d)}"
set = ["time.t_end=0.005"]
[grid]
"params.v" = [1.0, 1.2]
[[variant]]
name = "ok"
{extra}""")
    out = os.path.join(d, "out")
    code, _, err = run(["sweep", study, "-o", out, "-j", "2"])
    check(code == EXIT_FAILED, f"a failed case makes the sweep exit 3 (got {code})")
    header, rows = read_csv(os.path.join(out, "study.csv"))
    col = {h: i for i, h in enumerate(header)}
    status = {r[0]: r[col["status"]] for r in rows}
    check(status == {"ok__v=1.0": "completed", "ok__v=1.2": "completed", "bad_dt__v=1.0": "failed",
                     "bad_dt__v=1.2": "failed", "blowup__v=1.0": "failed", "blowup__v=1.2": "failed"},
          f"statuses: {status}")
    fail_text = {r[0]: r[col["failure"]] for r in rows} if "failure" in col else {}
    check(re.search(r"invalid.*--set time\.dt=-1.*dt", fail_text.get("bad_dt__v=1.0", "")) is not None,
          f"the rejected case's message names the override: {fail_text.get('bad_dt__v=1.0', '')[:200]!r}")
    check("Newton failed" in fail_text.get("blowup__v=1.2", ""), "the solver failure's message is in the table")
    for name in ("bad_dt__v=1.0", "blowup__v=1.2"):
        log = os.path.join(out, "cases", name, "case.log")
        check(re.search(rf"case {re.escape(name)} failed.*\(see {re.escape(log)}\)", err) is not None and
              os.path.isfile(log), f"{name}: reported with the path of its log")
    # Every deck is checked before the first case starts.
    first_run = min((m.start() for m in re.finditer(r"completed in|failed after", err)), default=len(err))
    check(err.rfind("is invalid") < first_run, "rejected cases are reported before anything runs")
    # A changed study-wide override reruns the cases; unchanged failing cases are retried.
    with open(study) as f:
        text = f.read()
    write(study, text.replace("time.t_end=0.005", "time.t_end=0.00625"))
    code, _, err = run(["sweep", study, "-o", out, "-j", "2"])
    check(code == EXIT_FAILED and "skipped (done)" not in err and len(re.findall(r"completed in", err)) == 2,
          "a changed override reruns the completed cases instead of skipping them")
    header, rows = read_csv(os.path.join(out, "study.csv"))
    check(rows[0][header.index("steps")] == "500", "the rerun's table has the new results (500 steps)")


def test_interrupt():
    study = os.path.join(args.scratch, "small.toml")
    out = os.path.join(args.scratch, "interrupted")
    p = subprocess.Popen([args.vfsim, "sweep", study, "-o", out, "-j", "2"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    done = []
    while time.time() < deadline and p.poll() is None:
        for s in glob.glob(os.path.join(out, "cases", "*", "summary.json")):
            try:
                with open(s) as f:
                    if json.load(f).get("status") == "completed":
                        done.append(s)
            except (OSError, ValueError):
                pass
        if done:
            break
        time.sleep(0.01)
    check(bool(done) and p.poll() is None, "a case completed while the sweep still runs")
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    check(p.returncode == 128 + signal.SIGINT, f"interrupted sweep exits 130 (got {p.returncode})")
    check(re.search(r"^vfsim sweep: interrupted by SIGINT: \d+ of 8 cases completed.*run the same command again",
                    err, re.M) is not None, "one-line message on interruption")
    header, rows = read_csv(os.path.join(out, "study.csv"))
    st = [r[header.index("status")] for r in rows]
    n_done = st.count("completed")
    check(len(rows) == 8 and 1 <= n_done < 8 and set(st) <= {"completed", "interrupted", "pending"},
          f"the table after the interruption: {st}")
    code, _, err = run(["sweep", study, "-o", out, "-j", "2"])
    check(code == EXIT_OK and len(re.findall(r"skipped \(done\)", err)) == n_done,
          f"the rerun completes the rest and skips the {n_done} done (exit {code})")
    a = read_csv(os.path.join(args.scratch, "complete", "study.csv"))
    b = read_csv(os.path.join(out, "study.csv"))
    same = all(open(os.path.join(args.scratch, "complete", f), "rb").read() == open(os.path.join(out, f), "rb").read()
               for f in ("study.csv", "study.json"))
    check(same, "interrupted + rerun: study.csv and study.json are byte for byte the uninterrupted sweep's")
    if a != b:
        for ra, rb in zip(a[1], b[1]):
            if ra != rb:
                print("    uninterrupted:", ra, "\n    resumed:      ", rb)


# ---------------------------------------------------------------------------------------------
# Spread over processes: MPI ranks and --shard (Slurm job arrays)

TABLES = ("study.csv", "study.json")


def tables(out):
    return {f: open(os.path.join(out, f), "rb").read() if os.path.exists(os.path.join(out, f)) else None
            for f in TABLES}


def mpirun(n, cmd_args, timeout=300):
    env = dict(os.environ)
    # CI runs as root; Open MPI refuses that unless both variables say it is meant.
    env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    p = subprocess.run(["mpirun", "--oversubscribe", "-np", str(n), args.vfsim] + cmd_args, capture_output=True,
                       text=True, timeout=timeout, env=env)
    return p.returncode, p.stdout, p.stderr


def ran(err, prefix):
    """The cases a rank or shard reports as completed ('<prefix>[k/n] case NAME completed in …')."""
    return sorted(ln.split()[4] for ln in err.splitlines() if ln.startswith(prefix + "[") and "completed in" in ln)


def test_mpi():
    if not check(shutil.which("mpirun") is not None, "mpirun is installed (openmpi-bin, scripts/setup.sh)"):
        return
    study = os.path.join(args.scratch, "small.toml")
    local = os.path.join(args.scratch, "complete")
    out = os.path.join(args.scratch, "mpi")
    code, _, err = mpirun(2, ["sweep", study, "-o", out])
    check(code == EXIT_OK, f"mpirun -np 2 vfsim sweep exits 0 (got {code}; stderr tail {err[-600:]!r})")
    for rank in (0, 1):
        mine = sorted(c for i, c in enumerate(CASES) if i % 2 == rank)
        check(ran(err, f"rank {rank}/2: ") == mine, f"rank {rank} ran the cases i with i mod 2 = {rank}")
    check(tables(out) == tables(local), "study.csv and study.json are byte for byte the -j 2 sweep's")
    check("8 cases: 8 completed, 0 failed on 2 ranks" in err, "rank 0 reports the whole study")
    code, _, err = mpirun(2, ["sweep", study, "-o", out])
    check(code == EXIT_OK and err.count("skipped (done)") == 8, "a rerun under mpirun skips all eight cases")
    check(tables(out) == tables(local), "... and writes the same tables again")

    failing = small_study(os.path.join(args.scratch, "mpi_failing", "study.toml"), extra_variants="""
[[variant]]
name = "blowup"
set = ["flow.p_sub=1e5"]             # Newton fails at step 4 (exit 3, summary "failed")
""")
    out = os.path.join(args.scratch, "mpi_failing", "mpi")
    code, _, _ = mpirun(2, ["sweep", failing, "-o", out])
    check(code == EXIT_FAILED, f"a failing case: mpirun exits 3 (got {code})")
    rows = list(csv.DictReader(io.StringIO((tables(out)["study.csv"] or b"").decode())))
    status = [(r["variant"], r["status"]) for r in rows]
    check(len(rows) == 12 and status.count(("blowup", "failed")) == 4 and
          sum(st == "completed" for _, st in status) == 8,
          f"rank 0's table has all 12 rows, the 4 blowup cases failed: {status}")
    local_failing = os.path.join(args.scratch, "mpi_failing", "local")
    code, _, _ = run(["sweep", failing, "-o", local_failing, "-j", "2"])
    check(code == EXIT_FAILED and tables(out) == tables(local_failing),
          "... the same bytes as the -j 2 sweep's table of the failing study")

    code, _, err = mpirun(2, ["sweep", study, "-o", os.path.join(args.scratch, "mpi_shard"), "--shard", "0/2"])
    check(code != EXIT_OK and "--shard and mpirun" in err, f"--shard under mpirun is refused with a message ({code})")


def test_shards():
    study = os.path.join(args.scratch, "small.toml")
    local = os.path.join(args.scratch, "complete")
    out = os.path.join(args.scratch, "shards")
    procs = [subprocess.Popen([args.vfsim, "sweep", study, "-o", out, "-j", "1", "--shard", f"{k}/2"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for k in (0, 1)]
    results = [p.communicate(timeout=300) for p in procs]
    for k, (p, (_, err)) in enumerate(zip(procs, results)):
        mine = sorted(c for i, c in enumerate(CASES) if i % 2 == k)
        check(p.returncode == EXIT_OK and ran(err, f"shard {k}/2: ") == mine,
              f"--shard {k}/2 exits 0 and ran the cases i with i mod 2 = {k} (exit {p.returncode})")
        check("writes study.csv" in err, f"--shard {k}/2 says how the table gets written")
    check(tables(out) == {f: None for f in TABLES}, "the shards write no table")
    code, _, err = run(["sweep", study, "-o", out, "--table"])
    check(code == EXIT_OK and tables(out) == tables(local) and "completed in" not in err,
          f"--table runs nothing and writes the -j 2 sweep's bytes (exit {code})")
    os.remove(os.path.join(out, "cases", CASES[5], "summary.json"))
    code, _, err = run(["sweep", study, "-o", out, "--table"])
    rows = list(csv.DictReader(io.StringIO((tables(out)["study.csv"] or b"").decode())))
    check(code == EXIT_FAILED and [r["status"] for r in rows].count("pending") == 1 and
          rows[5]["status"] == "pending" and "1 of 8 cases are not finished" in err,
          f"--table with an unfinished case: exit 3, that row 'pending' (exit {code})")
    code, _, err = run(["sweep", study, "-o", out, "-j", "2"])
    check(code == EXIT_OK and err.count("skipped (done)") == 7 and err.count("completed in") == 1,
          "the last plain sweep skips the seven done cases and runs the unfinished one")
    check(tables(out) == tables(local), "... and writes study.csv and study.json byte for byte as the -j 2 sweep's")

    # The locks, held from here as a running sweep would hold them.
    held = [(".sweep.0-of-2.lock", fcntl.LOCK_EX, ["--shard", "0/2"], "as part 0-of-2 already",
             "a second --shard 0/2 on the same folder"),
            (os.path.join("cases", CASES[0], ".case.lock"), fcntl.LOCK_EX, ["--shard", "0/4"],
             f"is running case {CASES[0]}", "a split that shares a running case (--shard 0/4 beside 0/2)"),
            (".sweep.lock", fcntl.LOCK_SH, [], "another vfsim sweep is writing", "a whole sweep while shards run")]
    for lock, how, extra, message, what in held:
        with open(os.path.join(out, lock), "a") as f:
            fcntl.flock(f, how | fcntl.LOCK_NB)
            code, _, err = run(["sweep", study, "-o", out] + extra)
            check(code == EXIT_BUSY and message in err, f"{what} is refused (exit {code})")
    code, _, err = run(["sweep", study, "-o", out, "--table", "--shard", "0/2"])
    check(code == EXIT_USAGE and "--table writes the whole table" in err, f"--table with --shard: usage error ({code})")
    for bad in ("2/2", "-1/2", "1", "a/b", "0/0", "1/2x"):
        code, _, err = run(["sweep", study, "-o", out, "--shard", bad])
        check(code == EXIT_USAGE and "--shard needs K/N" in err, f"--shard {bad}: usage error (exit {code})")


def reference_study(path, grid_v="[1.1, 1.0]", reference="{ \"params.v\" = 1.0 }", key="region.0.cell_parameter_run"):
    mesh = os.path.join(args.source, "inputs", "m5", "m5_ga3_cl1.00.msh")
    write(path, f"""\
# v = 1.1 distributed by the viscous dissipation of the v = 1.0 run of the same m_slope
deck = "{deck_rel(os.path.dirname(path))}"
set = ["time.t_end=0.005", 'mesh.file="{mesh}"', 'region.0.cell_parameter="v"']

[grid]
"params.v" = {grid_v}
"params.m_slope" = [0.0, -0.8]

[reference_case]
key = "{key}"
grid = {reference}
""")
    return path


def test_reference():
    study = reference_study(os.path.join(args.scratch, "reference.toml"))
    out = os.path.join(args.scratch, "reference")
    code, _, err = run(["sweep", study, "-o", out, "-j", "2"])
    check(code == EXIT_OK, f"sweep with [reference_case] -j 2 exits 0 (got {code}; stderr tail {err[-800:]!r})")
    header, rows = read_csv(os.path.join(out, "study.csv"))
    col = {h: i for i, h in enumerate(header)}
    names = [r[0] for r in rows]
    check(names == ["base__v=1.1__m_slope=0.0", "base__v=1.1__m_slope=-0.8", "base__v=1.0__m_slope=0.0",
                    "base__v=1.0__m_slope=-0.8"], f"the table keeps the grid order: {names}")
    check(all(r[col["status"]] == "completed" for r in rows), "every case completed")
    for m in ("0.0", "-0.8"):
        dep = os.path.join(out, "cases", f"base__v=1.1__m_slope={m}")
        ref = os.path.join(out, "cases", f"base__v=1.0__m_slope={m}")
        with open(os.path.join(dep, "case.toml")) as f:
            case = f.read()
        check(f'"region.0.cell_parameter_run=\\"{os.path.abspath(ref)}\\""' in case,
              f"m_slope={m}: the dependent case reads its reference case's folder ({ref})")
        started = os.path.getmtime(os.path.join(dep, "deck.resolved.toml"))
        ended = os.path.getmtime(os.path.join(ref, "summary.json"))
        check(started >= ended, f"m_slope={m}: the dependent case started after its reference finished "
              f"({started - ended:+.3f} s)")
        with open(os.path.join(dep, "summary.json")) as f:
            summ = json.load(f)
        check(abs(summ.get("cover_v_mean", 0) - 1.1) < 1e-12 and summ["cover_v_min"] < summ["cover_v_max"]
              and summ["cover_v_min"] >= 1.0,
              f"m_slope={m}: cover v distributed, mean 1.1 (mean {summ.get('cover_v_mean')}, "
              f"min {summ.get('cover_v_min')}, max {summ.get('cover_v_max')})")
        with open(os.path.join(dep, "fields", "step_000000.vtu")) as f:
            check('Name="cell_parameter_v"' in f.read(), f"m_slope={m}: fields/*.vtu hold cell_parameter_v")
        with open(os.path.join(ref, "case.toml")) as f:
            check("cell_parameter_run" not in f.read(), f"m_slope={m}: the reference case reads no other case")
    # A reference case that fails (here its deck is rejected: v = 0): its dependents fail unrun.
    bad = reference_study(os.path.join(args.scratch, "failing_reference.toml"), "[1.1, 0.0]", '{ "params.v" = 0.0 }')
    out2 = os.path.join(args.scratch, "failing_reference")
    code, _, err = run(["sweep", bad, "-o", out2, "-j", "2"])
    dep_log = os.path.join(out2, "cases", "base__v=1.1__m_slope=0.0", "case.log")
    text = open(dep_log).read() if os.path.isfile(dep_log) else ""
    check(code == EXIT_FAILED and "its reference case base__v=0.0__m_slope=0.0 failed" in text and
          not os.path.exists(os.path.join(out2, "cases", "base__v=1.1__m_slope=0.0", "summary.json")),
          f"a failed reference case fails its dependent cases without running them (exit {code}; {text[-300:]!r})")
    # Bad [reference_case] tables: file:line:col and what is wrong.
    for grid_v, reference, key, want in [
            ("[1.1, 1.0]", '{ "params.v" = 1.05 }', "region.0.cell_parameter_run", "is not one of the grid's values"),
            ("[1.1, 1.0]", '{ "params.w" = 1.0 }', "region.0.cell_parameter_run", "is not a key of [grid]"),
            ("[1.1, 1.0]", '{ "params.v" = 1.0 }', "params.v", "is a grid key")]:
        bad = reference_study(os.path.join(args.scratch, "bad_reference.toml"), grid_v, reference, key)
        code, _, err = run(["sweep", bad, "--check"])
        check(code == EXIT_INPUT and want in err and re.search(r"bad_reference\.toml:\d+:\d+", err),
              f"[reference_case] {reference} key {key}: refused with file:line:col, '{want}' (exit {code}: {err[-300:]!r})")
    # The shipped 3D study: 21 valid cases, setup cases first, their folders given to the others.
    code, outp, err = run(["sweep", os.path.join(args.source, "inputs", "studies", "main_3d.toml"), "--check",
                           "-o", os.path.join(args.scratch, "main_3d")], timeout=600)
    lines = outp.splitlines()
    check(code == EXIT_OK and len(lines) == 21 and "21 cases, all valid" in err,
          f"main_3d.toml: 21 valid cases (exit {code}, {len(lines)} listed; {err[-400:]!r})")
    check([l.split()[0] for l in lines[:3]] == ["base__v=1.0__m_slope=0.0", "base__v=1.0__m_slope=-0.8",
                                                "base__v=1.0__m_slope=-1.6"] and
          "cell_parameter_run" not in " ".join(lines[:3]), "main_3d: the three setup runs first, reading nothing")
    dep = [l for l in lines if l.startswith("base__v=1.3__m_slope=-0.8 ")]
    check(len(dep) == 1 and "cases/base__v=1.0__m_slope=-0.8" in dep[0],
          f"main_3d: v = 1.3, m = -0.8 reads the setup run of m = -0.8: {dep}")


TESTS = [("study_errors", test_study_errors), ("shipped", test_shipped), ("complete", test_complete),
         ("rerun", test_rerun), ("failures", test_failures), ("interrupt", test_interrupt),
         ("mpi", test_mpi), ("shards", test_shards), ("reference", test_reference)]
NEEDS_COMPLETE = ("rerun", "interrupt", "mpi", "shards")  # they compare with the tables of complete


def main():
    global args
    ap = argparse.ArgumentParser()
    ap.add_argument("vfsim")
    ap.add_argument("source")
    ap.add_argument("scratch")
    ap.add_argument("-k", default="", help="run only these tests (comma-separated names)")
    args = ap.parse_args()
    args.vfsim = os.path.abspath(args.vfsim)
    args.source = os.path.abspath(args.source)
    args.scratch = os.path.abspath(args.scratch)
    shutil.rmtree(args.scratch, ignore_errors=True)
    os.makedirs(args.scratch)
    t0 = time.time()
    for name, fn in TESTS:
        wanted = args.k.split(",") if args.k else []
        if wanted and name not in wanted and not (name == "complete" and set(wanted) & set(NEEDS_COMPLETE)):
            continue
        print(f"[{name}]")
        try:
            fn()
        except Exception:  # a crash in one test is a failure, the others still run
            traceback.print_exc()
            failures.append(f"{name} raised")
    print(f"{len(failures)} failure(s) in {time.time() - t0:.1f} s")
    for f in failures:
        print("  FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
