#!/usr/bin/python3
"""The plugin SDK end to end: install, out-of-tree build of plugins/template, conform, run.

    check_template.py --cmake CMAKE --ctest CTEST --build-dir BUILD --template TEMPLATE
                      --source-dir SRC --build-type TYPE

1. `cmake --install BUILD --prefix TMP/prefix` (TMP is a fresh temporary directory outside
   the source tree);
   the install has vfsim/tensor.hpp, the template (PREFIX/share/vfsim/template, every file
   of TEMPLATE), a README per law folder (PREFIX/share/doc/vfsim/laws/...) and the example
   deck (PREFIX/share/vfsim/examples/out_of_tree_plugin);
2. copy the INSTALLED template to TMP/template and configure it with CMAKE_PREFIX_PATH=TMP/prefix
   (no build type: the package must supply the kernel's), build it;
3. `ctest` in the template's build: its conformance test (`vfsim conform`) and its deck run,
   both with the *installed* vfsim;
4. the installed vfsim finds the installed plugins (TMP/prefix/lib/vfsim/plugins), conform
   passes when called directly, the template library exports only vfsim_plugin, the run
   wrote a completed summary; the installed example deck runs with the built plugin on
   VFSIM_PLUGIN_PATH and is refused by `vfsim check` without it, naming the type;
5. configuring the template with the other build type (Debug vs Release) fails at configure
   time, naming the mismatch.
The temporary directory is removed when everything passed and kept (path printed) otherwise.
Python 3 standard library only.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile


class Checks:
    def __init__(self):
        self.failed = []

    def __call__(self, ok, what):
        print(("  ok    " if ok else "  FAIL  ") + what, flush=True)
        if not ok:
            self.failed.append(what)
        return ok


def run(cmd, env=None, cwd=None, check=True):
    print("$ " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd, timeout=900)
    if check and r.returncode != 0:
        print(r.stdout[-6000:] + r.stderr[-6000:])
        raise SystemExit(f"command failed with exit {r.returncode}: {' '.join(cmd)}")
    return r


def main() -> int:
    ap = argparse.ArgumentParser()
    for k in ("cmake", "ctest", "build-dir", "template", "source-dir", "build-type"):
        ap.add_argument("--" + k, required=True)
    a = ap.parse_args()
    check = Checks()
    env = dict(os.environ)
    env.pop("VFSIM_PLUGIN_PATH", None)

    tmp = tempfile.mkdtemp(prefix="vfsim-sdk-")
    src = os.path.realpath(a.source_dir)
    check(not os.path.realpath(tmp).startswith(src + os.sep), f"work folder {tmp} is outside the source tree")
    prefix, template, build = (os.path.join(tmp, d) for d in ("prefix", "template", "build"))

    # 1. install
    run([a.cmake, "--install", a.build_dir, "--prefix", prefix], env=env)
    vfsim = os.path.join(prefix, "bin", "vfsim")
    for rel in ("bin/vfsim", "lib/libvfsim_kernel.so", "include/vfsim/plugin.hpp",
                "lib/cmake/vfsim/vfsimConfig.cmake", "lib/cmake/vfsim/vfsimConfigVersion.cmake",
                "lib/cmake/vfsim/vfsimTargets.cmake", "lib/cmake/vfsim/VfsimPlugin.cmake",
                "lib/cmake/vfsim/plugin_exports.map", "lib/vfsim/plugins/libvfsim_swelling_svk.so",
                "lib/vfsim/plugins/libvfsim_swelling_neohookean.so",
                "lib/vfsim/plugins/libvfsim_bernoulli_fixed_separation.so"):
        check(os.path.exists(os.path.join(prefix, rel)), f"installed {rel}")
    check(not os.path.exists(os.path.join(prefix, "lib", "vfsim", "plugins", "libvfsim_broken_tangent_sign.so")),
          "the broken test plugins are not installed")
    # what an author gets besides the SDK: tensor helpers, the template, law READMEs, an example
    installed_template = os.path.join(prefix, "share", "vfsim", "template")
    for rel in sorted(os.listdir(a.template)):
        if not rel.startswith("build"):
            check(os.path.exists(os.path.join(installed_template, rel)), f"installed share/vfsim/template/{rel}")
    check(os.path.exists(os.path.join(prefix, "include", "vfsim", "tensor.hpp")), "installed include/vfsim/tensor.hpp")
    laws = 0
    for kind in ("materials", "flows", "contacts", os.path.join("plugins", "postprocessors")):
        for law in sorted(os.listdir(os.path.join(src, kind))):
            if os.path.exists(os.path.join(src, kind, law, "README.md")):
                laws += 1
                check(os.path.exists(os.path.join(prefix, "share", "doc", "vfsim", "laws", kind, law, "README.md")),
                      f"installed share/doc/vfsim/laws/{kind}/{law}/README.md")
    check(laws >= 14, f"a README for every shipped law folder ({laws})")
    example_dir = os.path.join(prefix, "share", "vfsim", "examples", "out_of_tree_plugin")
    for rel in ("example.toml", "block.msh", "README.md"):
        check(os.path.exists(os.path.join(example_dir, rel)), f"installed share/vfsim/examples/out_of_tree_plugin/{rel}")

    # 2. out-of-tree configure + build of the INSTALLED template (a copy, so nothing can reach
    #    back into the source tree)
    shutil.copytree(installed_template, template, ignore=shutil.ignore_patterns("build*"))
    r = run([a.cmake, "-S", template, "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}"], env=env)
    if a.build_type:
        check(f"using the kernel's: {a.build_type}" in r.stdout,
              f"no build type given: the package picked the kernel's ({a.build_type})")
    run([a.cmake, "--build", build, "-j2"], env=env)
    lib = os.path.join(build, "lib", "vfsim", "plugins", "libvfsim_template_neohookean.so")
    check(os.path.exists(lib), "the template plugin was built: " + lib)

    # 3. the template's own tests: conformance + deck run, with the installed vfsim
    r = run([a.ctest, "--test-dir", build, "--output-on-failure"], env=env, check=False)
    print(r.stdout[-4000:])
    check(r.returncode == 0 and "100% tests passed" in r.stdout, "template ctest (conform + deck run) passed")
    with open(os.path.join(build, "CTestTestfile.cmake")) as f:
        ctest_file = f.read()
    check(vfsim in ctest_file, "the template's tests use the installed vfsim")

    # 4. the installed vfsim on its own
    r = run([vfsim, "plugins"], env=env)
    plugin_dir = os.path.realpath(os.path.join(prefix, "lib", "vfsim", "plugins"))
    check(plugin_dir in r.stdout, "installed vfsim searches <prefix>/lib/vfsim/plugins")
    check("swelling_svk" in r.stdout and os.path.join(plugin_dir, "libvfsim_swelling_svk.so") in r.stdout,
          "installed vfsim loads the installed plugins")
    check(os.path.realpath(a.build_dir) not in r.stdout, "installed vfsim loads nothing from the build tree")
    r = run([vfsim, "conform", lib], env=env, check=False)
    print(r.stdout + r.stderr)
    check(r.returncode == 0 and "FAIL" not in r.stdout, "vfsim conform passes on the template plugin")
    nm = shutil.which("nm")
    if nm:
        lines = run([nm, "-D", "--defined-only", lib], env=env).stdout.splitlines()
        exported = sorted(l.split()[-1] for l in lines if l.strip())
        check(exported == ["vfsim_plugin"], f"the template exports only vfsim_plugin (got {exported})")
    summary = os.path.join(build, "example_run", "summary.json")
    ok = os.path.exists(summary) and json.load(open(summary)).get("status") == "completed"
    check(ok, "the template deck ran: example_run/summary.json says completed")
    # the installed example deck, with the built out-of-tree plugin found through VFSIM_PLUGIN_PATH
    env_plugin = dict(env)
    env_plugin["VFSIM_PLUGIN_PATH"] = os.path.dirname(lib)
    example_out = os.path.join(tmp, "example_out")
    r = run([vfsim, "run", os.path.join(example_dir, "example.toml"), "-o", example_out, "-q"], env=env_plugin,
            check=False)
    summary = os.path.join(example_out, "summary.json")
    ok = r.returncode == 0 and os.path.exists(summary) and json.load(open(summary)).get("status") == "completed"
    check(ok, "the installed example deck runs with the out-of-tree plugin")
    r = run([vfsim, "check", os.path.join(example_dir, "example.toml")], env=env, check=False)
    check(r.returncode != 0 and "template_neohookean" in r.stderr,
          "without the plugin the example deck is refused, naming the type")

    # 5. a build-type mismatch is refused at configure time
    other = "Debug" if a.build_type.lower() in ("release", "relwithdebinfo", "minsizerel") else "Release"
    r = run([a.cmake, "-S", template, "-B", os.path.join(tmp, "build-mismatch"), f"-DCMAKE_PREFIX_PATH={prefix}",
             f"-DCMAKE_BUILD_TYPE={other}"], env=env, check=False)
    msg = r.stdout + r.stderr
    check(r.returncode != 0 and "-DCMAKE_BUILD_TYPE=" in msg and "vfsim_add_plugin(vfsim_template_neohookean)" in msg,
          f"configuring the template as {other} against a {a.build_type or 'no-type'} kernel is refused")
    print("\n".join(l for l in msg.splitlines() if "vfsim" in l or "CMAKE_BUILD_TYPE" in l)[:2000])

    if check.failed:
        print(f"\n{len(check.failed)} check(s) failed; work folder kept: {tmp}")
        return 1
    shutil.rmtree(tmp, ignore_errors=True)
    print("\nall SDK checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
