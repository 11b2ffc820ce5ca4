#!/usr/bin/python3
"""A law that fails during a run is named in the failure message (issue 11): its kind, plugin
type name and block, and the cell, facet or node, not the material of the cell where the
consequence shows. Python 3 standard library only.

    run_law_failures.py VFSIM SOURCE_DIR TEST_PLUGIN_DIR SCRATCH_DIR

Cases (each: exit status 3 = solver failure, and every expected text in stderr):
  viscosity  viscosity_refuses.toml: test_refusing_viscosity refuses the first step's rates
  contact    contact_nan.toml: test_nan_contact returns NaN on penetration
  material   the default deck with p_sub = 1e5 Pa: swelling_svk refuses det F <= 0 at step 4
"""
import os
import shutil
import subprocess
import sys

EXIT_SOLVER = 3


def main() -> int:
    vfsim, src, plugin_dir, scratch = sys.argv[1:5]
    here = os.path.join(src, "tests", "law_failures")
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    env = dict(os.environ)
    env["VFSIM_PLUGIN_PATH"] = plugin_dir
    cases = [
        ("viscosity", [os.path.join(here, "viscosity_refuses.toml")],
         ["(region block, viscosity test_refusing_viscosity): inadmissible"], ["material linear_elastic)"]),
        ("contact", [os.path.join(here, "contact_nan.toml")],
         ["([contact] test_nan_contact on facets top): the contact law returned p_c = nan", "(not finite)"],
         ["material linear_elastic"]),
        ("material", [os.path.join(src, "inputs", "decks", "m5_swelling.toml"), "--set", "time.t_end=0.001",
                      "--set", "flow.p_sub=1e5"],
         ["material swelling_svk): inadmissible"], []),
    ]
    failed = []
    for name, deck, expected, absent in cases:
        out = os.path.join(scratch, name)
        cmd = [vfsim, "run", deck[0], "-o", out, "-q"] + deck[1:]
        r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
        print(f"$ {' '.join(cmd)}\n  exit {r.returncode}\n  stderr: {r.stderr.strip()[:600]}")
        missing = [t for t in expected if t not in r.stderr]
        present = [t for t in absent if t in r.stderr]
        ok = r.returncode == EXIT_SOLVER and not missing and not present
        print(f"  {name}: exit 3 and {expected}" + (f", not {absent}" if absent else "") +
              f" -> {'ok' if ok else 'NOT AS EXPECTED (missing ' + str(missing) + ', present ' + str(present) + ')'}")
        if not ok:
            failed.append(name)
    print("all cases as expected" if not failed else f"failed: {', '.join(failed)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
