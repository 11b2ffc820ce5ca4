#!/usr/bin/python3
"""Runtime robustness of `vfsim run`: the solver-failure policy, checkpoint/restart and
SIGINT/SIGTERM. Python 3 standard library only.

    run_runtime.py VFSIM SOURCE_DIR SCRATCH_DIR [--part failure|restart|all]

VFSIM        the built executable
SOURCE_DIR   the source tree (inputs/decks, inputs/m5)
SCRATCH_DIR  emptied and refilled with one output folder per case

--part failure  [failure] policy = "stop" and "cut_step": a run that cannot be saved (p_sub =
                1e5 Pa on the default deck, inadmissible at step 4) stops with the documented
                message, exit 3 and the results up to the last good step, with or without cuts;
                a run that only needs smaller steps (Newton limited to 2 or 4 iterations at a
                large Δt) fails under "stop" and completes under "cut_step" on the nominal time
                grid; a failure stop writes no checkpoint of its own;
                a cut-step run restarted from its checkpoint ends bitwise as the uninterrupted
                one (jacobian = "exact" and "reuse").
--part restart  the default deck over 0.15 s (12000 steps), --checkpoint-every 500:
                SIGTERM (exact Jacobian) and SIGINT (reused Jacobian) after the first
                checkpoint, SIGTERM (reused Jacobian with contact_update = "woodbury") after
                step 6000, in contact → exit 4, the resume message, committed partial results; the
                printed resume command, killed again with SIGKILL and restarted once more,
                ends with summary.json and timeseries.csv bitwise equal
                to an uninterrupted run's. Restarts with a changed deck, a changed mesh or no
                checkpoint are refused (exit 1) and leave the folder as it was. A new run
                into a folder with an earlier run's results, killed early, leaves none of them
                (no stale "completed" summary beside the new deck).
"""
import argparse
import json
import os
import re
import shlex
import shutil
import signal
import struct
import subprocess
import sys
import time
from typing import Dict, List, Optional, Sequence

EXIT_OK, EXIT_INPUT, EXIT_SOLVER, EXIT_INTERRUPTED = 0, 1, 3, 4
DEFAULT_DECK = "inputs/decks/m5_swelling.toml"
UNSWOLLEN_DECK = "inputs/decks/m5_unswollen.toml"
SHORT = ["time.t_end=0.15"]  # 12000 steps of 1.25e-5 s: long enough that the signal arrives mid-run on an idle machine
SHORT_STEPS = 12000
CHECKPOINT_EVERY = 500
# Steps that only need to be smaller: Δt is 32 × nominal and Newton may take 2 iterations
# (exact Jacobian) or 4 (the reused one converges linearly).
NEEDS_CUTS = ["time.t_end=0.03", "time.dt=4e-4"]
# A failed modified-Newton solve is redone by plain Newton with the same iteration limit, so
# reuse needs cuts exactly where exact Newton does.
NEEDS_CUTS_ITERATIONS = {"exact": 2, "reuse": 2}
# Checkpoint layout (run/checkpoint.hpp): magic, version, byte-order mark, payload size, then
# deck hash, mesh hash, checkpoint interval, step (int64, host order).
CHECKPOINT_STEP_OFFSET = 8 + 4 + 4 + 8 + 8 + 8 + 8

args = None  # parsed command line


class Checks:
    def __init__(self) -> None:
        self.failed: List[str] = []

    def __call__(self, ok: bool, what: str) -> bool:
        print(f"  {'ok  ' if ok else 'FAIL'} {what}", flush=True)
        if not ok:
            self.failed.append(what)
        return ok


check = Checks()


# ---------------------------------------------------------------------------------------------
# Running vfsim

def deck(rel: str) -> str:
    return os.path.join(args.source_dir, rel)


def out(name: str, fresh: bool = True) -> str:
    path = os.path.join(args.scratch_dir, name)
    if fresh and os.path.isdir(path):
        shutil.rmtree(path)
    return path


def command(deck_path: str, out_dir: str, sets: Sequence[str], extra: Sequence[str] = ()) -> List[str]:
    cmd = [args.vfsim, "run", deck_path, "-o", out_dir, "-q"]
    for s in sets:
        cmd += ["--set", s]
    return cmd + list(extra)


def run(cmd: List[str]) -> subprocess.CompletedProcess:
    t0 = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    print(f"$ {shlex.join(cmd)}\n  exit {proc.returncode} after {time.monotonic() - t0:.2f} s", flush=True)
    for line in proc.stderr.strip().splitlines()[-3:]:
        print(f"  stderr: {line[:300]}")
    return proc


def read(path: str) -> bytes:
    with open(path, "rb") as f:
        return f.read()


def summary(out_dir: str) -> dict:
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)


def series(out_dir: str) -> Dict[str, List[float]]:
    lines = read(os.path.join(out_dir, "timeseries.csv")).decode().splitlines()
    header = lines[0].split(",")
    cols: Dict[str, List[float]] = {h: [] for h in header}
    for line in lines[1:]:
        for h, v in zip(header, line.split(",")):
            cols[h].append(float(v))
    return cols


def t_column_text(out_dir: str) -> List[str]:
    return [line.split(",", 1)[0] for line in read(os.path.join(out_dir, "timeseries.csv")).decode().splitlines()[1:]]


def checkpoint_step(out_dir: str) -> Optional[int]:
    try:
        with open(os.path.join(out_dir, "checkpoint.bin"), "rb") as f:
            raw = f.read(CHECKPOINT_STEP_OFFSET + 8)
    except FileNotFoundError:
        return None
    if len(raw) < CHECKPOINT_STEP_OFFSET + 8 or raw[:8] != b"VFSIMCKP":
        return None
    return struct.unpack_from("=q", raw, CHECKPOINT_STEP_OFFSET)[0]


def same_results(ref_dir: str, got_dir: str, what: str) -> None:
    """summary.json and timeseries.csv bytes (measured times are in timing.json)."""
    a, b = summary(ref_dir), summary(got_dir)
    diff = {k: (a.get(k), b.get(k)) for k in set(a) | set(b) if a.get(k) != b.get(k)}
    check(not diff, f"{what}: summary.json has the same keys and values as the uninterrupted run"
          + (f" (differences: {diff})" if diff else ""))
    check(read(os.path.join(ref_dir, "summary.json")) == read(os.path.join(got_dir, "summary.json")),
          f"{what}: summary.json is byte for byte the uninterrupted run's")
    ts_a, ts_b = read(os.path.join(ref_dir, "timeseries.csv")), read(os.path.join(got_dir, "timeseries.csv"))
    first = next((i for i, (x, y) in enumerate(zip(ts_a, ts_b)) if x != y), min(len(ts_a), len(ts_b)))
    check(ts_a == ts_b, f"{what}: timeseries.csv is bitwise the uninterrupted run's ({len(ts_b)} bytes"
          + ("" if ts_a == ts_b else f"; first difference at byte {first} of {len(ts_a)}") + ")")
    check(read(os.path.join(ref_dir, "fields.pvd")) == read(os.path.join(got_dir, "fields.pvd")),
          f"{what}: fields.pvd lists the same steps")


def committed_partial_result(out_dir: str, steps: int, what: str) -> None:
    check(os.path.isfile(os.path.join(out_dir, "timeseries.csv")), f"{what}: timeseries.csv is committed")
    check(not os.path.exists(os.path.join(out_dir, "timeseries.csv.partial")), f"{what}: no .partial left")
    raw = read(os.path.join(out_dir, "timeseries.csv"))
    rows = raw.count(b"\n") - 1
    check(raw.endswith(b"\n") and rows == steps + 1,
          f"{what}: timeseries.csv holds the {steps + 1} levels 0..{steps} ({rows} rows)")


# ---------------------------------------------------------------------------------------------
# (a) solver failure policies

FAILED_STEP_RE = (r"^vfsim: Newton failed in step (\d+) \(t = ([0-9.e+-]+) s\): (.+); "
                  r"residual history \(N/m\): ([0-9.e+-]+(?:, [0-9.e+-]+)*)\. "
                  r"Results up to t = ([0-9.e+-]+) s are written\.$")


def failed_line(proc: subprocess.CompletedProcess) -> Optional[re.Match]:
    for line in proc.stderr.splitlines():
        m = re.match(FAILED_STEP_RE, line)
        if m:
            return m
    return None


def part_failure() -> None:
    print("== (a) solver failure: p_sub = 1e5 Pa on the default deck fails at step 4")
    blow_up = ["time.t_end=0.001", "flow.p_sub=1e5"]
    stop_dir = out("fail_stop")
    proc = run(command(deck(DEFAULT_DECK), stop_dir, blow_up))
    check(proc.returncode == EXIT_SOLVER, f'policy "stop": exit 3 (got {proc.returncode})')
    m = failed_line(proc)
    if check(m is not None, 'policy "stop": "Newton failed in step N (t = … s): …; residual history (N/m): …"'):
        check(m.group(1) == "4" and m.group(2) == "5e-05", f"step 4 at t = 5e-05 s (got {m.group(1)}, {m.group(2)})")
        check("inadmissible" in m.group(3) and "step cut" not in m.group(3),
              f"the reason is the inadmissible state, without cuts: {m.group(3)!r}")
        check(m.group(5) == "3.75e-05", f"results up to t = 3.75e-05 s (got {m.group(5)})")
    s = summary(stop_dir)
    check(s.get("status") == "failed" and s.get("steps") == 3 and s.get("cut_steps") == 0
          and s.get("newton_failures") == 1,
          f"summary: failed after 3 steps, no cuts ({s.get('status')}, {s.get('steps')}, {s.get('cut_steps')})")
    check(m is not None and s.get("failure") == m.group(0)[len("vfsim: "):], "summary failure = the message")
    committed_partial_result(stop_dir, 3, 'policy "stop"')
    check(not os.path.exists(os.path.join(stop_dir, "checkpoint.bin")), "no checkpoint without --checkpoint-every")

    for max_cuts, sub_dt in ((4, "7.8125e-07"), (2, "3.125e-06")):
        what = f'policy "cut_step", max_cuts = {max_cuts}'
        cut_dir = out(f"fail_cut{max_cuts}")
        proc = run(command(deck(DEFAULT_DECK), cut_dir,
                           blow_up + ["failure.policy=cut_step", f"failure.max_cuts={max_cuts}"]))
        check(proc.returncode == EXIT_SOLVER, f"{what}: exit 3 (got {proc.returncode})")
        m = failed_line(proc)
        if check(m is not None, f"{what}: the same message format"):
            check(m.group(1) == "4" and m.group(2) == "5e-05", f"{what}: step 4 at t = 5e-05 s")
            check("inadmissible" in m.group(3) and f"(after {max_cuts} step cuts, in the sub-step of {sub_dt} s"
                  in m.group(3), f"{what}: says it failed after {max_cuts} cuts at Δt = {sub_dt} s: {m.group(3)!r}")
            check(m.group(5) == "3.75e-05", f"{what}: results up to t = 3.75e-05 s (the last good step)")
        s = summary(cut_dir)
        check(s.get("status") == "failed" and s.get("steps") == 3 and s.get("cut_steps") == 0,
              f"{what}: summary failed after 3 steps")
        committed_partial_result(cut_dir, 3, what)
        check(read(os.path.join(cut_dir, "timeseries.csv")) == read(os.path.join(stop_dir, "timeseries.csv")),
              f"{what}: the good steps are bitwise those of the stop policy (no sub-step leaked in)")

    print("== (a) a failing run with checkpoints: a restart from the last one meets the same failure")
    what = 'policy "cut_step", --checkpoint-every 2'
    cut_dir = out("fail_cut_checkpoint")
    sets = blow_up + ["failure.policy=cut_step"]
    proc = run(command(deck(DEFAULT_DECK), cut_dir, sets, ["--checkpoint-every", "2"]))
    first = failed_line(proc)
    check(proc.returncode == EXIT_SOLVER and first is not None, f"{what}: exit 3 with the failure message")
    check(checkpoint_step(cut_dir) == 2,
          f"{what}: the failure stop keeps the last periodic checkpoint, step 2 ({checkpoint_step(cut_dir)})")
    ref_dir = out("fail_cut_checkpoint_ref")
    shutil.copytree(cut_dir, ref_dir)
    proc = run(command(deck(DEFAULT_DECK), cut_dir, sets, ["--restart"]))
    again = failed_line(proc)
    check(proc.returncode == EXIT_SOLVER and again is not None and first is not None
          and again.group(0) == first.group(0), f"{what}: the restart fails in the same way, same message")
    same_results(ref_dir, cut_dir, f"{what}, restarted at step 2")

    print("== (a) a run that only needs smaller steps: m5_unswollen, dt = 4e-4 s, 2 Newton iterations")
    stop_dir = out("cut_needed_stop")
    proc = run(command(deck(UNSWOLLEN_DECK), stop_dir, NEEDS_CUTS + ["newton.max_iterations=2"]))
    m = failed_line(proc)
    check(proc.returncode == EXIT_SOLVER and m is not None and m.group(1) == "2"
          and "no convergence in 2 iterations" in m.group(3),
          f'policy "stop": exit 3 in step 2, "no convergence in 2 iterations" (exit {proc.returncode})')

    for mode in ("exact", "reuse"):
        what = f'policy "cut_step", jacobian = "{mode}"'
        sets = NEEDS_CUTS + [f"newton.max_iterations={NEEDS_CUTS_ITERATIONS[mode]}", f"newton.jacobian={mode}",
                             "failure.policy=cut_step"]
        cut_dir = out(f"cut_needed_{mode}")
        proc = run(command(deck(UNSWOLLEN_DECK), cut_dir, sets, ["--checkpoint-every", "20"]))
        check(proc.returncode == EXIT_OK, f"{what}: completes (exit {proc.returncode})")
        s = summary(cut_dir)
        cuts = re.findall(r"^vfsim: step (\d+) \(t = \S+ s\) was cut to depth (\d+) \(smallest sub-step \S+ s\) "
                          r"after: .+$", proc.stderr, re.M)
        check(s.get("status") == "completed" and s.get("steps") == 75, f"{what}: 75 steps completed")
        check(s.get("cut_steps", 0) > 0 and s.get("cut_steps") == len(cuts),
              f"{what}: summary cut_steps = {s.get('cut_steps')} = the {len(cuts)} log lines naming step and depth")
        check(all(1 <= int(d) <= 4 for _, d in cuts), f"{what}: every depth within max_cuts = 4")
        log = read(os.path.join(cut_dir, "run.log")).decode()
        check(len(re.findall(r"was cut to depth", log)) == len(cuts), f"{what}: run.log has the cut lines too")
        # The stored levels are those of the nominal grid: t_{n+1} = t_n + Δt, as the kernel adds.
        t, expected = 0.0, []
        for _ in range(76):
            expected.append(f"{t:.10e}")
            t += 4e-4
        check(t_column_text(cut_dir) == expected, f"{what}: t_s is the nominal grid 0, Δt, 2Δt, … bit for bit")
        ts = series(cut_dir)
        check(sum(ts["newton_iterations"]) == s.get("newton_iterations_total"),
              f"{what}: per-step iterations (failed attempts included) add up to the total")
        # The last checkpoint is at step 60: a restart redoes steps 61…75 and must end the same.
        check(checkpoint_step(cut_dir) == 60, f"{what}: the last checkpoint is at step 60 ({checkpoint_step(cut_dir)})")
        ref_dir = out(f"cut_needed_{mode}_ref")
        shutil.copytree(cut_dir, ref_dir)
        proc = run(command(deck(UNSWOLLEN_DECK), cut_dir, sets, ["--restart"]))
        check(proc.returncode == EXIT_OK and "restarted from" in proc.stderr and "at step 60" in proc.stderr,
              f"{what}: restart from step 60 completes (exit {proc.returncode})")
        same_results(ref_dir, cut_dir, f"{what}, restarted at step 60")


# ---------------------------------------------------------------------------------------------
# (b), (c) interrupt and restart

def interrupt(cmd: List[str], out_dir: str, sig: int, *, after_step: int):
    """Start cmd, wait until its checkpoint is past after_step, send sig; returns (exit status,
    stderr). Progress, not wall time: a wait in seconds let a faster build run so far that the
    resumed run's next checkpoint was its last step, and SIGKILL came after the commit."""
    t0 = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    print(f"$ {shlex.join(cmd)} &", flush=True)
    while proc.poll() is None:
        step = checkpoint_step(out_dir)
        if step is not None and step > after_step:
            break
        if time.monotonic() - t0 > 240:
            break
        time.sleep(0.02)
    sent = proc.poll() is None
    if sent:
        proc.send_signal(sig)
    _, err = proc.communicate(timeout=240)
    name = signal.Signals(sig).name
    print(f"  {name} {'sent' if sent else 'NOT sent (the run had ended)'} after "
          f"{time.monotonic() - t0:.2f} s; exit {proc.returncode}", flush=True)
    for line in err.strip().splitlines()[-2:]:
        print(f"  stderr: {line[:300]}")
    check(sent, f"{name} reached the run before it ended")
    return proc.returncode, err


RESUME_RE = r"^vfsim: interrupted at step (\d+) \(t = ([0-9.e+-]+) s\); resume with: (vfsim run .+ --restart)$"


def interrupted_cleanly(rc: int, err: str, out_dir: str, name: str) -> Optional[List[str]]:
    """Checks of an interrupted run; returns the resume command (argv) it printed."""
    check(rc == EXIT_INTERRUPTED, f"{name}: exit 4 (got {rc})")
    lines = [line for line in err.splitlines() if line.startswith("vfsim: interrupted")]
    m = re.match(RESUME_RE, lines[-1]) if lines else None
    if not check(len(lines) == 1 and m is not None,
                 f'{name}: one line "vfsim: interrupted at step N (t = … s); resume with: vfsim run DECK -o DIR '
                 f'--restart" ({lines})'):
        return None
    step = int(m.group(1))
    s = summary(out_dir)
    check(s.get("status") == "interrupted" and s.get("steps") == step,
          f"{name}: summary status interrupted at step {step} ({s.get('status')}, {s.get('steps')})")
    check(s.get("interrupted_by") == name, f"{name}: summary interrupted_by = {s.get('interrupted_by')}")
    committed_partial_result(out_dir, step, name)
    check(checkpoint_step(out_dir) == step, f"{name}: checkpoint.bin is at step {step} ({checkpoint_step(out_dir)})")
    resume = shlex.split(m.group(3))
    check(out_dir in resume and "--set" in resume and SHORT[0] in resume,
          f"{name}: the resume command names the folder and the --set options: {m.group(3)}")
    return [args.vfsim] + resume[1:] + ["-q"]


def part_restart() -> None:
    # The default deck reuses the Jacobian, so the exact mode has to ask for it.
    # "woodbury": the reused Jacobian with the contact correction (its slopes travel in the
    # checkpoint) and the reference Newton test; interrupted in the closed phases (contact from
    # step 4712 on), where the correction has state: with the default refresh ratio its
    # factorisations are at the impacts, so the slopes at J₀ are not zero there.
    sets_of = {"exact": SHORT + ["newton.jacobian=exact"], "reuse": SHORT + ["newton.jacobian=reuse"],
               "woodbury": SHORT + ["newton.jacobian=reuse", 'newton.contact_update="woodbury"',
                                    'newton.convergence="reference"']}
    first_signal_after = {"exact": 0, "reuse": 0, "woodbury": 6000}  # the step the first signal waits for
    refs = {}
    for mode, sets in sets_of.items():
        print(f"== reference: the default deck over 0.15 s, jacobian = {mode}, uninterrupted, no checkpoints")
        refs[mode] = out(f"ref_{mode}")
        proc = run(command(deck(DEFAULT_DECK), refs[mode], sets))
        check(proc.returncode == EXIT_OK and summary(refs[mode]).get("steps") == SHORT_STEPS,
              f"reference ({mode}) completes {SHORT_STEPS} steps")

    for mode, sig in (("exact", signal.SIGTERM), ("reuse", signal.SIGINT), ("woodbury", signal.SIGTERM)):
        name = signal.Signals(sig).name
        print(f"== (b/c) {name}, jacobian = {mode}: interrupt, resume, SIGKILL, resume again")
        work = out(f"interrupt_{mode}")
        rc, err = interrupt(command(deck(DEFAULT_DECK), work, sets_of[mode], ["--checkpoint-every",
                                                                               str(CHECKPOINT_EVERY)]),
                            work, sig, after_step=first_signal_after[mode])
        resume = interrupted_cleanly(rc, err, work, name)
        if resume is None:
            continue
        stopped_at = checkpoint_step(work)
        # The printed command continues; kill it hard after it wrote a checkpoint of its own
        # (the interval of the first run goes on), so the next restart reads the .partial file.
        rc, err = interrupt(resume, work, signal.SIGKILL, after_step=stopped_at)
        check(rc == -signal.SIGKILL, f"the resumed run is killed (exit {rc})")
        check("restarted from" in err, "the resumed run says where it restarted")
        check(os.path.exists(os.path.join(work, "timeseries.csv.partial")), "SIGKILL leaves timeseries.csv.partial")
        proc = run(resume)
        check(proc.returncode == EXIT_OK, f"the second resume completes (exit {proc.returncode})")
        same_results(refs[mode], work, f"{name} + SIGKILL, jacobian = {mode}")
        log = read(os.path.join(work, "run.log")).decode()
        check(log.count("restarted from") == 2 and "interrupted at step" in log,
              "run.log keeps the whole history: the interrupt and both restarts")

    print("== a new run into a folder with an earlier run's results, killed early")
    work = out("stale_results")
    proc = run(command(deck(DEFAULT_DECK), work, ["time.t_end=0.01", "output.fields_every=100"]))
    check(proc.returncode == EXIT_OK and os.path.exists(os.path.join(work, "fields", "step_000100.vtu")),
          "test set-up: a completed short run with fields every 100 steps")
    rc, _ = interrupt(command(deck(DEFAULT_DECK), work, SHORT, ["--checkpoint-every", "40"]), work, signal.SIGKILL,
                      after_step=0)
    left = sorted(os.listdir(work))
    check(rc == -signal.SIGKILL and "summary.json" not in left and "timeseries.csv" not in left and
          "timing.json" not in left, f"no summary.json, timeseries.csv or timing.json of the earlier run is left: {left}")
    check(not os.path.exists(os.path.join(work, "fields", "step_000100.vtu")),
          "the earlier run's field files are gone (fields/step_000100.vtu)")

    print("== refused restarts")
    work = os.path.join(args.scratch_dir, "interrupt_exact")
    before = {f: read(os.path.join(work, f)) for f in ("summary.json", "timeseries.csv", "checkpoint.bin")}
    proc = run(command(deck(DEFAULT_DECK), work, SHORT + ["flow.p_sub=310"], ["--restart"]))
    check(proc.returncode == EXIT_INPUT and "resolved deck differs" in proc.stderr,
          f"a changed deck (--set flow.p_sub=310) is refused with exit 1, naming the deck (exit {proc.returncode})")
    check(all(read(os.path.join(work, f)) == b for f, b in before.items()), "the refused restart changed no file")

    mesh_copy = os.path.join(args.scratch_dir, "mesh_copy.msh")
    shutil.copyfile(os.path.join(args.source_dir, "inputs/m5/m5_ga3_cl0.50.msh"), mesh_copy)
    mesh_sets = ["time.t_end=0.001", f"mesh.file={mesh_copy}"]
    work = out("mesh_changed")
    proc = run(command(deck(DEFAULT_DECK), work, mesh_sets, ["--checkpoint-every", "40"]))
    check(proc.returncode == EXIT_OK and checkpoint_step(work) == 80, "a short run with a checkpoint at step 80")
    text = read(mesh_copy).decode()
    moved = re.sub(r"^14 0\.0007316795273030722 ", "14 0.00073168 ", text, count=1, flags=re.M)
    check(moved != text, "test set-up: one node of the mesh copy moved")
    with open(mesh_copy, "w") as f:
        f.write(moved)
    proc = run(command(deck(DEFAULT_DECK), work, mesh_sets, ["--restart"]))
    check(proc.returncode == EXIT_INPUT and "the mesh differs" in proc.stderr and "resolved deck" not in proc.stderr,
          f"a changed mesh is refused with exit 1, naming the mesh only (exit {proc.returncode})")

    work = out("no_checkpoint")
    proc = run(command(deck(DEFAULT_DECK), work, SHORT, ["--restart"]))
    check(proc.returncode == EXIT_INPUT and "no checkpoint" in proc.stderr,
          f"a restart without a checkpoint is refused with exit 1 (exit {proc.returncode})")


def main() -> int:
    global args
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("vfsim")
    ap.add_argument("source_dir")
    ap.add_argument("scratch_dir")
    ap.add_argument("--part", choices=("failure", "restart", "all"), default="all")
    args = ap.parse_args()
    args.vfsim = os.path.abspath(args.vfsim)
    args.scratch_dir = os.path.abspath(os.path.join(args.scratch_dir, args.part))
    if os.path.isdir(args.scratch_dir):
        shutil.rmtree(args.scratch_dir)
    os.makedirs(args.scratch_dir)
    t0 = time.monotonic()
    if args.part in ("failure", "all"):
        part_failure()
    if args.part in ("restart", "all"):
        part_restart()
    print(f"\n{len(check.failed)} failed check(s) in {time.monotonic() - t0:.1f} s")
    for f in check.failed:
        print(f"  FAIL {f}")
    return 1 if check.failed else 0


if __name__ == "__main__":
    sys.exit(main())
