#!/usr/bin/env python3
"""vfsim plot: the figures of the swelling paper from `vfsim sweep` folders.

    vfsim plot DIR [DIR...] [-o OUT]        (runs /usr/bin/python3 -I plot_study.py DIR... -o OUT)

A sweep folder holds study.csv (one row per case: `case`, `variant`, the grid keys such as
`params.v`, `params.m_slope`, `mesh.file`, `time.dt`, then `status` and the summary keys) and
cases/<case>/ (each a `vfsim run` output: summary.json, timeseries.csv, static_surface.csv,
deck.resolved.toml). A value missing from study.csv is taken from the case's summary.json, and
v, m_slope, dt and the mesh from the case's deck.resolved.toml when no grid key holds them.

The folders are sorted by what they contain:
  * the main grid (v × m_slope, variant "" / "all"): Figs. 2, 3, 4, 6, 8, 10;
  * the isolation study (variants no_mass_change, no_gap_change, geometry_only): Fig. 11, with
    "all effects" and "no stiffness change" taken from the grid at m_slope = -0.8 and 0;
  * an independence study (grid keys mesh.file and/or time.dt): Fig. 12;
  * a sweep of `vfsim onset` (study `command = "onset"`, grid v × m_slope): fig_onset.png, the
    onset pressure onset_pressure_pa and frequency onset_frequency_hz against v, one line per
    m_slope (a case without an onset in its range has no point).
A `vfsim grow` folder (growth.csv, steps/NNN/) gets the figures of plot_growth.py instead.
A study of the 3D model (its cases' summaries have `flow_strips`: one Bernoulli strip per node
plane) gives the same figures from its per-case summaries, titled "3D model", with volumes
(mm³) for the cover (Fig. 3) and contact areas (mm²) for the contact extent (Fig. 10); Fig. 2
(the outline of one section) is left to ParaView (fields/step_000000.vtu). 2D and 3D studies
go to separate `vfsim plot` calls (given together, the first grid case's model is used).
Output in OUT (default: the first DIR/figures): fig*.png and trends.md (paper §9 trends checked
against the data). A figure whose data are absent is skipped with a printed note; a panel whose
column is missing or NaN shows a note in place of the curves.

Only the standard library, numpy and matplotlib (Debian: python3-matplotlib) are used.
Exit status: 0 success, 1 input error (no usable data, matplotlib missing), 2 usage error.
"""

import argparse
import csv
import json
import math
import os
import sys

PROG = "vfsim plot"
NOMINAL_M = -0.8
V_NOMINAL = 1.3
DT_COARSEST = 5e-5  # s: Δt refinement factor = 5e-5/Δt (paper Appendix B)

GRID_VARIANTS = {"", "all", "all_effects", "none", "default", "base", "baseline", "nominal", "reference", "grid"}
ISOLATION = ("no_mass_change", "no_gap_change", "geometry_only")
ALIASES = {
    "const_mass": "no_mass_change",
    "no_mass": "no_mass_change",
    "const_pregap": "no_gap_change",
    "no_gap": "no_gap_change",
    "const_mass_pregap": "geometry_only",
    "geometry": "geometry_only",
    "no_stiffness": "no_stiffness_change",
    "no_stiffness_change": "no_stiffness_change",
}
# Keys of the static swollen state: still valid when the transient of a case failed.
STATIC_KEYS = {
    "cover_area_ref_m2", "cover_area_swollen_m2", "body_area_ref_m2", "body_area_swollen_m2",
    "total_area_ref_m2", "total_area_swollen_m2", "prephonatory_gap_m", "y_mid_m", "y_contact_m",
    "area_lower_bound_m",
}
OK_STATUS = {"", "completed", "complete", "ok", "success", "succeeded", "done", "converged"}
# Cases the sweep has not finished: a summary.json in their folder may be left from another run.
UNFINISHED_STATUS = {"pending", "running", "interrupted"}

NAN = float("nan")
_notes = []


def note(msg):
    _notes.append(msg)
    print(f"{PROG}: {msg}", flush=True)


def fail(msg, code=1):
    print(f"{PROG}: error: {msg}", file=sys.stderr, flush=True)
    sys.exit(code)


def num(s):
    """float of a CSV/JSON cell; NaN for empty, null, text."""
    if s is None or isinstance(s, bool):
        return NAN
    if isinstance(s, (int, float)):
        return float(s)
    try:
        return float(str(s).strip())
    except ValueError:
        return NAN


def finite(x):
    return x is not None and isinstance(x, float) and math.isfinite(x)


def near(a, b, tol=1e-6):
    return a is not None and b is not None and math.isfinite(a) and abs(a - b) <= tol * max(1.0, abs(b))


def canon_variant(s):
    s = (s or "").strip().lower().replace("-", "_").replace(" ", "_")
    return ALIASES.get(s, s)


def fmt_m(m):
    return "?" if m is None else f"{m:g}".replace("-", "\u2212")


def fmt_g(x, digits=3):
    if x is None or not math.isfinite(x):
        return "NaN"
    return f"{x:.{digits}g}"


# ----------------------------------------------------------------------------------------------
# Reading the folders


def load_toml(path):
    try:
        import tomllib  # Python >= 3.11 (Debian 12)
    except ImportError:
        return {}
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except (OSError, ValueError):
        return {}


def toml_get(doc, dotted):
    cur = doc
    for part in dotted.split("."):
        if not isinstance(cur, dict) or part not in cur:
            return None
        cur = cur[part]
    return cur


class Case:
    def __init__(self, study, name, folder, variant, keys, status, values):
        self.study = study
        self.name = name
        self.folder = folder
        self.variant = canon_variant(variant)
        self.keys = keys  # grid key -> raw string
        self.summary = {}
        for k, s in values.items():
            x = num(s)
            if math.isfinite(x) or k not in self.summary:
                self.summary[k] = x
        self.status = (status or "").strip()
        js = os.path.join(folder, "summary.json")
        if os.path.isfile(js) and self.status.lower() not in UNFINISHED_STATUS:
            try:
                with open(js) as f:
                    data = json.load(f)
            except (OSError, ValueError) as e:
                note(f"{js}: unreadable ({e}); using study.csv only")
                data = {}
            for k, val in data.items():
                if k == "status":
                    if not self.status:
                        self.status = str(val)
                    continue
                x = num(val)
                if not finite(self.summary.get(k)) and (math.isfinite(x) or k not in self.summary):
                    self.summary[k] = x
        self._deck = None
        self.v = self._param(["params.v", "v"], "v", "params.v")
        self.m = self._param(["params.m_slope", "m_slope"], "m_slope", "params.m_slope")
        self.dt = self._param(["time.dt", "dt"], "dt_s", "time.dt")
        mesh = keys.get("mesh.file")
        if mesh is None:
            d = toml_get(self.deck(), "mesh.file")
            mesh = d if isinstance(d, str) else None
        self.mesh = mesh
        self.ok = self.status.lower() in OK_STATUS
        # The 3D model: a Bernoulli strip per node plane (its flow reports how many).
        self.dim3 = finite(self.summary.get("flow_strips")) or toml_get(self.deck(), "flow.type") == "bernoulli_strips"

    def deck(self):
        if self._deck is None:
            self._deck = load_toml(os.path.join(self.folder, "deck.resolved.toml"))
        return self._deck

    def _param(self, grid_names, summary_name, deck_key):
        for g in grid_names:
            if g in self.keys and math.isfinite(num(self.keys[g])):
                return num(self.keys[g])
        if finite(self.summary.get(summary_name)):
            return self.summary[summary_name]
        x = num(toml_get(self.deck(), deck_key))
        return x if math.isfinite(x) else None

    def val(self, key):
        """A summary value in SI, NaN when absent (and for the transient of a failed case)."""
        if not self.ok and key not in STATIC_KEYS:
            return NAN
        return self.summary.get(key, NAN)

    def has(self, key):
        return key in self.summary

    def file(self, name):
        p = os.path.join(self.folder, name)
        return p if os.path.isfile(p) else None

    def label(self):
        return f"{self.name} (v = {fmt_g(self.v)}, m = {fmt_m(self.m)})"


class Study:
    def __init__(self, folder, cases, grid_keys):
        self.folder = folder
        self.cases = cases
        self.grid_keys = grid_keys

    def distinct(self, key):
        return {c.keys.get(key, "").strip() for c in self.cases}

    def is_independence(self):
        """A mesh or time-step key that varies, and no varying v (paper Appendix B: one (v, m) case)."""
        disc = [k for k in self.grid_keys if k.startswith("mesh.") or k in ("time.dt", "dt")]
        swell = [k for k in self.grid_keys if k in ("params.v", "v")]
        return any(len(self.distinct(k)) > 1 for k in disc) and not any(len(self.distinct(k)) > 1 for k in swell)


def load_study(folder):
    folder = os.path.abspath(folder)
    if not os.path.isdir(folder):
        note(f"{folder}: not a folder; ignored")
        return None
    path = os.path.join(folder, "study.csv")
    if os.path.isfile(path):
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f)]
        rows = [r for r in rows if r and any(c.strip() for c in r)]
        if not rows:
            note(f"{path}: empty; ignored")
            return None
        header = [h.strip() for h in rows[0]]
        if "case" not in header:
            note(f"{path}: no 'case' column; ignored")
            return None
        start = header.index("variant") + 1 if "variant" in header else header.index("case") + 1
        if "status" in header and header.index("status") >= start:
            grid_keys = header[start:header.index("status")]
        else:
            grid_keys = [h for h in header if "." in h]
        fixed = {"case", "variant", "status"} | set(grid_keys)
        cases = []
        for r in rows[1:]:
            r = r + [""] * (len(header) - len(r))
            rec = dict(zip(header, r))
            name = rec["case"].strip()
            if not name:
                continue
            cases.append(Case(folder, name, os.path.join(folder, "cases", name), rec.get("variant", ""),
                              {k: rec[k] for k in grid_keys}, rec.get("status", ""),
                              {k: v for k, v in rec.items() if k not in fixed}))
        return Study(folder, cases, grid_keys)
    if os.path.isfile(os.path.join(folder, "summary.json")):  # a single `vfsim run` folder
        return Study(folder, [Case(folder, os.path.basename(folder), folder, "", {}, "", {})], [])
    note(f"{folder}: neither study.csv nor summary.json; ignored")
    return None


def read_columns(path, wanted):
    """Columns of a CSV with a header row, as float lists; absent columns are missing."""
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = [h.strip() for h in next(r, [])]
        idx = {w: header.index(w) for w in wanted if w in header}
        out = {w: [] for w in idx}
        for row in r:
            if not row:
                continue
            for w, i in idx.items():
                out[w].append(num(row[i]) if i < len(row) else NAN)
    return out


# ----------------------------------------------------------------------------------------------
# Data sets


class Data:
    def __init__(self, studies):
        self.grid = []
        self.isolation = {}
        self.indep = []
        seen = {}
        for st in studies:
            unfinished = [c for c in st.cases if c.status.lower() in UNFINISHED_STATUS]
            for c in unfinished:
                note(f"case {c.name} ({c.study}) is {c.status}: not used")
            st.cases = [c for c in st.cases if c not in unfinished]
            if st.is_independence():
                self.indep.extend(st.cases)
                continue
            for c in st.cases:
                if c.variant in GRID_VARIANTS:
                    if c.v is None:
                        note(f"{c.study}: case {c.name} has no v (params.v); ignored")
                        continue
                    key = (round(c.v, 6), None if c.m is None else round(c.m, 6))
                    if key in seen:
                        note(f"case {c.name} in {c.study} repeats v = {fmt_g(c.v)}, m = {fmt_m(c.m)} "
                             f"of {seen[key].study}; the first is used")
                        continue
                    seen[key] = c
                    self.grid.append(c)
                elif c.variant in ISOLATION or c.variant == "no_stiffness_change":
                    if c.v is None:
                        note(f"{c.study}: case {c.name} has no v; ignored")
                        continue
                    self.isolation.setdefault(c.variant, []).append(c)
                else:
                    note(f"{c.study}: case {c.name} has an unknown variant '{c.variant}'; ignored")
        # One model per call: a 3D grid's volumes are not a 2D grid's areas per unit depth.
        self.dim3 = bool(self.grid) and self.grid[0].dim3
        other = [c for c in self.grid if c.dim3 != self.dim3]
        for c in other:
            note(f"case {c.name} ({c.study}) is a {'3D' if c.dim3 else '2D'} case among "
                 f"{'3D' if self.dim3 else '2D'} ones: ignored (plot 2D and 3D studies separately)")
        self.grid = [c for c in self.grid if c.dim3 == self.dim3]
        failed = [c for c in self.grid + self.indep + sum(self.isolation.values(), []) if not c.ok]
        for c in failed:
            note(f"case {c.name} ({c.study}) has status '{c.status}': only its static state is used")
        self.all_cases = [c for st in studies for c in st.cases]

    def grid_by_m(self):
        groups = {}
        for c in self.grid:
            groups.setdefault(None if c.m is None else round(c.m, 6), []).append(c)
        # 0, -0.4, -0.8 …: more softening later (None first)
        keys = sorted(groups, key=lambda m: (m is not None, -(m or 0.0)))
        return {m: sorted(groups[m], key=lambda c: c.v) for m in keys}

    def nominal(self):
        """Grid cases at m = -0.8 (or all grid cases when m is unknown everywhere)."""
        g = self.grid_by_m()
        for m in g:
            if m is not None and near(m, NOMINAL_M):
                return g[m], m
        if list(g) == [None]:
            return g[None], None
        return [], None


def curve(cases, key, scale=1.0):
    pts = [(c.v, c.val(key) * scale) for c in cases if c.v is not None and math.isfinite(c.val(key))]
    pts.sort()
    return [p[0] for p in pts], [p[1] for p in pts]


def value_at(cases, v, key):
    for c in cases:
        if near(c.v, v):
            return c.val(key)
    return NAN


def base_case(cases):
    """The v = 1 case (or the smallest v) of a list sorted by v."""
    with_v = [c for c in cases if c.v is not None]
    if not with_v:
        return None
    for c in with_v:
        if near(c.v, 1.0):
            return c
    return min(with_v, key=lambda c: c.v)


def why_missing(cases, key):
    if not cases:
        return "no cases"
    if not any(c.has(key) for c in cases):
        return f"column '{key}' is not in the data"
    return f"'{key}' is NaN in every case"


# ----------------------------------------------------------------------------------------------
# Figures


def setup_matplotlib():
    try:
        import matplotlib  # imports numpy (Debian: python3-numpy, a dependency)
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail(f"matplotlib (with numpy) is missing for {sys.executable} ({e}): install the Debian package "
             "python3-matplotlib (apt-get install python3-matplotlib)")
    plt.rcParams.update({"font.size": 9, "axes.titlesize": 9, "legend.fontsize": 8, "figure.dpi": 120,
                         "axes.grid": True, "grid.alpha": 0.3, "lines.markersize": 4})
    return plt


V_LABEL = "cover swelling ratio $v$ (–)"
M_SYM = r"$\bar m'$"


class Figures:
    def __init__(self, plt, data, out):
        self.plt = plt
        self.d = data
        self.out = out
        self.written = []
        self.skipped = []

    # helpers ------------------------------------------------------------------------------
    def new(self, ncols, title, width=4.3, height=3.7, nrows=1):
        fig, axes = self.plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows), layout="constrained",
                                      squeeze=False)
        fig.suptitle(("3D model — " if self.d.dim3 else "") + title, fontsize=10)
        return fig, list(axes.flat)

    def save(self, fig, name, drew_any, why="no data"):
        if not drew_any:
            self.plt.close(fig)
            self.skip(name, why)
            return
        path = os.path.join(self.out, name)
        fig.savefig(path + ".tmp.png", dpi=120)
        os.replace(path + ".tmp.png", path)
        self.plt.close(fig)
        self.written.append(name)
        print(f"{PROG}: wrote {path}", flush=True)

    def skip(self, name, why):
        self.skipped.append((name, why))
        note(f"{name} skipped: {why}")

    def note_panel(self, ax, title, text, name):
        ax.set_title(title)
        ax.text(0.5, 0.5, "not shown:\n" + text, ha="center", va="center", transform=ax.transAxes,
                fontsize=8, color="0.35", wrap=True)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.grid(False)
        plain = title.replace(M_SYM, "m_slope")
        note(f"{name}: panel '{plain}' not shown: {text}")

    def m_colors(self, ms):
        cmap = self.plt.get_cmap("viridis")
        real = [m for m in ms if m is not None]
        out = {}
        for i, m in enumerate(ms):
            out[m] = "k" if m is None else cmap(0.05 + 0.8 * (real.index(m) / max(1, len(real) - 1)))
        return out

    def panel_vs_v(self, ax, groups, key, scale, ylabel, title, name, relative=False):
        colors = self.m_colors(list(groups))
        drew = False
        for m, cases in groups.items():
            xs, ys = curve(cases, key, scale)
            if relative:
                b = base_case(cases)
                base = b.val(key) * scale if b is not None else NAN
                if not math.isfinite(base) or base == 0:
                    continue
                ys = [100.0 * (y / base - 1.0) for y in ys]
            if not xs:
                continue
            ax.plot(xs, ys, "o-", color=colors[m], label=f"{M_SYM} = {fmt_m(m)}")
            drew = True
        if not drew:
            allc = [c for cs in groups.values() for c in cs]
            why = why_missing(allc, key)
            if relative and not any(c.v is not None and near(c.v, 1.0) for c in allc) and "not" not in why:
                why = "no v = 1 case"
            self.note_panel(ax, title, why, name)
            return False
        if relative:
            ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_title(title)
        ax.set_xlabel(V_LABEL)
        ax.set_ylabel(ylabel)
        ax.legend()
        return True

    # Fig. 2 --------------------------------------------------------------------------------
    def fig2(self):
        name = "fig2_outline.png"
        if self.d.dim3:
            return self.skip(name, "3D model: static_surface.csv holds every node plane; the swollen outline of "
                                   "each section is in the cases' fields/step_000000.vtu (ParaView)")
        cands = [c for c in self.d.grid if c.v is not None and c.file("static_surface.csv")]
        if not cands:
            cands = [c for c in self.d.all_cases if c.v is not None and c.file("static_surface.csv")]
        if not cands:
            return self.skip(name, "no case with static_surface.csv and a known v")
        pick = [c for c in cands if near(c.v, V_NOMINAL) and c.m is not None and near(c.m, NOMINAL_M)]
        if pick:
            c = pick[0]
        else:
            vmax = max(c.v for c in cands)
            top = [c for c in cands if near(c.v, vmax)]
            c = min(top, key=lambda c: abs((c.m if c.m is not None else NOMINAL_M) - NOMINAL_M))
            note(f"{name}: no case with v = 1.3, m = −0.8; showing the largest v: {c.label()}")
        cols = read_columns(c.file("static_surface.csv"), ["X_m", "Y_m", "x_static_m", "y_static_m"])
        if len(cols) < 4 or not cols["X_m"]:
            return self.skip(name, f"{c.file('static_surface.csv')} lacks X_m, Y_m, x_static_m, y_static_m")
        X = [1e3 * x for x in cols["X_m"]]
        Y = [1e3 * y for y in cols["Y_m"]]
        ux = [1e3 * a - b for a, b in zip(cols["x_static_m"], X)]
        uy = [1e3 * a - b for a, b in zip(cols["y_static_m"], Y)]
        fig, (ax,) = self.new(1, f"Fig. 2 — fluid-facing outline before and after the static swelling "
                                 f"(v = {fmt_g(c.v)}, {M_SYM} = {fmt_m(c.m)})", width=7.5, height=5.4)
        span = max(max(Y) - min(Y), 1e-12)
        if abs(Y[0] - min(Y)) < 0.05 * span and abs(Y[-1] - min(Y)) < 0.05 * span:  # closed by the fixed wall
            ax.fill(X, Y, color="0.88", zorder=0, label="reference section (closed by the fixed wall)")
        ax.plot(X, Y, "k-", lw=1.2, label="reference $X$")
        ax.plot([a + b for a, b in zip(X, ux)], [a + b for a, b in zip(Y, uy)], "-", color="C0", lw=1.2,
                label="swollen $X + u$ (true)")
        ax.plot([a + 2 * b for a, b in zip(X, ux)], [a + 2 * b for a, b in zip(Y, uy)], "--", color="C3", lw=1.4,
                label="swollen, displacement ×2: $X + 2u$")
        ymid = c.val("y_mid_m")
        if math.isfinite(ymid):
            ax.axhline(1e3 * ymid, color="0.4", ls=":", lw=1.0,
                       label=f"symmetry plane $Y_{{\\mathrm{{mid}}}}$ = {1e3 * ymid:.3g} mm")
        umax = max(math.hypot(a, b) for a, b in zip(ux, uy))
        ax.text(0.02, 0.02, f"max |u| on the surface = {1e3 * umax:.1f} µm", transform=ax.transAxes, fontsize=8)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("$X$, inferior → superior (mm)")
        ax.set_ylabel("$Y$, fixed wall → glottal midline (mm)")
        ax.legend(loc="lower center", bbox_to_anchor=(0.55, 0.06), framealpha=0.9)
        self.save(fig, name, True)

    # Fig. 3 --------------------------------------------------------------------------------
    def fig3(self):
        name = "fig3_cover_volume.png"
        cases, m = self.d.nominal()
        if not cases:
            return self.skip(name, "no grid case at m_slope = −0.8")
        # In 3D the *_area_* keys are volumes (m³).
        what, scale, unit = ("volume", 1e9, "mm³") if self.d.dim3 else ("area", 1e6, "mm² per unit depth")
        fig, axes = self.new(3, f"Fig. 3 — cover {'volume' if self.d.dim3 else 'area (volume per unit depth)'} "
                                f"of the static swollen state vs v at {M_SYM} = {fmt_m(m)}")
        drew = False
        # (a) absolute
        ax = axes[0]
        xs, ys = curve(cases, "cover_area_swollen_m2", scale)
        if xs:
            ax.plot(xs, ys, "o-", color="C0", label="cover, swollen")
            xr, yr = curve(cases, "cover_area_ref_m2", scale)
            if yr:
                ax.plot(xr, yr, ":", color="0.4", label="cover, reference")
            ax.set_title(f"absolute cover {what}")
            ax.set_xlabel(V_LABEL)
            ax.set_ylabel(f"cover {what} ({unit})")
            ax.legend()
            drew = True
        else:
            self.note_panel(ax, "absolute cover area", why_missing(cases, "cover_area_swollen_m2"), name)
        # (b) share of the total
        ax = axes[1]
        pts = [(c.v, 100.0 * c.val("cover_area_swollen_m2") / c.val("total_area_swollen_m2")) for c in cases]
        pts = [p for p in pts if math.isfinite(p[1])]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color="C1")
            ax.set_title("cover share of the whole fold")
            ax.set_xlabel(V_LABEL)
            ax.set_ylabel(f"cover {what} / total {what} (%)")
            drew = True
        else:
            key = "total_area_swollen_m2" if not curve(cases, "total_area_swollen_m2")[0] else "cover_area_swollen_m2"
            self.note_panel(ax, "cover share of the whole fold", why_missing(cases, key), name)
        # (c) change vs v = 1
        ax = axes[2]
        pts = cover_change(cases)
        if pts:
            xs = [p[0] for p in pts]
            ax.plot(xs, [p[1] for p in pts], "o-", color="C2", label="actual (static equilibrium)")
            vv = [min(xs), max(xs)]
            ax.plot(vv, [100.0 * (v - 1.0) for v in vv], "--", color="0.3", label="prescribed $(v-1)\\cdot100$ %")
            ax.set_title(f"cover {what} change vs v = 1")
            ax.set_xlabel(V_LABEL)
            ax.set_ylabel(f"cover {what} change (%)")
            ax.legend()
            drew = True
        else:
            self.note_panel(ax, "cover area change vs v = 1", why_missing(cases, "cover_area_swollen_m2"), name)
        self.save(fig, name, drew)

    # Figs. 4, 6, 8, 10 ---------------------------------------------------------------------
    def fig_vs_v(self, name, title, panels):
        groups = self.d.grid_by_m()
        if not groups:
            return self.skip(name, "no grid cases (v × m_slope)")
        fig, axes = self.new(len(panels), title)
        drew = False
        for ax, (key, scale, ylabel, ptitle, rel) in zip(axes, panels):
            drew |= self.panel_vs_v(ax, groups, key, scale, ylabel, ptitle, name, relative=rel)
        self.save(fig, name, drew, "none of its quantities is in the data")

    def fig4(self):
        self.fig_vs_v("fig4_voice.png",
                      f"Fig. 4 — voice output vs cover swelling v, one line per stiffness slope {M_SYM}",
                      [("f0_hz", 1.0, "$f_0$ (Hz)", "fundamental frequency", False),
                       ("spl_db", 1.0, "SPL at 1 m (dB re 20 µPa)", "sound pressure level (paper's formula)", False),
                       ("glottal_width_amplitude_m", 1e3, "glottal width amplitude (mm)",
                        "glottal width amplitude", False)])

    def fig6(self):
        self.fig_vs_v("fig6_von_mises.png",
                      "Fig. 6 — time-averaged cover von Mises stress $\\hat\\sigma_\\mathrm{vm}$ vs v, per " + M_SYM,
                      [("vm_cover_mean_pa", 1e-3, r"$\hat\sigma_\mathrm{vm}$ (kPa)", "cover mean von Mises stress",
                        False),
                       ("vm_cover_mean_pa", 1.0, "change vs v = 1 (%)", "relative to v = 1 at the same " + M_SYM,
                        True)])

    def fig8(self):
        self.fig_vs_v("fig8_dissipation.png",
                      "Fig. 8 — time-averaged cover viscous dissipation rate $\\hat w_\\mathrm{visc}$ vs v, per " + M_SYM,
                      [("visc_diss_cover_mean_w_m3", 1.0, r"$\hat w_\mathrm{visc}$ (W/m³)",
                        "cover mean viscous dissipation", False),
                       ("visc_diss_cover_mean_w_m3", 1.0, "change vs v = 1 (%)",
                        "relative to v = 1 at the same " + M_SYM, True)])

    def fig10(self):
        self.fig_vs_v("fig10_collision.png",
                      f"Fig. 10 — collision: mean and maximum contact pressure and contact length vs v, per {M_SYM}",
                      [("collision_pressure_mean_pa", 1e-3, r"$\hat p_c$ (kPa)", "mean collision pressure", False),
                       ("collision_pressure_max_pa", 1e-3, r"max $p_c$ (kPa)", "maximum collision pressure", False),
                       ("contact_length_mean_m", 1e6, r"$\tilde A_c$ (mm²)", "mean contact area (per contact)",
                        False) if self.d.dim3 else
                       ("contact_length_mean_m", 1e3, r"$\tilde A_c$ (mm)", "mean contact length (per contact)",
                        False)])

    # Onset (issue 14) -----------------------------------------------------------------------
    def fig_onset(self):
        """A sweep of `vfsim onset`: onset pressure and frequency (linear stability) vs v, per m̄′."""
        self.fig_vs_v("fig_onset.png",
                      f"Phonation onset from linear stability (vfsim onset) vs cover swelling v, per {M_SYM}",
                      [("onset_pressure_pa", 1.0, r"onset pressure $p_\mathrm{sub}^*$ (Pa)", "onset pressure",
                        False),
                       ("onset_frequency_hz", 1.0, "onset frequency (Hz)", "frequency of the mode at onset",
                        False)])

    # Fig. 11 -------------------------------------------------------------------------------
    def fig11(self):
        name = "fig11_isolation.png"
        iso = self.d.isolation
        if not any(v in iso for v in ISOLATION):
            return self.skip(name, "no isolation study (variants no_mass_change, no_gap_change, geometry_only) "
                                   "among the folders")
        groups = self.d.grid_by_m()
        lines = []  # (label, cases, style)
        nom = [groups[m] for m in groups if m is not None and near(m, NOMINAL_M)]
        lines.append(("all swelling effects", nom[0] if nom else [], dict(color="k", ls="-", marker="o")))
        if "no_stiffness_change" in iso:
            nostiff = pick_m(iso["no_stiffness_change"], 0.0)
        else:
            z = [groups[m] for m in groups if m is not None and near(m, 0.0)]
            nostiff = z[0] if z else []
        lines.append(("no stiffness change", nostiff, dict(color="C0", ls="-", marker="s")))
        lines.append(("no mass change", pick_m(iso.get("no_mass_change", []), NOMINAL_M),
                      dict(color="C1", ls="-", marker="^")))
        lines.append(("no gap change", pick_m(iso.get("no_gap_change", []), NOMINAL_M),
                      dict(color="C2", ls="-", marker="v")))
        lines.append(("geometry only (no stiffness, mass or gap change)",
                      pick_m(iso.get("geometry_only", []), 0.0, NOMINAL_M), dict(color="C3", ls="--", marker="D")))
        for label, cs, _ in lines:
            if not cs:
                note(f"{name}: no cases for '{label}'")
        fig, axes = self.new(3, "Fig. 11 — which swelling effect drives stress, dissipation and collision "
                                "pressure (isolation variants vs v)", height=4.0)
        drew = False
        for ax, (key, scale, ylabel, title) in zip(axes, [
                ("vm_cover_mean_pa", 1e-3, r"$\hat\sigma_\mathrm{vm}$ (kPa)", "cover mean von Mises stress"),
                ("visc_diss_cover_mean_w_m3", 1.0, r"$\hat w_\mathrm{visc}$ (W/m³)", "cover mean viscous dissipation"),
                ("collision_pressure_mean_pa", 1e-3, r"$\hat p_c$ (kPa)", "mean collision pressure")]):
            here = False
            for label, cs, style in lines:
                xs, ys = curve(cs, key, scale)
                if xs:
                    ax.plot(xs, ys, label=label, **style)
                    here = True
            if here:
                ax.set_title(title)
                ax.set_xlabel(V_LABEL)
                ax.set_ylabel(ylabel)
                ax.legend(fontsize=7)
                drew = True
            else:
                self.note_panel(ax, title, why_missing([c for _, cs, _ in lines for c in cs], key), name)
        self.save(fig, name, drew)

    # Fig. 12 -------------------------------------------------------------------------------
    def fig12(self):
        name = "fig12_independence.png"
        cases = [c for c in self.d.indep if c.dt is not None and c.dt > 0]
        if not cases:
            why = "no independence study (grid keys mesh.file and time.dt) among the folders"
            if self.d.indep:
                why = "the independence study's cases have no time step (time.dt)"
            return self.skip(name, why)
        for c in cases:
            c.contact = contact_means(c)
        meshes = {}
        for c in cases:
            meshes.setdefault(c.mesh or "(mesh)", []).append(c)
        labels = {k: os.path.basename(k) for k in meshes}
        if len(set(labels.values())) < len(labels):
            labels = {k: k for k in meshes}
        fig, axes = self.new(4, "Fig. 12 — discretisation independence: cover averages and contact means "
                                "(last half) vs Δt refinement, one line per mesh", width=3.9)
        drew = False
        quantities = [
            (lambda c: c.val("vm_cover_mean_pa") * 1e-3, r"$\hat\sigma_\mathrm{vm}$ (kPa)",
             "cover mean von Mises stress", "vm_cover_mean_pa"),
            (lambda c: c.val("visc_diss_cover_mean_w_m3"), r"$\hat w_\mathrm{visc}$ (W/m³)",
             "cover mean viscous dissipation", "visc_diss_cover_mean_w_m3"),
            (lambda c: c.contact[0], "mean contact force (N/m)", "contact force, mean over the last half",
             "timeseries.csv: contact_force_n_per_m"),
            (lambda c: c.contact[1] * 1e3, "mean contact length (mm)", "contact length, mean over the last half",
             "timeseries.csv: contact_length_m")]
        for ax, (get, ylabel, title, key) in zip(axes, quantities):
            here = False
            for i, (mesh, cs) in enumerate(sorted(meshes.items())):
                pts = sorted((DT_COARSEST / c.dt, get(c)) for c in cs)
                pts = [p for p in pts if math.isfinite(p[1])]
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=f"C{i}", label=labels[mesh])
                    here = True
            if here:
                ax.set_xscale("log", base=2)
                factors = sorted({DT_COARSEST / c.dt for c in cases})
                ax.set_xticks(factors, [f"{f:g}" for f in factors])
                ax.minorticks_off()
                ax.set_title(title)
                ax.set_xlabel(r"Δt refinement factor $5\cdot10^{-5}\,\mathrm{s}/\Delta t$ (–)")
                ax.set_ylabel(ylabel)
                ax.legend(fontsize=7)
                drew = True
            else:
                why = why_missing(cases, key) if not key.startswith("timeseries") else f"no {key.split(': ')[1]} data"
                self.note_panel(ax, title, why, name)
        self.save(fig, name, drew)


def pick_m(cases, *prefer):
    """Cases of one isolation variant at the preferred m (first found), or all if m is unknown."""
    if not cases:
        return []
    ms = {None if c.m is None else round(c.m, 6) for c in cases}
    for p in prefer:
        sel = [c for c in cases if c.m is not None and near(c.m, p)]
        if sel:
            return sorted(sel, key=lambda c: c.v)
    if ms == {None} or len(ms) == 1:
        return sorted(cases, key=lambda c: c.v)
    return []


def cover_change(cases):
    """(v, 100 (A_cover(v) − A_cover(1))/A_cover(1)); A_cover(1) from the v = 1 case, else the reference area."""
    b = base_case(cases)
    a1 = b.val("cover_area_swollen_m2") if b is not None and near(b.v, 1.0) else NAN
    pts = []
    for c in cases:
        a = c.val("cover_area_swollen_m2")
        ref = a1 if math.isfinite(a1) else c.val("cover_area_ref_m2")
        if math.isfinite(a) and math.isfinite(ref) and ref > 0:
            pts.append((c.v, 100.0 * (a - ref) / ref))
    return sorted(pts)


def contact_means(c):
    """Means of contact force and length over W_A = samples n ≥ ⌊N/2⌋ of timeseries.csv."""
    path = c.file("timeseries.csv")
    if not path or not c.ok:
        return (NAN, NAN)
    cols = read_columns(path, ["contact_force_n_per_m", "contact_length_m"])
    out = []
    for k in ("contact_force_n_per_m", "contact_length_m"):
        s = cols.get(k, [])
        w = [x for x in s[len(s) // 2:] if math.isfinite(x)]
        out.append(sum(w) / len(w) if w else NAN)
    return tuple(out)


# ----------------------------------------------------------------------------------------------
# Trends (physics-spec §9)


class Trends:
    """Checks of the paper's statements. A trend holds when its direction matches and, where the
    paper gives a number, the value lies within ±50 % of it (the paper's numbers are read from
    its figures)."""

    TOL = 0.5

    def __init__(self, data):
        self.d = data
        self.lines = []
        self.unchecked = []
        self.groups = data.grid_by_m()
        self.nom, self.m_nom = data.nominal()
        if self.m_nom is None and self.nom:
            self.m_nom_label = "m unknown"
        else:
            self.m_nom_label = f"m={fmt_g(NOMINAL_M, 2)}"

    def add(self, item, text, ok):
        self.lines.append(f"- **{item}** {text} — {'holds' if ok else 'does not hold'}")

    def skip(self, item, why):
        self.unchecked.append(f"- **{item}** not checked: {why}")

    def approx(self, x, paper):
        return math.isfinite(x) and (x * paper > 0) and abs(x - paper) <= self.TOL * abs(paper)

    def ends(self, cases, key):
        """(v0, value at v = 1, v1, value at v = 1.3 or the largest v)."""
        b = base_case(cases)
        if b is None or not near(b.v, 1.0):
            return None
        top = [c for c in cases if near(c.v, V_NOMINAL)]
        if not top:
            top = [max(cases, key=lambda c: c.v)]
        t = top[0]
        if near(t.v, 1.0):
            return None
        return b.v, b.val(key), t.v, t.val(key)

    def span(self, e):
        return f"v={e[0]:.1f} to {e[2]:g}"

    def need(self, item, what, key, cases=None):
        cases = self.nom if cases is None else cases
        if not cases:
            self.skip(item, f"{what}: no grid cases at m=-0.8")
            return None
        e = self.ends(cases, key)
        if e is None:
            self.skip(item, f"{what}: needs v = 1 and a larger v at {self.m_nom_label}")
            return None
        if not (math.isfinite(e[1]) and math.isfinite(e[3])):
            if any(math.isfinite(c.val(key)) for c in cases):
                why = f"'{key}' is NaN at v = 1 or v = {e[2]:g}"
            else:
                why = why_missing(cases, key)
            self.skip(item, f"{what}: {why}")
            return None
        return e

    def paper_note(self, e):
        return "" if near(e[2], V_NOMINAL) else f" [largest v here is {e[2]:g}; the paper's number is for 1.3]"

    def by_m_at_top(self, key):
        """[(m, value at the largest common v, value at v = 1)] for every m with both."""
        out = []
        for m, cs in self.groups.items():
            if m is None:
                continue
            e = self.ends(cs, key)
            if e and math.isfinite(e[1]) and math.isfinite(e[3]):
                out.append((m, e[3], e[1], e[2]))
        tops = {round(x[3], 6) for x in out}
        if len(tops) > 1:  # compare at one v only
            vt = min(tops)
            out = []
            for m, cs in self.groups.items():
                if m is None:
                    continue
                b = base_case(cs)
                x1, xt = (b.val(key) if b and near(b.v, 1.0) else NAN), value_at(cs, vt, key)
                if math.isfinite(x1) and math.isfinite(xt):
                    out.append((m, xt, x1, vt))
        return out  # ordered 0, −0.4, … (least to most softening)

    def run(self):
        self.t1()
        self.t3()
        self.t4()
        self.t5()
        self.t6()
        self.t9()
        self.t10()
        self.t12()

    def t1(self):
        pts = cover_change(self.nom)
        if not pts:
            return self.skip(1, "cover area change: no cover_area_swollen_m2 at m=-0.8")
        top = [p for p in pts if near(p[0], V_NOMINAL)] or [max(pts)]
        v, inc = top[0]
        if near(v, 1.0):
            return self.skip(1, "cover area change: only v = 1")
        presc = 100.0 * (v - 1.0)
        paper = 20.0 * (v - 1.0) / 0.3
        self.add(1, f"cover area increase at v={v:g}, {self.m_nom_label}: {inc:.1f} % (prescribed {presc:.0f} %; "
                    f"paper: ≈{paper:.0f} %, smaller than prescribed)", self.approx(inc, paper) and inc < presc)
        self.skip("1 (mass)", "mass grows linearly with v: no cover mass in the summaries")

    def t3(self):
        e = self.need(3, "f0", "f0_hz")
        if e:
            drop = e[1] - e[3]
            self.add(3, f"f0 drop from {self.span(e)} at {self.m_nom_label}: {drop:.1f} Hz "
                        f"({e[1]:.1f} → {e[3]:.1f} Hz; paper: ≈10 Hz){self.paper_note(e)}", self.approx(drop, 10.0))

    def t4(self):
        e = self.need(4, "SPL", "spl_db")
        if not e:
            return
        drop = e[1] - e[3]
        self.add(4, f"SPL drop from {self.span(e)} at {self.m_nom_label}: {drop:.2f} dB "
                    f"({e[1]:.2f} → {e[3]:.2f} dB; paper: ≈0.5 dB){self.paper_note(e)}", self.approx(drop, 0.5))
        small = [c for c in self.nom if c.v is not None and 1.0 < c.v <= 1.1 + 1e-9 and math.isfinite(c.val("spl_db"))]
        if not small:
            small = [c for c in self.nom if c.v is not None and 1.0 < c.v < e[2] and math.isfinite(c.val("spl_db"))][:1]
        if small:
            c = small[0]
            d = c.val("spl_db") - e[1]
            self.add("4 (small swelling)", f"SPL change from v=1.0 to {c.v:g} at {self.m_nom_label}: {d:+.2f} dB "
                     f"(paper: a small increase)", d > 0)
        else:
            self.skip("4 (small swelling)", "SPL at small swelling: no v between 1 and the largest v")

    def t5(self):
        results = []
        for m, cs in self.groups.items():
            xs, ys = curve(cs, "glottal_width_amplitude_m", 1e3)
            if len(xs) >= 2:
                mono = all(b < a for a, b in zip(ys, ys[1:]))
                results.append((m, xs, ys, mono))
        if not results:
            return self.skip(5, "glottal width amplitude: " + why_missing(self.d.grid, "glottal_width_amplitude_m"))
        parts = []
        for m, xs, ys, mono in results:
            parts.append(f"m={fmt_g(m, 2) if m is not None else '?'}: {ys[0]:.3f} → {ys[-1]:.3f} mm"
                         f"{'' if mono else ' (not monotone)'}")
        ok = all(r[3] for r in results)
        self.add(5, "glottal width amplitude decreases with v at every m (v="
                    f"{results[0][1][0]:g}…{results[0][1][-1]:g}): " + "; ".join(parts), ok)

    def t6(self):
        for key, what, unit, digits in (("f0_hz", "f0", "Hz", 1), ("spl_db", "SPL", "dB", 2)):
            rows = self.by_m_at_top(key)
            if len(rows) < 2:
                self.skip(f"6 ({what})", f"{what} drop vs softening: needs v = 1 and a larger v at two or more m")
                continue
            drops = [(m, x1 - xt) for m, xt, x1, _ in rows]
            ok = drops[-1][1] > drops[0][1]
            mono = all(b[1] >= a[1] for a, b in zip(drops, drops[1:]))
            txt = ", ".join(f"m={fmt_g(m, 2)}: {d:.{digits}f} {unit}" for m, d in drops)
            self.add(f"6 ({what})", f"{what} drop from v=1.0 to {rows[0][3]:g} grows with softening: {txt}"
                     f"{'' if mono or not ok else ' (not monotone in m)'}", ok)

    def t9(self):
        key = "vm_cover_mean_pa"
        cs = [c for c in self.nom if math.isfinite(c.val(key))]
        e = self.need(9, "σ̂_vm", key)
        if not e:
            return
        inc = 100.0 * (e[3] / e[1] - 1.0)
        self.add(9, f"σ̂_vm change from {self.span(e)} at {self.m_nom_label}: {inc:+.0f} % "
                    f"({e[1] / 1e3:.3g} → {e[3] / 1e3:.3g} kPa; paper: ≈+40 %){self.paper_note(e)}",
                 self.approx(inc, 40.0))
        inner = [c for c in cs if e[0] < c.v < e[2]]
        if inner:
            lo = min(inner, key=lambda c: c.val(key))
            dip = lo.val(key) < e[1] and e[3] > lo.val(key)
            self.add("9 (dip)", f"σ̂_vm first drops then rises at {self.m_nom_label}: minimum "
                     f"{lo.val(key) / 1e3:.3g} kPa at v={lo.v:g} vs {e[1] / 1e3:.3g} kPa at v=1.0 "
                     f"and {e[3] / 1e3:.3g} kPa at v={e[2]:g}", dip)
        else:
            self.skip("9 (dip)", "σ̂_vm dip at small v: no v between 1 and the largest v")
        g16 = [cs16 for m, cs16 in self.groups.items() if m is not None and near(m, -1.6)]
        if g16:
            b = base_case(g16[0])
            vals = [(c.v, c.val(key)) for c in g16[0] if c.v > 1.0 + 1e-9 and math.isfinite(c.val(key))]
            if b and near(b.v, 1.0) and math.isfinite(b.val(key)) and vals:
                worst = max(vals, key=lambda p: p[1])
                self.add("9 (m=-1.6)", f"σ̂_vm at m=-1.6 stays below its v=1 value ({b.val(key) / 1e3:.3g} kPa) "
                         f"for all v>1: largest {worst[1] / 1e3:.3g} kPa at v={worst[0]:g}", worst[1] < b.val(key))
            else:
                self.skip("9 (m=-1.6)", "σ̂_vm at m=-1.6: needs v = 1 and larger v")
        else:
            self.skip("9 (m=-1.6)", "σ̂_vm at m=-1.6: no m=-1.6 cases")

    def t10(self):
        key = "visc_diss_cover_mean_w_m3"
        e = self.need(10, "ŵ_visc", key)
        if not e:
            return
        inc = 100.0 * (e[3] / e[1] - 1.0)
        self.add(10, f"ŵ_visc change from {self.span(e)} at {self.m_nom_label}: {inc:+.0f} % "
                     f"({e[1]:.4g} → {e[3]:.4g} W/m³; paper: ≈+50 %){self.paper_note(e)}", self.approx(inc, 50.0))
        xs, ys = curve(self.nom, key)
        mono = all(b > a for a, b in zip(ys, ys[1:]))
        self.add("10 (monotone)", f"ŵ_visc increases with v at {self.m_nom_label}: "
                 + ", ".join(f"{y:.4g}" for y in ys) + " W/m³ at v=" + ", ".join(f"{x:g}" for x in xs), mono)
        rows = self.by_m_at_top(key)
        if len(rows) >= 2:
            ok = rows[-1][1] > rows[0][1]
            self.add("10 (softening)", f"ŵ_visc at v={rows[0][3]:g} grows with softening: "
                     + ", ".join(f"m={fmt_g(m, 2)}: {xt:.4g} W/m³" for m, xt, _, _ in rows), ok)
        else:
            self.skip("10 (softening)", "ŵ_visc vs softening: needs two or more m")

    def t12(self):
        key = "collision_pressure_mean_pa"
        e = self.need(12, "p̂_c", key)
        if e:
            inc = 100.0 * (e[3] / e[1] - 1.0)
            self.add(12, f"p̂_c change from {self.span(e)} at {self.m_nom_label}: {inc:+.0f} % "
                         f"({e[1] / 1e3:.3g} → {e[3] / 1e3:.3g} kPa; paper: ≈+75 %){self.paper_note(e)}",
                     self.approx(inc, 75.0))
            # dip or plateau at modest swelling (v ≤ 1.15): the rise there is at most 10 % of the total
            rows = []
            for m, cs in self.groups.items():
                ee = self.ends(cs, key)
                if not ee or not (math.isfinite(ee[1]) and math.isfinite(ee[3])):
                    continue
                mid = [c.val(key) for c in cs if ee[0] < c.v <= 1.15 + 1e-9 and math.isfinite(c.val(key))]
                if mid:
                    rows.append((m, min(mid) - ee[1], ee[3] - ee[1]))
            nomrow = [r for r in rows if r[0] is not None and near(r[0], NOMINAL_M)] or rows[:1]
            if nomrow:
                m, rise, total = nomrow[0]
                ok = rise <= 0.1 * abs(total)
                self.add("12 (dip)", f"p̂_c dip/plateau at modest swelling (v≤1.15) at {self.m_nom_label}: change "
                         f"{rise / 1e3:+.3g} kPa vs {total / 1e3:+.3g} kPa over the whole range", ok)
                if len(rows) >= 2:
                    self.add("12 (dip vs softening)", "p̂_c dip deepens with softening (its change from v=1.0 "
                             "to the lowest value at v≤1.15 falls): "
                             + ", ".join(f"m={fmt_g(m, 2)}: {r / 1e3:+.3g} kPa" for m, r, _ in rows),
                             rows[-1][1] < rows[0][1])
            else:
                self.skip("12 (dip)", "p̂_c dip near v = 1.1: no v in (1, 1.15]")
        e = self.need("12 (max p_c)", "max p_c", "collision_pressure_max_pa")
        if e:
            self.add("12 (max p_c)", f"max collision pressure from {self.span(e)} at {self.m_nom_label}: "
                     f"{e[1] / 1e3:.3g} → {e[3] / 1e3:.3g} kPa (paper: increases)", e[3] > e[1])
        key = "contact_length_mean_m"
        e = self.need("12 (Ã_c)", "Ã_c", key)
        if e:
            self.add("12 (Ã_c)", f"Ã_c from {self.span(e)} at {self.m_nom_label}: {e[1] * 1e3:.3g} → "
                     f"{e[3] * 1e3:.3g} mm (paper: increases)", e[3] > e[1])
            rows = self.by_m_at_top(key)
            if len(rows) >= 2:
                self.add("12 (Ã_c vs softening)", f"Ã_c at v={rows[0][3]:g} slightly smaller with softening: "
                         + ", ".join(f"m={fmt_g(m, 2)}: {xt * 1e3:.3g} mm" for m, xt, _, _ in rows),
                         rows[-1][1] < rows[0][1])

    def markdown(self, sources):
        out = ["# Trends of the paper (physics-spec §9) checked against the data"
               + (" of the 3D model (the paper's trends are 2D: read them as a comparison)" if self.d.dim3 else ""), ""]
        out.append("Data: " + ", ".join(f"`{s}`" for s in sources) + ".")
        out.append(f"Nominal stiffness slope m = −0.8; changes from v = 1.0 to 1.3 unless stated. A trend "
                   f"holds when its direction matches and, where the paper gives a number, the value lies "
                   f"within ±{int(100 * self.TOL)} % of it (the paper's numbers are read from its figures).")
        out.append("")
        out += self.lines or ["- no trend could be checked with these data"]
        if self.unchecked:
            out += ["", "## Not checked", ""] + self.unchecked
        return "\n".join(out) + "\n"


# ----------------------------------------------------------------------------------------------


def main(argv=None):
    ap = argparse.ArgumentParser(prog=PROG, description="The paper's figures (PNG) and trends.md from "
                                 "`vfsim sweep` folders.")
    ap.add_argument("dirs", nargs="+", metavar="DIR", help="sweep folder (study.csv + cases/)")
    ap.add_argument("-o", "--output", metavar="OUT", help="output folder (default: the first DIR/figures)")
    args = ap.parse_args(argv)

    plt = setup_matplotlib()
    growth = [d for d in args.dirs if os.path.exists(os.path.join(d, "growth.csv"))]
    if growth:  # `vfsim grow` folders: their own figures (plot_growth.py)
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        from plot_growth import plot_growth
        for d in growth:
            paths = plot_growth(plt, d, os.path.abspath(args.output or os.path.join(d, "figures")))
            print(f"{PROG}: {len(paths)} figure(s) of the growth study {d} in {os.path.dirname(paths[0])}")
        if len(growth) == len(args.dirs):
            return 0
        args.dirs = [d for d in args.dirs if d not in growth]
    studies = [s for s in (load_study(d) for d in args.dirs) if s is not None]
    if not studies or not any(s.cases for s in studies):
        fail("no cases found in " + ", ".join(args.dirs) + " (expected study.csv and cases/<case>/ "
             "as written by `vfsim sweep`)")
    out = os.path.abspath(args.output or os.path.join(args.dirs[0], "figures"))
    os.makedirs(out, exist_ok=True)
    data = Data(studies)
    figs = Figures(plt, data, out)
    for f in (figs.fig2, figs.fig3, figs.fig4, figs.fig6, figs.fig8, figs.fig10, figs.fig11, figs.fig12,
              figs.fig_onset):
        try:
            f()
        except Exception as e:  # one broken figure must not cost the others
            plt.close("all")
            figs.skip(f.__name__, f"failed: {type(e).__name__}: {e}")
    tr = Trends(data)
    tr.run()
    path = os.path.join(out, "trends.md")
    with open(path + ".tmp", "w") as fh:
        fh.write(tr.markdown([s.folder for s in studies]))
    os.replace(path + ".tmp", path)
    print(f"{PROG}: wrote {path} ({len(tr.lines)} trends checked, {len(tr.unchecked)} not checkable)")
    print(f"{PROG}: {len(figs.written)} figure(s) in {out}" +
          (f"; skipped: {', '.join(n for n, _ in figs.skipped)}" if figs.skipped else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
