#!/usr/bin/python3
"""A stateful, chained coupling through restarts, interrupts and a cut step (kernel 2).

    check_stateful_coupling.py VFSIM DECK PLUGIN_DIR SCRATCH_DIR

DECK is tests/coupling/lagged_tract.toml: a Bernoulli flow whose p_sup is the signal
lag_pressure_pa of the test coupling test_lag_pressure (PLUGIN_DIR), which lags the flow's
own flow rate: y_{n+1} = y_n + (dt/tau)(k q_{n+1} - y_n). Checks:

1. reference: the run completes; lag_pressure_pa follows the recurrence at every step from the
   recorded q (1e-9 relative: the CSV has 11 significant digits), so the state advanced once
   per level, and the flow's p_sup is the lag (the run differs from one with p_sup = 0);
2. restart: the same run with --checkpoint-every 500, then --restart from its last checkpoint
   (step 1500): summary.json and timeseries.csv byte for byte those of the reference;
3. interrupt: SIGTERM once the first checkpoint exists (exit 4), then --restart: byte for byte;
4. cut step: fail_at_step = 400 makes the lag's first evaluation of level 400 fail after it
   wrote its trial state; the step is cut (cut_steps = 1), the run completes, and the
   recurrence still holds at every level (a committed or undiscarded failed trial would
   advance y twice at level 400).
Python 3 standard library only.
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

VFSIM, DECK, PLUGIN_DIR, SCRATCH = sys.argv[1:5]
DT, TAU, K = 1.25e-5, 1e-3, 2e3
failed = []


def check(ok, what):
    print(f"  {'ok  ' if ok else 'FAIL'} {what}", flush=True)
    if not ok:
        failed.append(what)
    return ok


def env():
    e = dict(os.environ)
    e["VFSIM_PLUGIN_PATH"] = PLUGIN_DIR
    return e


def command(out, sets=(), extra=()):
    cmd = [VFSIM, "run", DECK, "-o", out, "-q"]
    for s in sets:
        cmd += ["--set", s]
    return cmd + list(extra)


def run(out, sets=(), extra=(), fresh=True):
    if fresh and os.path.isdir(out):
        shutil.rmtree(out)
    return subprocess.run(command(out, sets, extra), capture_output=True, text=True, env=env(), timeout=600)


def read(out, name):
    with open(os.path.join(out, name), "rb") as f:
        return f.read()


def columns(out):
    with open(os.path.join(out, "timeseries.csv")) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    return {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(head)}


def recurrence_error(out):
    """max over levels of |y_{n+1} - (y_n + dt/tau (k q_{n+1} - y_n))| / max|y|."""
    c = columns(out)
    y, q = c["lag_pressure_pa"], c["flow_rate_m2_s"]
    scale = max(abs(v) for v in y)
    worst = 0.0
    for n in range(len(y) - 1):
        expect = y[n] + DT / TAU * (K * q[n + 1] - y[n])
        worst = max(worst, abs(y[n + 1] - expect) / scale)
    return worst, scale, len(y)


def main():
    os.makedirs(SCRATCH, exist_ok=True)
    ref = os.path.join(SCRATCH, "reference")
    p = run(ref)
    if not check(p.returncode == 0, f"the chained run completes (exit {p.returncode}) {p.stderr[-400:]}"):
        return 1
    worst, scale, n = recurrence_error(ref)
    check(scale > 1.0, f"the lag carries a pressure (max |y| = {scale:.3g} Pa)")
    check(worst < 1e-9, f"y follows its recurrence at all {n} levels (max error {worst:.2e} of max|y|)")
    alone = os.path.join(SCRATCH, "no_feedback")
    p = run(alone, ["flow.0.p_sup_from=\"\""])
    check(p.returncode == 0 and read(alone, "timeseries.csv") != read(ref, "timeseries.csv"),
          "the flow's p_sup is the lag: the run with the constant p_sup = 0 differs")

    rs = os.path.join(SCRATCH, "restart")
    p = run(rs, extra=["--checkpoint-every", "500"])
    check(p.returncode == 0, f"a run with --checkpoint-every 500 completes (exit {p.returncode})")
    p = run(rs, extra=["--restart"], fresh=False)
    check(p.returncode == 0 and "restarted from" in p.stderr and "step 1500" in p.stderr,
          f"--restart continues from the checkpoint of step 1500 (exit {p.returncode})")
    for f in ("summary.json", "timeseries.csv"):
        check(read(rs, f) == read(ref, f), f"restarted: {f} byte for byte the uninterrupted run's")

    it = os.path.join(SCRATCH, "interrupted")
    if os.path.isdir(it):
        shutil.rmtree(it)
    proc = subprocess.Popen(command(it, extra=["--checkpoint-every", "200"]), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env())
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None and not os.path.exists(os.path.join(it, "checkpoint.bin")):
        time.sleep(0.005)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=300)
    if proc.returncode == 4:
        check("resume with:" in err, "SIGTERM: exit 4 with the resume command")
        p = run(it, extra=["--restart"], fresh=False)
        check(p.returncode == 0, f"the interrupted run resumes (exit {p.returncode})")
    else:
        check(proc.returncode == 0, f"the run finished before the signal (exit {proc.returncode}); no interrupt tested")
    for f in ("summary.json", "timeseries.csv"):
        check(read(it, f) == read(ref, f), f"interrupted and resumed: {f} byte for byte the uninterrupted run's")

    cut = os.path.join(SCRATCH, "cut")
    p = run(cut, ["flow.1.fail_at_step=400"])
    check(p.returncode == 0, f"a coupling failure at level 400 is rescued by a cut step (exit {p.returncode})")
    if p.returncode == 0:
        s = json.loads(read(cut, "summary.json"))
        check(s.get("cut_steps") == 1, f"summary cut_steps = 1 (got {s.get('cut_steps')})")
        with open(os.path.join(cut, "run.log")) as f:
            log = f.read()
        check("step 400" in log and "test_lag_pressure" in log, "run.log names the cut step and the coupling")
        worst, _, n = recurrence_error(cut)
        check(worst < 1e-9, f"after the cut the lag still advanced once per level ({n} levels, max error {worst:.2e})")

    print(f"{'FAIL' if failed else 'PASS'}: {len(failed)} check(s) failed" if failed else "PASS: all checks")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
