#!/usr/bin/env python3
"""Test of `vfsim plot` on synthetic sweep folders (make_synthetic_sweep.py).

    check_plot.py VFSIM WORKDIR

1. all three studies → the eight figures, each a valid PNG (signature, chunk CRCs, IHDR, IDAT that
   inflates to the size IHDR announces) of non-trivial size and content, trends.md with the
   trends the synthetic numbers were made to satisfy, and notes for the missing column and the
   failed and pending cases;
2. the grid alone with the default output folder → DIR/figures with Figs. 2–10, Figs. 11 and 12
   skipped with a note;
2b. a `vfsim onset` sweep → fig_onset.png (onset pressure and frequency vs v per m_slope), and
   the onset figure skipped for a sweep of runs;
2c. a 3D grid (summaries with flow_strips) → Figs. 3–10 titled "3D model", Fig. 2 skipped with
   the reason, trends.md marked 3D; 2D cases given with it are left out;
3. usage and input errors: no folder → exit 2, a folder without data → exit 1;
4. the script under a Python without matplotlib (`python3 -S`: no dist-packages) names the
   Debian package python3-matplotlib.
Exit 77 (skip) when /usr/bin/python3 has no matplotlib, unless CI=true.
"""

import os
import shutil
import struct
import subprocess
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ALL_FIGS = ["fig2_outline.png", "fig3_cover_volume.png", "fig4_voice.png", "fig6_von_mises.png",
            "fig8_dissipation.png", "fig10_collision.png", "fig11_isolation.png", "fig12_independence.png"]
failures = []


def check(cond, msg):
    print(("ok   " if cond else "FAIL ") + msg, flush=True)
    if not cond:
        failures.append(msg)
    return cond


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=240, **kw)
    return p.returncode, p.stdout, p.stderr


def png_problem(path):
    """None if `path` is a valid 8-bit PNG of at least 400×250 px with real content, else why not."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 15000:
        return f"only {len(data)} bytes"
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return "no PNG signature"
    pos, chunks, idat = 8, [], b""
    while pos < len(data):
        if pos + 8 > len(data):
            return "truncated chunk header"
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        crc = data[pos + 8 + n:pos + 12 + n]
        if len(body) != n or len(crc) != 4:
            return f"truncated chunk {kind!r}"
        if zlib.crc32(kind + body) & 0xFFFFFFFF != struct.unpack(">I", crc)[0]:
            return f"bad CRC in chunk {kind!r}"
        chunks.append(kind)
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
        if kind == b"IDAT":
            idat += body
        pos += 12 + n
    if not chunks or chunks[0] != b"IHDR" or chunks[-1] != b"IEND" or b"IDAT" not in chunks:
        return f"chunk order {chunks[:3]}…{chunks[-1:]}"
    if w < 400 or h < 250:
        return f"{w}×{h} px"
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(ctype)
    if depth != 8 or channels is None:
        return f"unexpected bit depth {depth} / colour type {ctype}"
    raw = zlib.decompress(idat)
    if len(raw) != h * (1 + w * channels):
        return f"IDAT inflates to {len(raw)} bytes, IHDR says {h * (1 + w * channels)}"
    return None


def ink_fraction(path):
    """Share of pixels that are not (almost) white, via matplotlib's reader (Pillow)."""
    import matplotlib.image as mpimg
    img = mpimg.imread(path)
    rgb = img[..., :3]
    return float(((rgb < 0.95).any(axis=-1)).mean())


def main():
    vfsim, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    has_mpl = subprocess.run(["/usr/bin/python3", "-I", "-c", "import matplotlib, numpy"],
                             capture_output=True).returncode == 0
    if not has_mpl:
        msg = "/usr/bin/python3 has no matplotlib (Debian package python3-matplotlib)"
        if os.environ.get("CI") == "true":
            print("FAIL " + msg + " — required under CI=true")
            return 1
        print("SKIP " + msg)
        return 77

    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    subprocess.run([sys.executable, os.path.join(HERE, "make_synthetic_sweep.py"), work], check=True)
    grid, iso, indep = (os.path.join(work, d) for d in ("grid", "isolation", "independence"))

    # 1. everything
    out = os.path.join(work, "all_figures")
    rc, so, se = run([vfsim, "plot", grid, iso, indep, "-o", out])
    check(rc == 0, f"vfsim plot GRID ISOLATION INDEPENDENCE -o OUT exits 0 (got {rc}; stderr: {se.strip()[-500:]})")
    for name in ALL_FIGS:
        p = os.path.join(out, name)
        if check(os.path.isfile(p), f"{name} written"):
            why = png_problem(p)
            check(why is None, f"{name} is a valid PNG of non-trivial size" + (f" ({why})" if why else ""))
            ink = ink_fraction(p)
            check(ink > 0.02, f"{name} has drawn content ({100 * ink:.1f} % non-white pixels)")
    leftovers = [f for f in os.listdir(out) if f.endswith(".tmp") or ".tmp." in f]
    check(not leftovers, f"no temporary files left in OUT ({leftovers})")
    check("collision_pressure_max_pa" in so, "the missing max-collision-pressure column is reported")
    check("has status 'failed': only its static state is used" in so, "the failed case is reported")
    check("pending: not used" in so, "the pending case is reported and not used")
    tr = os.path.join(out, "trends.md")
    if check(os.path.isfile(tr), "trends.md written"):
        text = open(tr).read()
        lines = [ln for ln in text.splitlines() if ln.startswith("- **")]
        for item in ("1", "3", "4", "5", "6 (f0)", "6 (SPL)", "9", "10", "12"):
            hit = [ln for ln in lines if ln.startswith(f"- **{item}**")]
            check(hit and hit[0].endswith("— holds"), f"trends.md: item {item} checked and holds: "
                  f"{hit[0] if hit else 'missing'}")
        f0 = [ln for ln in lines if ln.startswith("- **3**")]
        check(f0 and "10.0 Hz" in f0[0] and "paper: ≈10 Hz" in f0[0], "trends.md: f0 drop 10.0 Hz with the paper value")
        check(any("max p_c" in ln for ln in text.splitlines() if "not checked" in ln),
              "trends.md: the max-collision-pressure trend is listed as not checked")

    # 2. the grid alone, default OUT
    rc, so, se = run([vfsim, "plot", grid])
    default_out = os.path.join(grid, "figures")
    check(rc == 0, f"vfsim plot GRID exits 0 (got {rc}; {se.strip()[-300:]})")
    present = sorted(os.listdir(default_out)) if os.path.isdir(default_out) else []
    check(all(n in present for n in ALL_FIGS[:6]) and "trends.md" in present,
          f"default OUT = GRID/figures holds Figs. 2–10 and trends.md ({present})")
    check("fig11_isolation.png" not in present and "fig12_independence.png" not in present,
          "without the isolation and independence studies Figs. 11 and 12 are not written")
    check("fig11_isolation.png skipped" in so and "fig12_independence.png skipped" in so,
          "the skipped figures are noted")

    # 2b. a sweep of `vfsim onset`: the onset figure (and the run figures skipped)
    onset_out = os.path.join(work, "onset_figures")
    rc, so, se = run([vfsim, "plot", os.path.join(work, "onset"), "-o", onset_out])
    check(rc == 0, f"vfsim plot ONSET exits 0 (got {rc}; {se.strip()[-300:]})")
    p = os.path.join(onset_out, "fig_onset.png")
    if check(os.path.isfile(p), "fig_onset.png written from the onset sweep"):
        why = png_problem(p)
        check(why is None, "fig_onset.png is a valid PNG of non-trivial size" + (f" ({why})" if why else ""))
        ink = ink_fraction(p)
        check(ink > 0.02, f"fig_onset.png has drawn content ({100 * ink:.1f} % non-white pixels)")
    check("fig4_voice.png skipped" in so, "the run figures are skipped for an onset sweep")
    check("fig_onset.png skipped" in run([vfsim, "plot", grid, "-o", os.path.join(work, "grid_only")])[1],
          "a sweep of runs skips fig_onset.png with a note")
    # 2c. a 3D study: the same figures from its summaries, volumes and contact areas, Fig. 2 left to ParaView
    grid3d = os.path.join(work, "grid3d")
    out3d = os.path.join(work, "figures3d")
    rc, so, se = run([vfsim, "plot", grid3d, "-o", out3d])
    check(rc == 0, f"vfsim plot GRID3D exits 0 (got {rc}; {se.strip()[-300:]})")
    for name in ALL_FIGS[1:6]:
        p = os.path.join(out3d, name)
        check(os.path.isfile(p) and png_problem(p) is None and ink_fraction(p) > 0.02, f"3D: {name} written, with content")
    check("fig2_outline.png skipped: 3D model" in so, "3D: Fig. 2 is skipped with the reason")
    tr3 = os.path.join(out3d, "trends.md")
    check(os.path.isfile(tr3) and "of the 3D model" in open(tr3).read().splitlines()[0], "3D: trends.md says 3D model")
    rc, so, se = run([vfsim, "plot", grid3d, grid, "-o", os.path.join(work, "mixed")])
    check(rc == 0 and "is a 2D case among 3D ones: ignored" in so, "2D cases given with a 3D study are noted and left out")

    # 3. errors
    rc, so, se = run([vfsim, "plot"])
    check(rc == 2 and "plot" in se, f"vfsim plot without a folder: exit 2 with usage (got {rc})")
    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    rc, so, se = run([vfsim, "plot", empty])
    check(rc == 1 and "no cases found" in se, f"vfsim plot on an empty folder: exit 1, 'no cases found' (got {rc}: "
          f"{se.strip()[-200:]})")

    # 4. no matplotlib: the script names the Debian package
    script = os.path.normpath(os.path.join(os.path.dirname(vfsim), "..", "share", "vfsim", "plot_study.py"))
    check(os.path.isfile(script), f"the script is in the build tree at {script}")
    rc, so, se = run(["/usr/bin/python3", "-S", script, grid, "-o", os.path.join(work, "nompl")])
    check(rc == 1 and "python3-matplotlib" in se,
          f"without matplotlib (python3 -S): exit 1 naming python3-matplotlib (got {rc}: {se.strip()[-200:]})")

    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
