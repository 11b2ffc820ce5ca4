#!/usr/bin/python3
"""Runs `vfsim conform` for the conformance tests (tests/conformance/CMakeLists.txt).

    run_conform.py VFSIM --all PLUGIN_DIR
        every libvfsim_*.so of PLUGIN_DIR must pass (exit 0), one `vfsim conform` each
    run_conform.py VFSIM --expect-fail CHECK LIB.so
        LIB.so must fail: exit status 5, and the report has a row whose name starts with
        CHECK and whose result is FAIL
    run_conform.py VFSIM --expect-refused TEXT [--expect-refused TEXT ...] --lib LIB.so
        LIB.so must be refused at load time: exit status 1 and every TEXT in the message

Python 3 standard library only.
"""
import argparse
import glob
import os
import subprocess
import sys


def conform(vfsim: str, lib: str) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env.pop("VFSIM_PLUGIN_PATH", None)  # only the default folder, like a plain run
    return subprocess.run([vfsim, "conform", lib], capture_output=True, text=True, env=env, timeout=300)


def failed_rows(report: str) -> list:
    """Names of the rows whose result column is FAIL."""
    rows = []
    for line in report.splitlines():
        if line.rstrip().endswith("  FAIL"):
            rows.append(line.strip())
    return rows


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("vfsim")
    ap.add_argument("--all", metavar="PLUGIN_DIR")
    ap.add_argument("--expect-fail", nargs=2, metavar=("CHECK", "LIB"))
    ap.add_argument("--expect-refused", action="append", metavar="TEXT")
    ap.add_argument("--lib", metavar="LIB")
    a = ap.parse_args()
    if a.expect_refused:
        r = conform(a.vfsim, a.lib)
        print(r.stdout + r.stderr)
        missing = [t for t in a.expect_refused if t not in r.stderr]
        ok = r.returncode == 1 and not missing
        print(f"expected: exit 1 and a message with {a.expect_refused}; got exit {r.returncode}, "
              f"missing: {missing if missing else 'none'} -> {'ok' if ok else 'NOT AS EXPECTED'}")
        return 0 if ok else 1
    if a.all:
        libs = sorted(glob.glob(os.path.join(a.all, "libvfsim_*.so")))
        if not libs:
            print(f"no libvfsim_*.so in {a.all}")
            return 1
        bad = []
        for lib in libs:
            r = conform(a.vfsim, lib)
            print(r.stdout + r.stderr)
            if r.returncode != 0:
                bad.append(f"{os.path.basename(lib)} (exit {r.returncode})")
        print(f"{len(libs) - len(bad)} of {len(libs)} libraries passed" + (": failed " + ", ".join(bad) if bad else ""))
        return 1 if bad else 0
    check, lib = a.expect_fail
    r = conform(a.vfsim, lib)
    print(r.stdout + r.stderr)
    fails = failed_rows(r.stdout)
    named = [f for f in fails if f.startswith(check)]
    ok = r.returncode == 5 and bool(named)
    print(f"expected: exit 5 and a FAIL row '{check}...'; got exit {r.returncode}, "
          f"FAIL rows: {fails if fails else 'none'} -> {'ok' if ok else 'NOT AS EXPECTED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
