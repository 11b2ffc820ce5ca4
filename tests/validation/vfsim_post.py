"""Post-processing shared by the validation and physics checks (Python 3 standard library only).

The recipes follow /work/shared/physics-spec.md §7 (and shared/reference/README.md for the
windows of the reference runs):
  - find_peaks:      local maxima with the semantics of scipy.signal.find_peaks (no filters);
  - f0_from_width:   §7.2, peaks kept if ≥ 0.8·max over the window, f0 = mean of 1/period;
  - amplitude:       §7.3, max − min over the window;
  - contact_metrics: §7.7, closed quotient, mean collision pressure, mean contact length.
Also small helpers to run vfsim and read its outputs, and to print tables.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import time
from typing import Dict, List, Optional, Sequence, Tuple

EXIT_OK, EXIT_INPUT, EXIT_USAGE, EXIT_SOLVER = 0, 1, 2, 3
EXIT_SKIP = 77  # registered as SKIP_RETURN_CODE in CMake


# ---------------------------------------------------------------------------------------------
# Running vfsim

def run_vfsim(vfsim: str, deck: str, out_dir: str, sets: Sequence[str] = (),
              quiet: bool = True, fresh: bool = True) -> Tuple[subprocess.CompletedProcess, float]:
    """`vfsim run DECK -o OUT_DIR --set k=v ...`; returns (completed process, wall seconds).
    With fresh=True OUT_DIR is removed first, so no stale file can pass for a result."""
    if fresh and os.path.isdir(out_dir):
        shutil.rmtree(out_dir)
    os.makedirs(os.path.dirname(os.path.abspath(out_dir)), exist_ok=True)
    cmd = [vfsim, "run", deck, "-o", out_dir]
    for s in sets:
        cmd += ["--set", s]
    if quiet:
        cmd.append("-q")
    t0 = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    return proc, time.monotonic() - t0


def describe_command(proc: subprocess.CompletedProcess) -> str:
    return " ".join(proc.args) + f"\n  exit {proc.returncode}\n  stderr: {proc.stderr.strip()}"


def read_json(path: str) -> dict:
    with open(path) as f:
        return json.load(f)


def read_csv_columns(path: str) -> Dict[str, List[float]]:
    """A numeric CSV with a header row → {column: [values]}. Raises ValueError on a malformed
    row (wrong field count or a non-number), naming the line."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    header = [h.strip() for h in rows[0]]
    cols: Dict[str, List[float]] = {h: [] for h in header}
    for lineno, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise ValueError(f"{path}:{lineno}: {len(row)} fields, expected {len(header)}")
        for h, v in zip(header, row):
            try:
                x = float(v)
            except ValueError:
                raise ValueError(f"{path}:{lineno}: column {h}: not a number: {v!r}") from None
            if not math.isfinite(x):
                raise ValueError(f"{path}:{lineno}: column {h}: not finite: {v!r}")
            cols[h].append(x)
    return cols


# ---------------------------------------------------------------------------------------------
# Signal post-processing (spec §7)

def find_peaks(x: Sequence[float]) -> List[int]:
    """Indices of the local maxima of x, as scipy.signal.find_peaks without conditions
    (scipy's _local_maxima_1d): a sample strictly larger than its left neighbour, followed by
    a plateau of equal samples (possibly empty) and then a smaller sample; the peak of a
    plateau is its midpoint ⌊(left+right)/2⌋. The first and last samples never qualify."""
    peaks = []
    i, i_max = 1, len(x) - 1
    while i < i_max:
        if x[i - 1] < x[i]:
            i_ahead = i + 1
            while i_ahead < i_max and x[i_ahead] == x[i]:
                i_ahead += 1
            if x[i_ahead] < x[i]:
                peaks.append((i + i_ahead - 1) // 2)
                i = i_ahead
        i += 1
    return peaks


def f0_from_width(gw: Sequence[float], dt: float, rel_height: float = 0.8) -> dict:
    """Spec §7.2 on an already windowed glottal width: peaks ≥ rel_height·max(gw), periods
    T_k = dt·(i_{k+1} − i_k), f0 = mean(1/T_k). Returns f0, its std, the kept peak indices
    (relative to the window) and the period mean/std. NaN if fewer than two peaks."""
    threshold = rel_height * max(gw)
    peaks = [i for i in find_peaks(gw) if gw[i] >= threshold]
    periods = [dt * (b - a) for a, b in zip(peaks, peaks[1:])]
    nan = float("nan")
    if not periods:
        return dict(f0=nan, f0_std=nan, peaks=peaks, period_mean=nan, period_std=nan)
    freqs = [1.0 / T for T in periods]
    return dict(f0=mean(freqs), f0_std=pstdev(freqs), peaks=peaks,
                period_mean=mean(periods), period_std=pstdev(periods))


def amplitude(gw: Sequence[float]) -> float:
    """Spec §7.3 on an already windowed glottal width."""
    return max(gw) - min(gw)


def trapz(y: Sequence[float], t: Sequence[float]) -> float:
    return sum(0.5 * (y[k] + y[k + 1]) * (t[k + 1] - t[k]) for k in range(len(y) - 1))


def contact_metrics(t: Sequence[float], force: Sequence[float],
                    length: Sequence[float]) -> dict:
    """Spec §7.7 on an already windowed series: closed quotient (fraction of samples with
    contact force > 0), p̂_c = [trapz(P)/(t_last − t_first)]/cq with P = F/A_c where F > 0,
    and Ã_c = mean(A_c)/cq. NaN where cq = 0."""
    n = len(t)
    pressure = [f / a if f > 0.0 and a > 0.0 else 0.0 for f, a in zip(force, length)]
    cq = sum(1 for p in pressure if p > 0.0) / n
    nan = float("nan")
    if cq == 0.0:
        return dict(closed_quotient=0.0, collision_pressure_mean_pa=nan,
                    contact_length_mean_m=nan)
    p_mean = trapz(pressure, t) / (t[-1] - t[0]) / cq
    return dict(closed_quotient=cq, collision_pressure_mean_pa=p_mean,
                contact_length_mean_m=mean(length) / cq)


def mean(x: Sequence[float]) -> float:
    return sum(x) / len(x)


def pstdev(x: Sequence[float]) -> float:
    m = mean(x)
    return math.sqrt(sum((v - m) ** 2 for v in x) / len(x))


# ---------------------------------------------------------------------------------------------
# Tables

def print_table(headers: Sequence[str], rows: Sequence[Sequence[object]], title: str = "") -> None:
    """A plain fixed-width table; floats are printed with 6 significant digits."""
    def fmt(v: object) -> str:
        if isinstance(v, bool):
            return "yes" if v else "NO"
        if isinstance(v, float):
            return f"{v:.6g}"
        return str(v)
    cells = [[fmt(v) for v in r] for r in rows]
    widths = [max(len(h), *(len(r[i]) for r in cells)) if cells else len(h)
              for i, h in enumerate(headers)]
    if title:
        print(title)
    print("  ".join(h.ljust(w) for h, w in zip(headers, widths)))
    print("  ".join("-" * w for w in widths))
    for r in cells:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)))
    print()


# ---------------------------------------------------------------------------------------------
# The shared reference data

def locate_shared(source_dir: str) -> Optional[str]:
    """$VFSIM_SHARED_DIR if set, else <source dir>/../shared; None if it lacks the reference."""
    shared = os.environ.get("VFSIM_SHARED_DIR") or os.path.join(source_dir, os.pardir, "shared")
    shared = os.path.abspath(shared)
    if os.path.isfile(os.path.join(shared, "reference", "cases.json")):
        return shared
    return None


def reference_mesh_sets(deck: str, shared: str) -> List[str]:
    """The reference deck finds its mesh as ../shared beside the checkout (a path relative to
    the deck); when $VFSIM_SHARED_DIR points elsewhere, give the mesh by absolute path."""
    if not os.environ.get("VFSIM_SHARED_DIR"):
        return []
    import tomllib
    with open(deck, "rb") as f:
        mesh_name = os.path.basename(tomllib.load(f)["mesh"]["file"])
    return [f"mesh.file={os.path.join(shared, 'meshes', mesh_name)}"]


def missing_shared_exit(what: str, source_dir: str) -> int:
    """The exit status when ../shared is absent: skip (77), but fail when CI=true."""
    where = os.environ.get("VFSIM_SHARED_DIR") or os.path.join(source_dir, os.pardir, "shared")
    print(f"SKIP: {what} needs the reference data in {os.path.abspath(where)}/reference "
          f"(cases.json) and its meshes; not found. Set VFSIM_SHARED_DIR to its location.")
    if os.environ.get("CI") == "true":
        print("FAIL: CI=true, so missing reference data is an error, not a skip.")
        return 1
    return EXIT_SKIP
