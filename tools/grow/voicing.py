"""One voicing run V(v, x) of a growth study (physics-spec-3d-growth.md B3) as a child `vfsim run`.

The run goes into its own folder RUN/, as `vfsim run` writes it (nothing else in it), with
RUN.json beside it naming the deck and the --set overrides it ran with, and RUN.log holding
the child's stdout and stderr. Resume comes from the run folder:
  * summary.json says "completed" and voicing.json holds the same deck and overrides: the run is
    done and its results are read (nothing runs);
  * a checkpoint.bin is there (an interrupted or killed run): `vfsim run --restart` continues it,
    bitwise equal to an uninterrupted run (README "Failed steps, checkpoints, interrupts");
  * otherwise it runs from the start.
The child runs in its own session (a Ctrl-C reaches the driver only, which passes it on once,
so the child finishes its step and writes a checkpoint) and dies with the driver (PDEATHSIG).
Its stderr progress lines ("vfsim: step … ETA …") are shown with the driver's prefix; its
stdout and stderr go to RUN.log.
"""

import ctypes
import json
import os
import signal
import subprocess
import sys
import time

PR_SET_PDEATHSIG = 1


class Interrupted(Exception):
    """The driver got SIGINT/SIGTERM while a voicing run was running (the run saved a checkpoint)."""


class RunFailed(Exception):
    pass


class SignalState:
    """The signals the driver got; the running child, to pass them on."""

    def __init__(self):
        self.count = 0
        self.child = None

    def install(self):
        for s in (signal.SIGINT, signal.SIGTERM):
            signal.signal(s, self._handler)

    def _handler(self, signum, _frame):
        self.count += 1
        self.signum = signum
        if self.child is not None and self.child.poll() is None:
            # First signal: the run finishes its step and checkpoints; second: it ends at once.
            self.child.send_signal(signal.SIGINT if self.count == 1 else signal.SIGKILL)


def _die_with_parent():
    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    except OSError:
        pass


def read_summary(folder):
    try:
        with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _same_request(folder, request):
    try:
        with open(folder + ".json", encoding="utf-8") as f:
            return json.load(f) == request
    except (OSError, ValueError):
        return False


def run_voicing(vfsim, deck, overrides, folder, label, signals, checkpoint_every):
    """The summary.json (dict) of the completed run in `folder`, running or resuming it first.

    Raises Interrupted when a signal stopped it, RunFailed when the run failed."""
    request = {"deck": os.path.abspath(deck), "set": list(overrides)}
    summary = read_summary(folder)
    if summary and summary.get("status") == "completed" and _same_request(folder, request):
        return summary
    if signals.count:  # a signal between two runs: start no other
        raise Interrupted()
    os.makedirs(folder, exist_ok=True)
    restart = os.path.exists(os.path.join(folder, "checkpoint.bin")) and _same_request(folder, request)
    if not restart:
        for name in (os.path.join(folder, "summary.json"), folder + ".json"):
            try:
                os.remove(name)
            except FileNotFoundError:
                pass
    with open(folder + ".json", "w", encoding="utf-8") as f:
        json.dump(request, f, indent=1)
        f.write("\n")
    status = _child(vfsim, deck, overrides, folder, label, signals, checkpoint_every, restart)
    if status == 1 and restart and signals.count == 0:
        # A checkpoint the kernel refuses (e.g. written by another build): start the run again.
        os.remove(os.path.join(folder, "checkpoint.bin"))
        status = _child(vfsim, deck, overrides, folder, label, signals, checkpoint_every, False)
    if signals.count:
        raise Interrupted()
    summary = read_summary(folder)
    if status != 0 or not summary or summary.get("status") != "completed":
        why = (summary or {}).get("failure", (summary or {}).get("reason", ""))
        raise RunFailed(f"the voicing run {folder} ended with exit status {status} {why} (see {folder}.log)")
    return summary


def _child(vfsim, deck, overrides, folder, label, signals, checkpoint_every, restart):
    args = [vfsim, "run", deck, "-o", folder, "--checkpoint-every", str(checkpoint_every)]
    for o in overrides:
        args += ["--set", o]
    if restart:
        args.append("--restart")
    start = time.monotonic()
    with open(folder + ".log", "ab") as log:
        p = subprocess.Popen(
            args, stdout=log, stderr=subprocess.PIPE, start_new_session=True, preexec_fn=_die_with_parent
        )
        signals.child = p
        for raw in p.stderr:
            log.write(raw)
            line = raw.decode("utf-8", "replace").rstrip()
            if line.startswith("vfsim: step "):
                print(f"{label}  {line[len('vfsim: '):]}", file=sys.stderr, flush=True)
            elif line.startswith("vfsim: error") or line.startswith("vfsim: interrupted"):
                print(f"{label}  {line}", file=sys.stderr, flush=True)
        status = p.wait()
        signals.child = None
    what = "resumed and finished" if restart else "finished"
    if status == 0:
        print(f"{label}  {what} in {time.monotonic() - start:.1f} s", file=sys.stderr, flush=True)
    return status
