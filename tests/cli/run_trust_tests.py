#!/usr/bin/python3
"""Output integrity, bounded readers, messages, the trust model and the run's record
(issue 11): each check asserts the exit status, the message and, for outputs, what the
folder holds afterwards.

    run_trust_tests.py VFSIM SOURCE_DIR SCRATCH_DIR [-k SUBSTRING]

Python 3 standard library only. The runs use the cantilever mesh, 10 to a few hundred steps.
"""
import argparse
import json
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time
import traceback

EXIT_OK, EXIT_INPUT, EXIT_USAGE, EXIT_INTERRUPTED, EXIT_OUTPUT, EXIT_BUSY = 0, 1, 2, 4, 6, 7
args = None


class Failure(Exception):
    pass


def deck(folder, steps=10, extra="", load_steps=1, mesh=None, name="deck.toml"):
    """The cantilever, `steps` steps of 2e-6 s; written into folder/name."""
    mesh = mesh or os.path.join(args.source_dir, "inputs", "cantilever", "cantilever.msh")
    text = f"""\
[mesh]
file = "{mesh}"
[time]
dt = 2.0e-6
t_end = {steps * 2.0e-6!r}
[static]
load_steps = {load_steps}
[[region]]
cells = "beam"
material = {{ type = "linear_elastic", E = 200e9, nu = 0.3, rho = 7800.0 }}
[[dirichlet]]
facets = "clamp"
[[traction]]
facets = "tip_face"
value = [0.0, -2.0e4]
active = "static"
[newton]
abs_tol = 1e-4
{extra}"""
    path = os.path.join(folder, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def run(argv, cwd=None, env=None, preexec=None, timeout=300):
    e = dict(os.environ)
    e.pop("VFSIM_PLUGIN_PATH", None)
    e.pop("VFSIM_NO_DECK_PLUGINS", None)
    e.update(env or {})
    return subprocess.run([args.vfsim] + argv, capture_output=True, text=True, errors="replace", cwd=cwd, env=e,
                          preexec_fn=preexec, timeout=timeout)


def expect(r, code, patterns, where="stderr"):
    text = r.stderr if where == "stderr" else r.stdout
    if r.returncode != code:
        raise Failure(f"exit status {r.returncode}, expected {code}\n  stderr: {r.stderr.strip()[:2000]}")
    for p in patterns:
        if not re.search(p, text):
            raise Failure(f"{where} does not match /{p}/:\n  {text.strip()[:2000]}")


def listing(folder):
    out = []
    for root, dirs, files in os.walk(folder):
        for f in files:
            out.append(os.path.relpath(os.path.join(root, f), folder))
    return sorted(out)


def summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


# --- output integrity ----------------------------------------------------------------------


def check_lock(folder):
    """A second run into a folder another run is writing into is refused (exit 7) and
    changes nothing there; the first one completes."""
    d = deck(folder, steps=400)
    out = os.path.join(folder, "out")
    first = subprocess.Popen([args.vfsim, "run", d, "-o", out, "--quiet"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while not os.path.exists(os.path.join(out, "timeseries.csv.partial")):
        if time.time() > deadline or first.poll() is not None:
            raise Failure("the first run did not start writing")
        time.sleep(0.05)
    before = {f: os.path.getmtime(os.path.join(out, f)) for f in listing(out)}
    r = run(["run", d, "-o", out, "--quiet", "--set", "time.t_end=4e-6"])
    expect(r, EXIT_BUSY, [r"another vfsim run is writing into '" + re.escape(out) + "'", r"choose another -o"])
    for f, m in before.items():
        p = os.path.join(out, f)
        if f != "timeseries.csv.partial" and f != "run.log" and os.path.exists(p) and os.path.getmtime(p) != m:
            raise Failure(f"the refused run touched {f}")
    _, err = first.communicate(timeout=600)
    if first.returncode != 0:
        raise Failure(f"the first run failed: {err}")
    s = summary(out)
    if s["status"] != "completed" or s["steps"] != 400:
        raise Failure(f"the first run's summary is not its own: {s.get('status')}, {s.get('steps')} steps")
    rows = sum(1 for _ in open(os.path.join(out, "timeseries.csv"))) - 1
    if rows != 401:
        raise Failure(f"timeseries.csv has {rows} rows, expected 401 (the first run's)")


def check_foreign_folder(folder):
    """A non-empty folder that is not a vfsim run folder is refused (exit 6) and left as it
    was, even when it holds files with the names a run replaces."""
    out = os.path.join(folder, "mine")
    os.makedirs(os.path.join(out, "fields"))
    for f in ("notes.txt", "checkpoint.bin", "summary.json", "fields/step_000000.vtu"):
        with open(os.path.join(out, f), "w") as fh:
            fh.write("precious\n")
    before = listing(out)
    r = run(["run", deck(folder), "-o", out, "--quiet"])
    expect(r, EXIT_OUTPUT, [r"the output folder '" + re.escape(out) + r"' is not empty and is not a vfsim run folder",
                            r"Choose another -o, or empty the folder"])
    if listing(out) != before:
        raise Failure(f"the folder changed: {before} -> {listing(out)}")
    for f in before:
        if open(os.path.join(out, f)).read() != "precious\n":
            raise Failure(f"{f} was overwritten")
    # An empty folder is fine, and a run folder is reused (its old files replaced).
    empty = os.path.join(folder, "empty")
    os.makedirs(empty)
    expect(run(["run", deck(folder), "-o", empty, "--quiet"]), EXIT_OK, [])
    if not os.path.exists(os.path.join(empty, ".vfsim-run")):
        raise Failure("a run folder has no .vfsim-run marker")
    expect(run(["run", deck(folder), "-o", empty, "--quiet"]), EXIT_OK, [])


def check_write_failure(folder):
    """A file-size limit (RLIMIT_FSIZE, as a nearly full disk) makes the writes fail: exit 6,
    the file and the reason named, and nowhere a "completed"."""
    out = os.path.join(folder, "out")
    limit = 64 * 1024  # bytes: the run's fields are larger (every .vtu is ~150 kB)

    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    r = run(["run", deck(folder, extra="[output]\nfields_every = 1\n"), "-o", out], preexec=small_files)
    expect(r, EXIT_OUTPUT, [r"cannot write .*'" + re.escape(out) + r"/[^']+'", r"File too large"])
    if "completed" in r.stderr:
        raise Failure(f"stderr says completed:\n{r.stderr}")
    if os.path.exists(os.path.join(out, "summary.json")) and summary(out).get("status") == "completed":
        raise Failure("summary.json says completed")
    log = open(os.path.join(out, "run.log")).read()
    if "completed" in log:
        raise Failure(f"run.log says completed:\n{log}")


def check_sweep_case_folders(folder):
    """A sweep's case folders are run folders (marked before case.toml goes in), so the
    cases run; a foreign folder where a case folder would go is refused."""
    d = deck(folder)
    study = os.path.join(folder, "study.toml")
    with open(study, "w") as f:
        f.write(f'deck = "{d}"\n[grid]\n"time.dt" = [2.0e-6]\n')
    out = os.path.join(folder, "sweep")
    r = subprocess.run([args.vfsim, "sweep", study, "-o", out, "-j", "1"], capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise Failure(f"sweep: exit {r.returncode}: {r.stderr}")
    cases = os.listdir(os.path.join(out, "cases"))
    if len(cases) != 1 or not os.path.exists(os.path.join(out, "cases", cases[0], ".vfsim-run")):
        raise Failure(f"case folder without a marker: {cases}")
    foreign = os.path.join(folder, "sweep2", "cases", cases[0])
    os.makedirs(foreign)
    open(os.path.join(foreign, "data.csv"), "w").write("1\n")
    r = subprocess.run([args.vfsim, "sweep", study, "-o", os.path.join(folder, "sweep2"), "-j", "1"],
                       capture_output=True, text=True, timeout=600)
    expect(r, EXIT_OUTPUT, [r"is not empty and is not a vfsim run folder"])
    if os.listdir(foreign) != ["data.csv"]:
        raise Failure(f"the foreign case folder changed: {os.listdir(foreign)}")


# --- readers without bounds ---------------------------------------------------------------


def bounded(limit_mb=1024):
    def f():
        resource.setrlimit(resource.RLIMIT_AS, (limit_mb << 20, limit_mb << 20))
    return f


def check_endless_inputs(folder):
    """/dev/zero and an endless FIFO (fed by `yes`) as deck or mesh are refused within 10 s
    and 1 GiB of address space."""
    cases = []
    cases.append((["check", "/dev/zero"], r"cannot read deck '/dev/zero': it is a character device, not a file"))
    cases.append((["check", deck(folder, mesh="/dev/zero", name="zero.toml")],
                  r"cannot open mesh file '/dev/zero': it is a character device, not a file"))
    fifo = os.path.join(folder, "endless.fifo")
    os.mkfifo(fifo)
    cases.append((["check", deck(folder, mesh=fifo, name="fifo.toml")], r"it is a FIFO \(pipe\), not a file"))
    # A regular file of NULs: the line limit, not the size, refuses it.
    zeros = os.path.join(folder, "zeros.msh")
    with open(zeros, "wb") as f:
        f.write(b"$MeshFormat\n" + b"\0" * (3 << 20))
    cases.append((["check", deck(folder, mesh=zeros, name="nul.toml")], r"a line longer than 1 MiB: this is not a Gmsh ASCII mesh"))
    for argv, pattern in cases:
        t0 = time.time()
        r = run(argv, preexec=bounded(), timeout=60)
        if time.time() - t0 > 10:
            raise Failure(f"{argv}: took {time.time() - t0:.1f} s")
        expect(r, EXIT_INPUT, [pattern])
    # The deck itself as an endless FIFO: read up to its limit, then refused.
    deck_fifo = os.path.join(folder, "deck.fifo")
    os.mkfifo(deck_fifo)
    feeder = subprocess.Popen(f"yes '# a comment' > {deck_fifo}", shell=True, stderr=subprocess.DEVNULL)
    try:
        t0 = time.time()
        r = run(["check", deck_fifo], preexec=bounded(), timeout=60)
        if time.time() - t0 > 10:
            raise Failure(f"the endless deck took {time.time() - t0:.1f} s")
        expect(r, EXIT_INPUT, [r"cannot read deck '" + re.escape(deck_fifo) + r"': it is longer than 64 MiB"])
    finally:
        feeder.kill()
        feeder.wait()


def check_control_bytes(folder):
    """Control bytes of a bad mesh are shown escaped, never raw."""
    bad = os.path.join(folder, "bad.msh")
    with open(bad, "wb") as f:
        f.write(b"\x1b[2J\x1b]0;pwned\x07\n")
    r = run(["check", deck(folder, mesh=bad)])
    expect(r, EXIT_INPUT, [r"expected \$MeshFormat", re.escape(r"'\x1b[2J\x1b]0;pwned\x07'")])
    if "\x1b" in r.stderr or "\x07" in r.stderr:
        raise Failure(f"raw control bytes in stderr: {r.stderr!r}")


# --- messages -------------------------------------------------------------------------------


def check_messages(folder):
    text = os.path.join(folder, "notes.so")
    open(text, "w").write("not a library\n")
    r = run(["check", deck(folder, extra=f'[plugins]\nload = ["{text}"]\n')])
    expect(r, EXIT_INPUT, [r"cannot load plugin library '" + re.escape(text) + r"': it is not a shared library"])
    if "Bad file descriptor" in r.stderr:
        raise Failure(r.stderr)
    r = run(["check", deck(folder, extra=f'[plugins]\nload = ["{folder}"]\n')])
    expect(r, EXIT_INPUT, [r"cannot load plugin library '" + re.escape(folder) + r"': it is a directory"])
    afile = os.path.join(folder, "afile")
    open(afile, "w").write("x\n")
    r = run(["run", deck(folder), "-o", afile])
    expect(r, EXIT_OUTPUT, [r"the output folder '" + re.escape(afile) + r"' exists and is not a folder"])
    if "filesystem error" in r.stderr:
        raise Failure(r.stderr)
    r = run(["run", deck(folder), "-o", ""], cwd=folder)
    expect(r, EXIT_USAGE, [r"option -o needs a folder, got an empty name"])
    if os.path.exists(os.path.join(folder, "results")):
        raise Failure("-o '' ran into results/")


# --- the trust model --------------------------------------------------------------------------


def check_no_deck_plugins(folder):
    """check --no-deck-plugins (or VFSIM_NO_DECK_PLUGINS=1) loads no deck-named library: a
    library that would leave a trace when loaded leaves none, and the check says what it
    skipped."""
    lib = os.path.join(args.build_dir, "tests", "abi", "libvfsim_abi_no_entry.so")
    d = deck(folder, extra=f'[plugins]\nload = ["{lib}"]\n')
    r = run(["check", d, "--no-deck-plugins"])
    expect(r, EXIT_OK, [r"not loaded \(--no-deck-plugins\): \[plugins\] load " + re.escape(lib),
                        r"is valid \(its types are all in the default plugins\)"], where="stdout")
    r = run(["check", d])  # loading it is what fails: proof that the option did not load it
    expect(r, EXIT_INPUT, [r"is not a vfsim plugin"])
    r = run(["check", d], env={"VFSIM_NO_DECK_PLUGINS": "1"})
    expect(r, EXIT_OK, [r"not loaded \(VFSIM_NO_DECK_PLUGINS is set\)"], where="stdout")
    r = run(["run", d, "-o", os.path.join(folder, "out")], env={"VFSIM_NO_DECK_PLUGINS": "1"})
    expect(r, EXIT_INPUT, [r"VFSIM_NO_DECK_PLUGINS is set, so they are not loaded"])
    # sweep --check: the same switch.
    study = os.path.join(folder, "study.toml")
    with open(study, "w") as f:
        f.write(f'deck = "{d}"\n[grid]\n"time.dt" = [2.0e-6]\n')
    r = run(["sweep", study, "--check", "--no-deck-plugins"])
    expect(r, EXIT_OK, [r"1 cases, all valid"])
    r = run(["sweep", study, "--check"])  # loads the library: refused by its missing entry point
    expect(r, EXIT_INPUT, [r"is not a vfsim plugin"])
    # A type only a deck library could provide: skipped and named, the rest checked.
    d2 = deck(folder, extra=f'[plugins]\nload = ["{lib}"]\n', name="own_type.toml")
    text = open(d2).read().replace('type = "linear_elastic"', 'type = "from_my_lib"')
    open(d2, "w").write(text)
    r = run(["check", d2, "--no-deck-plugins"])
    expect(r, EXIT_OK, [r"skipped: .*own_type\.toml:\d+:\d+: type 'from_my_lib'",
                        r"checked without the deck's plugin libraries"], where="stdout")
    bad = text.replace("dt = 2.0e-6", "dt = -1.0")
    open(d2, "w").write(bad)
    r = run(["check", d2, "--no-deck-plugins"])
    expect(r, EXIT_INPUT, [r"dt"])


# --- smaller ---------------------------------------------------------------------------------


def check_version_and_log(folder):
    r = run(["--version"])
    expect(r, EXIT_OK, [r"^vfsim \d+\.\d+\.\d+"], where="stdout")
    version = r.stdout.strip()[len("vfsim "):]
    out = os.path.join(folder, "out")
    expect(run(["run", deck(folder, steps=40), "-o", out, "--quiet"]), EXIT_OK, [])
    if summary(out).get("vfsim_version") != version:
        raise Failure(f"summary.json vfsim_version {summary(out).get('vfsim_version')!r} != {version!r}")
    log = open(os.path.join(out, "run.log")).read()
    for p in [r"vfsim " + re.escape(version), r"deck: " + re.escape(os.path.join(folder, "deck.toml")),
              r"mesh: .*1305 nodes, 2388 cells", r"2610 unknowns", r"step 20/40 ", r"step 40/40 ",
              r"completed 40 steps", r"status completed, exit status 0$"]:
        if not re.search(p, log, re.M):
            raise Failure(f"run.log does not match /{p}/:\n{log}")
    # The resolved deck runs again from its own folder.
    again = os.path.join(folder, "again")
    r = run(["run", "deck.resolved.toml", "-o", again, "--quiet"], cwd=out)
    if r.returncode != 0:
        raise Failure(f"the resolved deck does not run from its folder: {r.stderr}")
    if open(os.path.join(again, "timeseries.csv")).read() != open(os.path.join(out, "timeseries.csv")).read():
        raise Failure("the resolved deck's run differs")


def check_t_end_not_multiple(folder):
    d = deck(folder)
    r = run(["check", d, "--set", "time.t_end=2.5e-5"])
    expect(r, EXIT_INPUT, [r"\[time\] t_end = 2\.5e-05 s is not a whole number of time steps dt = 2e-06 s",
                           r"t_end / dt = 12\.5", r"multiple of dt \(2\.4e-05 or 2\.6e-05 s\)"])
    # Within round-off: accepted.
    expect(run(["check", d, "--set", "time.t_end=2.0000000000001e-5"]), EXIT_OK, [], where="stdout")


def check_sigint_static(folder):
    """SIGINT during the static solve (many load levels) stops the run cleanly: exit 4, a
    summary that says interrupted, no "completed"."""
    out = os.path.join(folder, "out")
    d = deck(folder, load_steps=100000)
    p = subprocess.Popen([args.vfsim, "run", d, "-o", out, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    deadline = time.time() + 60
    while not os.path.exists(os.path.join(out, "run.log")) and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    try:
        _, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        raise Failure("the run did not stop within 60 s of SIGINT")
    if p.returncode != EXIT_INTERRUPTED:
        raise Failure(f"exit status {p.returncode}, expected 4: {err}")
    if not re.search(r"interrupted during the static solve, before load level \d+ of 100000", err):
        raise Failure(f"stderr: {err}")
    s = summary(out)
    if s["status"] != "interrupted" or s.get("interrupted_by") != "SIGINT":
        raise Failure(f"summary: {s}")


CHECKS = [
    ("output: a second run into a busy folder is refused", check_lock),
    ("output: a foreign non-empty folder is refused and left alone", check_foreign_folder),
    ("output: failed writes give exit 6 and no completed", check_write_failure),
    ("output: sweep case folders are run folders", check_sweep_case_folders),
    ("readers: endless and device inputs refused in bounded time and memory", check_endless_inputs),
    ("readers: control bytes escaped", check_control_bytes),
    ("messages: plugin text file or folder, -o file, -o empty", check_messages),
    ("trust: check --no-deck-plugins and VFSIM_NO_DECK_PLUGINS", check_no_deck_plugins),
    ("smaller: --version, run.log, summary version, resolved deck runs again", check_version_and_log),
    ("smaller: t_end not a multiple of dt", check_t_end_not_multiple),
    ("smaller: SIGINT during the static solve", check_sigint_static),
]


def main():
    global args
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("vfsim")
    ap.add_argument("source_dir")
    ap.add_argument("scratch_dir")
    ap.add_argument("-k", dest="select", default="")
    args = ap.parse_args()
    args.vfsim = os.path.abspath(args.vfsim)
    args.source_dir = os.path.abspath(args.source_dir)
    args.build_dir = os.path.dirname(os.path.dirname(args.vfsim))
    scratch = os.path.abspath(args.scratch_dir)
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    failures, count = [], 0
    for i, (name, fn) in enumerate(CHECKS):
        if args.select and args.select not in name:
            continue
        count += 1
        folder = os.path.join(scratch, f"{i:02d}")
        os.makedirs(folder)
        try:
            fn(folder)
            print(f"ok    {name}")
        except Failure as e:
            failures.append(name)
            print(f"FAIL  {name}\n  {e}")
        except Exception:
            failures.append(name)
            print(f"FAIL  {name}\n{traceback.format_exc()}")
    print(f"\n{count - len(failures)} of {count} trust checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
