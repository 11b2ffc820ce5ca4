#!/usr/bin/python3
"""End-to-end tests of the `vfsim` command line: bad input must fail with a precise message
and the documented exit status, and must leave nothing that looks like a result.

    run_cli_tests.py VFSIM SOURCE_DIR ABI_DIR SCRATCH_DIR [-k SUBSTRING]

VFSIM        the built executable (<build>/bin/vfsim; plugins are at <build>/lib/vfsim/plugins)
SOURCE_DIR   the source tree (for inputs/ and the ABI numbers in plugin.hpp)
ABI_DIR      folder of the deliberately broken plugins of tests/abi
SCRATCH_DIR  emptied and refilled with one folder per case (decks, output folders)

Most cases are rows of CASES below: a deck (the base deck with one edit) and arguments, the
expected exit status, and regexes that stderr (or stdout) must match. A few checks that are
not one command (ldd, nm, a copied install without a plugin) are functions at the end.
Python 3 standard library only.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import traceback
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Tuple

EXIT_OK, EXIT_INPUT, EXIT_USAGE, EXIT_SOLVER = 0, 1, 2, 3
EXIT_OUTPUT = 6  # the output folder cannot be used, or a write failed
RESULT_FILES = ("summary.json", "timeseries.csv")  # what a (partial or complete) result has


# ---------------------------------------------------------------------------------------------
# Paths and the base deck

args = None  # parsed command line (set in main)
P: Dict[str, str] = {}  # named paths, filled in main


def base_deck() -> str:
    """The cantilever deck, short in time, with the mesh given by absolute path."""
    return f"""\
# Base deck of the CLI tests (a copy of inputs/decks/cantilever.toml, shorter in time).
[params]
tip_load = -2.0e4

[mesh]
file = "{P['mesh']}"

[time]
dt = 2.0e-6
t_end = 2.0e-5

[[region]]
cells = "beam"
material = {{ type = "linear_elastic", E = 200e9, nu = 0.3, rho = 7800.0 }}

[[dirichlet]]
facets = "clamp"

[[traction]]
facets = "tip_face"
value = [0.0, "${{tip_load}}"]
active = "static"

[output]
probes = "tip"

[newton]
abs_tol = 1e-4
"""


def edit(old: str, new: str) -> Callable[[], str]:
    """Base deck with `old` (which must occur exactly once) replaced by `new`."""

    def make() -> str:
        text = base_deck()
        n = text.count(old)
        if n != 1:
            raise AssertionError(f"test bug: {old!r} occurs {n} times in the base deck")
        return text.replace(old, new)

    return make


def with_plugins(load: str) -> Callable[[], str]:
    """Base deck with `[plugins] load = ["<ABI_DIR>/<load>"]` in front."""
    return lambda: f'[plugins]\nload = ["{os.path.join(P["abi"], load)}"]\n\n' + base_deck()


def pos(text: str, needle: str, nth: int = 0) -> str:
    """'line:col' (1-based, as toml++ reports) of the nth occurrence of `needle` in `text`."""
    i = -1
    for _ in range(nth + 1):
        i = text.index(needle, i + 1)
    line = text.count("\n", 0, i) + 1
    col = i - (text.rfind("\n", 0, i) + 1) + 1
    return f"{line}:{col}"


def lineno(text: str, needle: str) -> str:
    return pos(text, needle).split(":")[0]


def real(path: str) -> str:
    return os.path.realpath(path)


def abi_lib(name: str) -> str:
    return real(os.path.join(P["abi"], name))


def abi_numbers() -> Tuple[int, int]:
    text = open(os.path.join(args.source_dir, "kernel/include/vfsim/plugin.hpp")).read()
    major = int(re.search(r"#define\s+VFSIM_ABI_MAJOR\s+(\d+)", text).group(1))
    minor = int(re.search(r"#define\s+VFSIM_ABI_MINOR\s+(\d+)", text).group(1))
    return major, minor


# ---------------------------------------------------------------------------------------------
# Cases
#
# In `stderr`/`stdout` regexes, {deck} is the escaped path of the case's deck file, {at:TEXT}
# is "<deck>:<line>:<col>" of the first TEXT in the deck, {line:TEXT} is "<deck>:<line>:\d+"
# (the column left open), and {path:NAME} is an escaped entry of P; everything else is a
# regex. Run commands get `-o <case>/out` and are checked to leave no result files there.


@dataclass
class Case:
    name: str
    argv: List[str]  # after the executable; "{deck}" is replaced by the case's deck file
    code: int
    stderr: List[str] = field(default_factory=list)
    stdout: List[str] = field(default_factory=list)
    deck: Optional[Callable[[], str]] = None
    env: Dict[str, str] = field(default_factory=dict)
    results_expected: bool = False  # a run that legitimately starts (writes summary.json)


RUN = ["run", "{deck}"]
MAJOR, MINOR = 1, 0  # replaced in main by the numbers in plugin.hpp

CASES: List[Callable[[], Case]] = []


def case(fn: Callable[[], Case]) -> Callable[[], Case]:
    CASES.append(fn)
    return fn


# --- the base deck itself works (so the failures below are due to the one edit) ------------


@case
def good_deck_check():
    return Case("check: good base deck", ["check", "{deck}"], EXIT_OK, stdout=[r"is valid"], deck=base_deck)


@case
def good_deck_run():
    return Case("run: good base deck writes results", RUN, EXIT_OK, deck=base_deck, results_expected=True,
                stderr=[r"completed 10 steps"])


@case
def good_cantilever_check():
    return Case("check: inputs/decks/cantilever.toml", ["check", os.path.join(args.source_dir, "inputs/decks/cantilever.toml")],
                EXIT_OK, stdout=[r"cantilever\.toml is valid"])


# --- deck errors ------------------------------------------------------------------------


@case
def misspelt_key():
    return Case("misspelt key nuu", RUN, EXIT_INPUT, deck=edit("nu = 0.3", "nuu = 0.3"),
                stderr=[r"{at:nuu}: unknown key 'nuu' in \[\[region\]\] #1 material \(linear_elastic\)",
                        r"did you mean 'nu'", r"valid keys: .*\bE\b"])


@case
def wrong_value_type():
    return Case("wrong value type E = \"abc\"", RUN, EXIT_INPUT, deck=edit("E = 200e9", 'E = "abc"'),
                stderr=[r'{at:"abc"}: \'E\' in \[\[region\]\] #1 material \(linear_elastic\) must be a real',
                        r"\(Pa\)", r'got string "abc"'])


@case
def out_of_range():
    return Case("value out of range nu = 0.7", RUN, EXIT_INPUT, deck=edit("nu = 0.3", "nu = 0.7"),
                stderr=[r"{at:0.7}: 'nu' in \[\[region\]\] #1 material \(linear_elastic\) = 0.7 is out of range"])


@case
def missing_required_key():
    return Case("missing required key E", RUN, EXIT_INPUT, deck=edit("E = 200e9, ", ""),
                stderr=[r"{line:material = }: missing required key 'E' \(Pa: Young's modulus",
                        r"in \[\[region\]\] #1 material \(linear_elastic\)"])


@case
def missing_required_section_key():
    return Case("missing required key [time] dt", RUN, EXIT_INPUT, deck=edit("dt = 2.0e-6\n", ""),
                stderr=[r"{line:[time]}: missing required key 'dt' \(s: ", r"in \[time\]"])


@case
def missing_mesh_file():
    missing = os.path.join(args.scratch_dir, "no_such_mesh.msh")
    return Case("missing mesh file", RUN, EXIT_INPUT, deck=edit(f'file = "{P["mesh"]}"', f'file = "{missing}"'),
                stderr=["{at:\"" + os.sep + "}: cannot open mesh file '" + re.escape(missing) + "'",
                        r"does not exist"])


@case
def mesh_group_missing():
    return Case("mesh without the named group", RUN, EXIT_INPUT, deck=edit('cells = "beam"', 'cells = "nope"'),
                stderr=[r'{at:"nope"}: mesh .*cantilever\.msh has no physical group \'nope\' of triangles',
                        r"the groups it has are:.*'beam'", r"'clamp'", r"'tip_face'", r"'tip'"])


@case
def unknown_plugin_type():
    return Case("unknown material type linear_elastik", RUN, EXIT_INPUT,
                deck=edit('type = "linear_elastic"', 'type = "linear_elastik"'),
                stderr=[r'{at:"linear_elastik"}: unknown material type \'linear_elastik\'',
                        r"valid material types: [^;]*\blinear_elastic\b", r"did you mean 'linear_elastic'\?"])


@case
def unknown_section():
    return Case("unknown top-level section [timee]", RUN, EXIT_INPUT, deck=edit("[time]", "[timee]"),
                stderr=[r"{line:[timee]}: unknown section 'timee'; did you mean 'time'\?", r"valid sections: .*\bmesh\b"])


@case
def toml_syntax_error():
    return Case("TOML syntax error", RUN, EXIT_INPUT, deck=edit("dt = 2.0e-6", "dt = 2.0e-6 ]"),
                stderr=[r"{line:dt = }: TOML syntax error"])


@case
def deck_missing():
    return Case("deck file does not exist", ["run", "{path:scratch}/no_such_deck.toml"], EXIT_INPUT,
                stderr=[r"cannot read deck '.*no_such_deck\.toml'"])


# --- plugin libraries of tests/abi ------------------------------------------------------


@case
def abi_wrong_major():
    lib = abi_lib("libvfsim_abi_wrong_major.so")
    return Case("[plugins] load: another ABI major", RUN, EXIT_INPUT, deck=with_plugins("libvfsim_abi_wrong_major.so"),
                stderr=[r"{line:load = }: plugin library '" + re.escape(lib) + r"' \(abi_wrong_major\)",
                        rf"built for vfsim plugin ABI {MAJOR + 1}\.{MINOR}, but this kernel has ABI {MAJOR}\.{MINOR}",
                        r"rebuild the plugin"])


@case
def abi_newer_minor():
    lib = abi_lib("libvfsim_abi_newer_minor.so")
    return Case("[plugins] load: newer ABI minor", RUN, EXIT_INPUT, deck=with_plugins("libvfsim_abi_newer_minor.so"),
                stderr=[r"{line:load = }: plugin library '" + re.escape(lib) + r"' \(abi_newer_minor\)",
                        rf"built for vfsim plugin ABI {MAJOR}\.{MINOR + 1}, but this kernel has ABI {MAJOR}\.{MINOR}",
                        r"minor must not be newer"])


@case
def abi_fingerprint():
    lib = abi_lib("libvfsim_abi_fingerprint.so")
    return Case("[plugins] load: other build fingerprint", RUN, EXIT_INPUT,
                deck=with_plugins("libvfsim_abi_fingerprint.so"),
                stderr=[r"{line:load = }: plugin library '" + re.escape(lib) + r"' \(abi_fingerprint\)",
                        r"built with 'gcc-0;other-mode;eigen-0\.0\.0;index-0' but the kernel with "
                        r"'(gcc|clang)-\d+;(release|debug);eigen-[\d.]+;index-\d+(;glibcxx-debug)?(;cxx11-abi-[01])?'"])


@case
def abi_duplicate():
    lib = abi_lib("libvfsim_abi_duplicate.so")
    shipped = real(os.path.join(P["plugins"], "libvfsim_linear_elastic.so"))
    return Case("[plugins] load: type clashes with a shipped plugin", RUN, EXIT_INPUT,
                deck=with_plugins("libvfsim_abi_duplicate.so"),
                stderr=[r"{line:load = }: duplicate material type 'linear_elastic': registered by " + re.escape(shipped) +
                        r" and again by " + re.escape(lib)])


@case
def abi_twice():
    lib = re.escape(abi_lib("libvfsim_abi_twice.so"))
    return Case("[plugins] load: one library registers a name twice", RUN, EXIT_INPUT,
                deck=with_plugins("libvfsim_abi_twice.so"),
                stderr=[r"{line:load = }: duplicate material type 'abi_twice_law': registered by " + lib +
                        r" and again by " + lib])


@case
def abi_no_entry():
    lib = abi_lib("libvfsim_abi_no_entry.so")
    return Case("[plugins] load: library without the entry point", RUN, EXIT_INPUT,
                deck=with_plugins("libvfsim_abi_no_entry.so"),
                stderr=[r"{line:load = }: '" + re.escape(lib) + r"' is not a vfsim plugin",
                        r"no entry point 'vfsim_plugin'"])


@case
def plugin_load_missing():
    return Case("[plugins] load: file does not exist", RUN, EXIT_INPUT, deck=with_plugins("libvfsim_abi_nothere.so"),
                stderr=[r"{line:load = }: cannot load plugin library '.*libvfsim_abi_nothere\.so': file not found"])


@case
def plugin_path_env():
    # A folder on VFSIM_PLUGIN_PATH holding only the wrong-major library: refused even for
    # `vfsim plugins` (every folder is loaded at start-up).
    folder = os.path.join(args.scratch_dir, "env_plugin_folder")
    os.makedirs(folder, exist_ok=True)
    shutil.copy2(os.path.join(P["abi"], "libvfsim_abi_wrong_major.so"), folder)
    lib = real(os.path.join(folder, "libvfsim_abi_wrong_major.so"))
    return Case("VFSIM_PLUGIN_PATH folder with a wrong-major plugin", ["plugins"], EXIT_INPUT,
                env={"VFSIM_PLUGIN_PATH": folder},
                stderr=[r"plugin library '" + re.escape(lib) + r"' \(abi_wrong_major\) was built for vfsim plugin ABI "
                        rf"{MAJOR + 1}\.{MINOR}"])


# --- --set overrides --------------------------------------------------------------------


@case
def set_unknown_key():
    return Case("--set time.dtt=1e-6 (unknown key)", RUN + ["--set", "time.dtt=1e-6"], EXIT_INPUT, deck=base_deck,
                stderr=[r"--set time\.dtt=1e-6: unknown key 'dtt' in \[time\]; did you mean 'dt'"])


@case
def set_unknown_material_key():
    return Case("--set region.0.material.nuu=0.3 (unknown key)", RUN + ["--set", "region.0.material.nuu=0.3"],
                EXIT_INPUT, deck=base_deck,
                stderr=[r"--set region\.0\.material\.nuu=0\.3: unknown key 'nuu' in \[\[region\]\] #1 material "
                        r"\(linear_elastic\); did you mean 'nu'"])


@case
def set_unknown_section():
    return Case("--set timee.dt=1 (unknown section)", RUN + ["--set", "timee.dt=1"], EXIT_INPUT, deck=base_deck,
                stderr=[r"--set timee\.dt=1: unknown section 'timee'; did you mean 'time'"])


@case
def set_out_of_range():
    return Case("--set time.dt=-1 (out of range)", RUN + ["--set", "time.dt=-1"], EXIT_INPUT, deck=base_deck,
                stderr=[r"--set time\.dt=-1: 'dt' in \[time\] = -1 is out of range"])


@case
def set_no_equals():
    return Case("--set time.dt (no '=')", RUN + ["--set", "time.dt"], EXIT_INPUT, deck=base_deck,
                stderr=[r"malformed override '--set time\.dt': expected key=value"])


@case
def set_empty_component():
    return Case("--set time..dt=1 (empty key component)", RUN + ["--set", "time..dt=1"], EXIT_INPUT, deck=base_deck,
                stderr=[r"malformed override '--set time\.\.dt=1': empty component"])


@case
def set_bad_toml_value():
    return Case("--set time.dt=[1, (bad TOML value)", RUN + ["--set", "time.dt=[1,"], EXIT_INPUT, deck=base_deck,
                stderr=[r"malformed override '--set time\.dt=\[1,': the value is not valid TOML"])


@case
def set_missing_value():
    return Case("--set without its argument (usage)", RUN + ["--set"], EXIT_USAGE, deck=base_deck,
                stderr=[r"option --set needs a value", r"usage: vfsim"])


# --- usage ---------------------------------------------------------------------------------


@case
def no_command():
    return Case("no command (usage)", [], EXIT_USAGE, stderr=[r"missing command", r"usage: vfsim"])


@case
def unknown_command():
    return Case("unknown command (usage)", ["frobnicate"], EXIT_USAGE, stderr=[r"unknown command 'frobnicate'"])


@case
def run_without_deck():
    return Case("run without a deck (usage)", ["run"], EXIT_USAGE, stderr=[r"run needs a deck file"])


@case
def unknown_option():
    return Case("unknown option (usage)", RUN + ["--frobnicate"], EXIT_USAGE, deck=base_deck,
                stderr=[r"unknown option --frobnicate"])


# --- plugins / describe --------------------------------------------------------------------


@case
def plugins_lists():
    return Case("plugins lists linear_elastic", ["plugins"], EXIT_OK,
                stdout=[r"(?m)^plugin folders searched:\n  " + re.escape(real(P["plugins"])) + "$",
                        r"(?m)^  linear_elastic \S+  " +
                        re.escape(real(os.path.join(P["plugins"], "libvfsim_linear_elastic.so"))) + "$",
                        r"(?m)^  material  linear_elastic  — "])


@case
def describe_linear_elastic():
    return Case("describe linear_elastic (Markdown table)", ["describe", "linear_elastic"], EXIT_OK,
                stdout=[r"linear_elastic", r"(?m)^\|.*\|\s*$", r"(?m)^\|\s*:?-{3,}", r"(?m)^\|\s*`?E`?\s*\|.*\bPa\b",
                        r"(?m)^\|\s*`?nu`?\s*\|"])


@case
def describe_kernel_section():
    return Case("describe [time] (kernel section)", ["describe", "time"], EXIT_OK,
                stdout=[r"`\[time\]` \(kernel section\)", r"(?m)^\|\s*`?dt`?\s*\|"])


@case
def describe_unknown():
    return Case("describe nope", ["describe", "nope"], EXIT_INPUT,
                stderr=[r"unknown type 'nope'; known types: .*\blinear_elastic\b"])


# --- inputs that are not files, messages, the trust model (issue 11; tests/cli/run_trust_tests.py
# has the checks that need more than one command) ----------------------------------------------


@case
def deck_dev_zero():
    return Case("deck is /dev/zero: refused, not read", ["check", "/dev/zero"], EXIT_INPUT,
                stderr=[r"cannot read deck '/dev/zero': it is a character device, not a file"])


@case
def mesh_dev_zero():
    return Case("mesh is /dev/zero: refused, not read", ["check", "{deck}"], EXIT_INPUT,
                deck=edit(f'file = "{P["mesh"]}"', 'file = "/dev/zero"'),
                stderr=[r"{line:file = }: cannot open mesh file '/dev/zero': it is a character device, not a file"])


@case
def mesh_dev_null():
    return Case("mesh is /dev/null: refused as a device", ["check", "{deck}"], EXIT_INPUT,
                deck=edit(f'file = "{P["mesh"]}"', 'file = "/dev/null"'),
                stderr=[r"cannot open mesh file '/dev/null': it is a character device"])


@case
def plugin_load_text_file():
    return Case("[plugins] load: a text file", ["check", "{deck}"], EXIT_INPUT,
                deck=lambda: '[plugins]\nload = ["deck.toml"]\n\n' + base_deck(),
                stderr=[r"{line:load = }: cannot load plugin library '{deck}': it is not a shared library \(\.so\)",
                        r"does not start with an ELF header"])


@case
def plugin_load_folder():
    return Case("[plugins] load: a folder", ["check", "{deck}"], EXIT_INPUT,
                deck=lambda: '[plugins]\nload = ["."]\n\n' + base_deck(),
                stderr=[r"{line:load = }: cannot load plugin library '[^']*/\.': it is a directory, not a shared library"])


@case
def output_is_a_file():
    return Case("run -o FILE: refused (exit 6)", RUN + ["-o", "{deck}"], EXIT_OUTPUT, deck=base_deck,
                stderr=[r"the output folder '{deck}' exists and is not a folder \(it is a file\); choose another -o"])


@case
def output_empty_name():
    return Case("run -o '': usage error", RUN + ["-o", ""], EXIT_USAGE, deck=base_deck,
                stderr=[r"option -o needs a folder, got an empty name"])


@case
def t_end_not_a_multiple():
    return Case("[time] t_end not a whole number of steps", ["check", "{deck}"], EXIT_INPUT,
                deck=edit("t_end = 2.0e-5", "t_end = 2.1e-5"),
                stderr=[r"\[time\] t_end = 2\.1e-05 s is not a whole number of time steps dt = 2e-06 s",
                        r"Set t_end to a multiple of dt \(2e-05 or 2\.2e-05 s\)"])


@case
def check_no_deck_plugins():
    lib = abi_lib("libvfsim_abi_no_entry.so")
    return Case("check --no-deck-plugins: the deck's library is not loaded", ["check", "{deck}", "--no-deck-plugins"],
                EXIT_OK, deck=with_plugins("libvfsim_abi_no_entry.so"),
                stdout=[r"not loaded \(--no-deck-plugins\): \[plugins\] load " + re.escape(lib),
                        r"is valid \(its types are all in the default plugins\)"])


@case
def version():
    return Case("--version", ["--version"], EXIT_OK, stdout=[r"^vfsim \d+\.\d+\.\d+"])


# ---------------------------------------------------------------------------------------------
# Running


class Failure(Exception):
    pass


def run(argv: List[str], exe: Optional[str] = None, env: Optional[Dict[str, str]] = None, cwd: Optional[str] = None):
    e = dict(os.environ)
    e.pop("VFSIM_PLUGIN_PATH", None)  # only the cases that set it use it
    e.update(env or {})
    return subprocess.run([exe or args.vfsim] + argv, capture_output=True, text=True, env=e, cwd=cwd, timeout=300)


def expand(pattern: str, deck_path: Optional[str], deck_text: str) -> str:
    def sub(m):
        kind, arg = m.group(1), m.group(2)
        if kind == "deck":
            return re.escape(deck_path)
        if kind == "path":
            return re.escape(P[arg])
        if deck_path is None:
            raise AssertionError("test bug: {%s:...} without a deck" % kind)
        if kind == "at":
            return re.escape(f"{deck_path}:{pos(deck_text, arg)}")
        if kind == "line":
            return re.escape(f"{deck_path}:{lineno(deck_text, arg)}:") + r"\d+"
        raise AssertionError("test bug: unknown placeholder " + kind)

    return re.sub(r"\{(deck|at|line|path)(?::([^}]*))?\}", sub, pattern)


def result_files(folder: str) -> List[str]:
    found = []
    for root, _, files in os.walk(folder):
        for f in files:
            if f in RESULT_FILES or f.endswith((".vtu", ".pvd")):
                found.append(os.path.relpath(os.path.join(root, f), folder))
    return sorted(found)


def check_output(what: str, text: str, patterns: List[str]):
    for p in patterns:
        if not re.search(p, text):
            raise Failure(f"{what} does not match /{p}/")


def run_case(c: Case, folder: str):
    deck_path, deck_text = None, ""
    if c.deck:
        deck_text = c.deck()
        deck_path = os.path.join(folder, "deck.toml")
        with open(deck_path, "w") as f:
            f.write(deck_text)
    argv = [a.replace("{deck}", deck_path or "{deck}").replace("{path:scratch}", P["scratch"]) for a in c.argv]
    out_dir = os.path.join(folder, "out")
    if argv[:1] == ["run"]:
        argv[2:2] = ["-o", out_dir]  # before the case's own options (`--set` may be last)
    r = run(argv, env=c.env)
    if args.verbose:
        print(f"      $ vfsim {' '.join(argv)}\n      exit {r.returncode}; stderr: {r.stderr.strip()[:600]}")
    try:
        if r.returncode != c.code:
            raise Failure(f"exit status {r.returncode}, expected {c.code}")
        check_output("stderr", r.stderr, [expand(p, deck_path, deck_text) for p in c.stderr])
        check_output("stdout", r.stdout, [expand(p, deck_path, deck_text) for p in c.stdout])
        files = result_files(out_dir)
        if c.results_expected:
            if "summary.json" not in files:
                raise Failure(f"the run wrote no summary.json in {out_dir} (found: {files})")
        elif files:
            raise Failure(f"a failed command left result files in {out_dir}: {', '.join(files)}")
    except Failure as e:
        raise Failure(f"{e}\n  command: {' '.join(['vfsim'] + argv)}\n  exit status: {r.returncode}\n"
                      f"  stderr: {r.stderr.strip()[:3000]}\n  stdout: {r.stdout.strip()[:1500]}") from None


# ---------------------------------------------------------------------------------------------
# Checks that are not a single command


def ldd(path: str, env: Optional[Dict[str, str]] = None) -> Dict[str, str]:
    """soname -> resolved path (or 'not found') of `ldd path`."""
    e = dict(os.environ)
    e.update(env or {})
    out = subprocess.run(["ldd", path], capture_output=True, text=True, check=True, env=e).stdout
    libs = {}
    for line in out.splitlines():
        m = re.match(r"\s*(\S+)\s+=>\s+(.*?)\s*(\(0x[0-9a-f]+\))?$", line)
        if m:
            libs[m.group(1)] = m.group(2)
        else:
            m = re.match(r"\s*(/\S+)\s+\(0x", line)  # the dynamic loader itself
            if m:
                libs[os.path.basename(m.group(1))] = m.group(1)
    return libs


def check_links_no_law(folder: str):
    kernel = os.path.join(P["lib"], "libvfsim_kernel.so")
    if not os.path.exists(kernel):
        raise Failure(f"{kernel} does not exist")
    for binary in (args.vfsim, kernel):
        libs = ldd(binary)
        for name, path in libs.items():
            if path == "not found":
                raise Failure(f"ldd {binary}: {name} not found")
            bad = [d for d in ("materials/", "flows/", "contacts/", "plugins/") if d in path]
            if bad or (name.startswith("libvfsim_") and not name.startswith("libvfsim_kernel")) or \
                    re.search(r"libvfsim_(?!kernel\b|kernel\.)", os.path.basename(path)):
                raise Failure(f"ldd {binary}: links a law library: {name} => {path}")
    if "libvfsim_kernel.so" not in ldd(args.vfsim):
        raise Failure(f"ldd {args.vfsim}: does not link libvfsim_kernel.so")


def check_plugin_exports(folder: str):
    plugins = sorted(f for f in os.listdir(P["plugins"]) if f.endswith(".so"))
    if not plugins:
        raise Failure(f"no plugin in {P['plugins']}")
    if "libvfsim_linear_elastic.so" not in plugins:
        raise Failure(f"libvfsim_linear_elastic.so is not in {P['plugins']}: {plugins}")
    bad = []
    for f in plugins:
        out = subprocess.run(["nm", "-D", "--defined-only", os.path.join(P["plugins"], f)], capture_output=True,
                             text=True, check=True).stdout
        syms = [line.split()[-1] for line in out.splitlines() if line.strip()]
        if syms != ["vfsim_plugin"]:
            bad.append(f"{f}: {syms}")
    if bad:
        raise Failure("plugins must export exactly vfsim_plugin:\n    " + "\n    ".join(bad))


def check_plugin_removal(folder: str):
    """A copied prefix (bin/, lib/, lib/vfsim/plugins/) without libvfsim_linear_elastic.so."""
    prefix = os.path.join(folder, "prefix")
    plugins = os.path.join(prefix, "lib", "vfsim", "plugins")
    os.makedirs(os.path.join(prefix, "bin"))
    os.makedirs(os.path.join(prefix, "lib"))
    shutil.copy2(args.vfsim, os.path.join(prefix, "bin", "vfsim"))
    shutil.copy2(os.path.join(P["lib"], "libvfsim_kernel.so"), os.path.join(prefix, "lib"))
    shutil.copytree(P["plugins"], plugins)
    os.remove(os.path.join(plugins, "libvfsim_linear_elastic.so"))
    exe = os.path.join(prefix, "bin", "vfsim")
    env = {"LD_LIBRARY_PATH": os.path.join(prefix, "lib")}

    kernel = ldd(exe, env).get("libvfsim_kernel.so", "")
    if real(kernel) != real(os.path.join(prefix, "lib", "libvfsim_kernel.so")):
        raise Failure(f"the copied vfsim resolves libvfsim_kernel.so to {kernel!r}, not the copy "
                      "(DT_RPATH instead of DT_RUNPATH?)")

    r = run(["plugins"], exe=exe, env=env)
    if r.returncode != 0:
        raise Failure(f"vfsim plugins in the copy: exit status {r.returncode}\n  stderr: {r.stderr}")
    if not re.search(r"(?m)^plugin folders searched:\n  " + re.escape(real(plugins)) + "$", r.stdout):
        raise Failure(f"vfsim plugins in the copy does not search {plugins}:\n{r.stdout}")
    types = r.stdout.split("types:\n", 1)[-1]
    if re.search(r"(?m)^  (material|viscosity|surface law|flow|contact)  linear_elastic  ", types) or \
            "libvfsim_linear_elastic.so" in r.stdout:
        raise Failure(f"vfsim plugins in the copy still lists linear_elastic:\n{r.stdout}")
    if not re.search(r"(?m)^  material  \w+", r.stdout):
        raise Failure(f"vfsim plugins in the copy lists no material at all (the test expects the others):\n{r.stdout}")

    deck = os.path.join(args.source_dir, "inputs", "decks", "cantilever.toml")
    out_dir = os.path.join(folder, "out")
    r = run(["run", deck, "-o", out_dir], exe=exe, env=env)
    details = f"\n  exit status: {r.returncode}\n  stderr: {r.stderr.strip()}"
    if r.returncode != EXIT_INPUT:
        raise Failure(f"vfsim run cantilever.toml without the plugin: expected exit status {EXIT_INPUT}" + details)
    check_output("stderr", r.stderr, [re.escape(deck) + r":\d+:\d+: unknown material type 'linear_elastic'; "
                                      r"valid material types: \w+"])
    if result_files(out_dir):
        raise Failure(f"result files left in {out_dir}: {result_files(out_dir)}")


CHECKS = [
    ("ldd: bin/vfsim and libvfsim_kernel.so link no law", check_links_no_law),
    ("nm: every shipped plugin exports exactly vfsim_plugin", check_plugin_exports),
    ("plugin removal: copied prefix without libvfsim_linear_elastic.so", check_plugin_removal),
]


# ---------------------------------------------------------------------------------------------


def slug(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_")[:60]


def main() -> int:
    global args, MAJOR, MINOR
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("vfsim")
    ap.add_argument("source_dir")
    ap.add_argument("abi_dir")
    ap.add_argument("scratch_dir")
    ap.add_argument("-k", dest="select", default="", help="run only the cases whose name contains this")
    ap.add_argument("-v", dest="verbose", action="store_true", help="print every command and its stderr")
    args = ap.parse_args()
    args.vfsim = os.path.abspath(args.vfsim)
    args.source_dir = os.path.abspath(args.source_dir)
    args.scratch_dir = os.path.abspath(args.scratch_dir)
    build = os.path.dirname(os.path.dirname(args.vfsim))
    P.update(mesh=os.path.join(args.source_dir, "inputs", "cantilever", "cantilever.msh"),
             abi=os.path.abspath(args.abi_dir), lib=os.path.join(build, "lib"),
             plugins=os.path.join(build, "lib", "vfsim", "plugins"), scratch=args.scratch_dir)
    MAJOR, MINOR = abi_numbers()

    shutil.rmtree(args.scratch_dir, ignore_errors=True)
    os.makedirs(args.scratch_dir)

    failures, count = [], 0
    todo = [(fn, None) for fn in CASES] + [(fn, name) for name, fn in CHECKS]
    for i, (fn, check_name) in enumerate(todo):
        try:
            c = fn() if check_name is None else None
        except Exception:
            c, check_name = None, fn.__name__
            err = traceback.format_exc()
            failures.append(check_name)
            print(f"FAIL  {check_name}\n  building the case raised:\n{err}")
            continue
        name = c.name if c else check_name
        if args.select and args.select not in name:
            continue
        count += 1
        folder = os.path.join(args.scratch_dir, f"{i:02d}_{slug(name)}")
        os.makedirs(folder, exist_ok=True)
        try:
            if c:
                run_case(c, folder)
            else:
                fn(folder)
            print(f"ok    {name}")
        except Failure as e:
            failures.append(name)
            print(f"FAIL  {name}\n  {e}")
        except Exception:
            failures.append(name)
            print(f"FAIL  {name}\n{traceback.format_exc()}")
    print(f"\n{count - len(failures)} of {count} CLI cases passed")
    for f in failures:
        print(f"  failed: {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
