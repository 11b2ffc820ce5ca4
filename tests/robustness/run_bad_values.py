#!/usr/bin/python3
"""Non-physical input must be refused with the reason: exit status 1, a message that names
the value and what would be valid, and no result files.

    run_bad_values.py VFSIM SOURCE_DIR SCRATCH_DIR [-k SUBSTRING] [-v]

VFSIM        the built executable (<build>/bin/vfsim)
SOURCE_DIR   the source tree (for inputs/m5/ and inputs/cantilever/)
SCRATCH_DIR  emptied and refilled with one folder per case (deck, mesh, output folder)

Each class of bad value has a case: Poisson ratio ν ≥ 0.5, Young's modulus E ≤ 0, time step
Δt ≤ 0, t_end < Δt (t_end = 0 means static only and must keep working), swelling ratio
v ≤ 0, separation ratio r_sep < 1, subglottal pressure p_sub < 0, a flow facet group that is
not one open chain, inverted (mixed orientation) or zero-area triangles, duplicate node
ids, a t_end that is not a whole number of steps, and bytes that are not a mesh (terminal
control sequences, shown escaped; a file of NULs, refused at its first over-long line). The decks are small bases edited in one place; every base is first shown to pass, so a
refusal is due to the edit. The meshes with defects are written by hand into the scratch
folder. Python 3 standard library only.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import traceback
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional

EXIT_OK, EXIT_INPUT = 0, 1
# Anything a run writes: none of these may exist after a refused deck.
RESULT_NAMES = ("summary.json", "timeseries.csv", "timeseries.csv.partial", "static_surface.csv",
                "deck.resolved.toml", "fields.pvd", "run.log")

args = None  # parsed command line (set in main)


# ---------------------------------------------------------------------------------------------
# Base decks. Each is a function so paths are known only once the arguments are parsed.


def m5_deck() -> str:
    """The M5 vocal fold (coarsest mesh) with every law of the paper; only validated."""
    mesh = os.path.join(args.source_dir, "inputs", "m5", "m5_ga3_cl1.00.msh")
    return f"""\
[params]
v = 1.3
nu = 0.4

[mesh]
file = "{mesh}"

[time]
dt = 1.25e-5
t_end = 1.0e-4

[[dirichlet]]
facets = "fixed"

[[region]]
cells = "cover"
material = {{ type = "swelling_svk", E = 2.5e3, nu = "${{nu}}", rho = 1000.0, v = "${{v}}", m_slope = -0.8 }}
viscosity = {{ type = "kelvin_voigt", eta = 0.5 }}

[[region]]
cells = "body"
material = {{ type = "swelling_svk", E = 5.0e3, nu = 0.4, rho = 1000.0, v = 1.0 }}

[[surface]]
facets = "pressure"
law = {{ type = "epithelium_membrane", E = 50e3, nu = 0.4, thickness = 50e-6 }}

[flow]
type = "bernoulli_separation"
facets = "pressure"
p_sub = 300.0
r_sep = 1.2

[contact]
type = "cubic_penalty"
facets = "pressure"
k = 1e20
plane_from = "y_contact_m"
"""


def strip_deck() -> str:
    """A 3 mm × 1 mm strip (mesh.msh of the case folder) with a flow on its top edge."""
    return """\
[mesh]
file = "mesh.msh"
scale = 1e-3

[time]
dt = 1.0e-5
t_end = 5.0e-5

[[dirichlet]]
facets = "fixed"

[[region]]
cells = "solid"
material = { type = "linear_elastic", E = 1.0e4, nu = 0.3, rho = 1000.0 }

[flow]
type = "bernoulli_separation"
facets = "pressure"
p_sub = 100.0
"""


# The strip: nodes 1-4 along y = 0, 5-8 along y = 1 (mesh units, mm); three squares, each
# split into two counter-clockwise triangles (elements 7-12); "fixed" is the bottom edge,
# "pressure" the top edge (elements 4-6), one open chain 5-6-7-8.
STRIP_NODES = [(1, 0, 0), (2, 1, 0), (3, 2, 0), (4, 3, 0), (5, 0, 1), (6, 1, 1), (7, 2, 1), (8, 3, 1)]
STRIP_TRIANGLES = [(7, 1, 2, 6), (8, 1, 6, 5), (9, 2, 3, 7), (10, 2, 7, 6), (11, 3, 4, 8), (12, 3, 8, 7)]
STRIP_FIXED = [(1, 1, 2), (2, 2, 3), (3, 3, 4)]
STRIP_PRESSURE = [(4, 5, 6), (5, 6, 7), (6, 7, 8)]


def strip_mesh(nodes=None, triangles=None, pressure=None) -> str:
    """MSH 2.2 text of the strip, with any of its parts replaced."""
    nodes = STRIP_NODES if nodes is None else nodes
    triangles = STRIP_TRIANGLES if triangles is None else triangles
    pressure = STRIP_PRESSURE if pressure is None else pressure
    lines = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat",
             "$PhysicalNames", "3", '1 2 "fixed"', '1 3 "pressure"', '2 1 "solid"', "$EndPhysicalNames",
             "$Nodes", str(len(nodes))]
    lines += [f"{i} {x} {y} 0" for i, x, y in nodes]
    lines += ["$EndNodes", "$Elements", str(len(STRIP_FIXED) + len(pressure) + len(triangles))]
    lines += [f"{e} 1 2 2 1 {a} {b}" for e, a, b in STRIP_FIXED]
    lines += [f"{e} 1 2 3 1 {a} {b}" for e, a, b in pressure]
    lines += [f"{e} 2 2 1 1 {a} {b} {c}" for e, a, b, c in triangles]
    lines += ["$EndElements", ""]
    return "\n".join(lines)


def edit(base: Callable[[], str], old: str, new: str) -> Callable[[], str]:
    """`base` with `old` (which must occur exactly once) replaced by `new`."""

    def make() -> str:
        text = base()
        n = text.count(old)
        if n != 1:
            raise AssertionError(f"test bug: {old!r} occurs {n} times in the base deck")
        return text.replace(old, new)

    return make


def pos(text: str, needle: str) -> str:
    """'line:col' (1-based, as toml++ reports) of the first `needle` in `text`; a needle
    "PREFIX|TARGET" is the position of TARGET in the first "PREFIXTARGET"."""
    prefix, _, target = needle.rpartition("|")
    i = text.index(prefix + target) + len(prefix)
    return f"{text.count(chr(10), 0, i) + 1}:{i - (text.rfind(chr(10), 0, i) + 1) + 1}"


# ---------------------------------------------------------------------------------------------
# Cases
#
# In `stderr` regexes, {at:TEXT} is "<deck>:<line>:<col>" of the first TEXT in the deck (see
# pos() for "PREFIX|TARGET"; TEXT cannot hold '}'), {line:TEXT} the same with the column left
# open, and {mesh} the escaped path of the case's mesh file; everything else is a regex.


@dataclass
class Case:
    name: str
    deck: Callable[[], str]
    code: int
    stderr: List[str] = field(default_factory=list)
    mesh: Optional[str] = None  # written as mesh.msh next to the deck
    command: str = "run"
    check: Optional[Callable[[str], None]] = None  # extra check of a successful run's output folder
    extra: List[str] = field(default_factory=list)  # further command-line arguments (e.g. --set)
    keeps_results: bool = False  # a run that fails at its end: results kept, `check` runs


def out_of_range(name: str, ctx: str, value: str, rng: str) -> str:
    return rf"'{name}' in {ctx} = {re.escape(value)} is out of range {re.escape(rng)}"


REGION1 = r"\[\[region\]\] #1 material \(swelling_svk\)"
AT_FLOW_FACETS = '{at:"pressure"}'  # errors of the flow's facet group point at its name
AT_MESH_FILE = '{at:"mesh.msh"}'    # mesh errors point at [mesh] file
CASES: List[Case] = []


def add(c: Case):
    CASES.append(c)


def static_only_check(out: str):
    """t_end = 0: the static state is solved and the run completes with no time steps."""
    summary = json.load(open(os.path.join(out, "summary.json")))
    if summary.get("status") != "completed" or summary.get("steps") != 0:
        raise Failure(f"static-only run: status {summary.get('status')!r}, steps {summary.get('steps')!r}")
    if os.path.exists(os.path.join(out, "timeseries.csv")):
        raise Failure("static-only run wrote a timeseries.csv")


def positive_area_check(out: str):
    """A mesh drawn clockwise is reoriented: its reference area is positive, 3 mm²."""
    summary = json.load(open(os.path.join(out, "summary.json")))
    area = summary.get("total_area_ref_m2")
    if summary.get("status") != "completed" or area is None or abs(area - 3e-6) > 1e-12:
        raise Failure(f"clockwise strip: status {summary.get('status')!r}, total_area_ref_m2 = {area!r}")


def build_cases():
    strip = strip_mesh()
    # --- the bases pass (so the refusals below are due to their one edit) -----------------
    add(Case("base: M5 deck with every law is valid", m5_deck, EXIT_OK, command="check"))
    add(Case("base: strip deck runs", strip_deck, EXIT_OK, mesh=strip))
    add(Case("t_end = 0 stays allowed (static state only)", edit(strip_deck, "t_end = 5.0e-5", "t_end = 0"),
             EXIT_OK, mesh=strip, check=static_only_check))
    add(Case("a mesh drawn clockwise throughout is reoriented and runs", strip_deck, EXIT_OK,
             mesh=strip_mesh(triangles=[(e, a, c, b) for e, a, b, c in STRIP_TRIANGLES]), check=positive_area_check))

    # --- ν ≥ 0.5: incompressible or worse; λ = Eν/((1+ν)(1−2ν)) is infinite or negative ---
    add(Case("nu = 0.5 (swelling_svk, through ${nu})", edit(m5_deck, "nu = 0.4\n", "nu = 0.5\n"), EXIT_INPUT,
             [r'{at:"${nu} \(\$\{nu\} from {at:nu = |0.5}\): ' + out_of_range("nu", REGION1, "0.5", "(-1, 0.5)")]))
    add(Case("nu = 0.7 (swelling_svk)", edit(m5_deck, "nu = 0.4, rho = 1000.0, v = 1.0", "nu = 0.7, rho = 1000.0, v = 1.0"),
             EXIT_INPUT, [r"{at:0.7}: " + out_of_range("nu", r"\[\[region\]\] #2 material \(swelling_svk\)", "0.7",
                                                       "(-1, 0.5)")]))
    add(Case("nu = 0.5 (linear_elastic)", edit(strip_deck, "nu = 0.3", "nu = 0.5"), EXIT_INPUT,
             [r"{at:nu = |0.5}: " + out_of_range("nu", r"\[\[region\]\] #1 material \(linear_elastic\)", "0.5", "(-1, 0.5)")],
             mesh=strip))
    add(Case("nu = 0.5 (epithelium_membrane)", edit(m5_deck, "E = 50e3, nu = 0.4", "E = 50e3, nu = 0.5"), EXIT_INPUT,
             [r"{at:nu = |0.5}: " + out_of_range("nu", r"\[\[surface\]\] #1 law \(epithelium_membrane\)", "0.5", "(-1, 0.5)")]))

    # --- E ≤ 0 ---------------------------------------------------------------------------
    add(Case("E = 0 (swelling_svk)", edit(m5_deck, "E = 2.5e3", "E = 0.0"), EXIT_INPUT,
             [r"{at:E = |0.0}: " + out_of_range("E", REGION1, "0", "(0, inf)")]))
    add(Case("E < 0 (swelling_svk)", edit(m5_deck, "E = 2.5e3", "E = -2.5e3"), EXIT_INPUT,
             [r"{at:-2.5e3}: " + out_of_range("E", REGION1, "-2500", "(0, inf)")]))
    add(Case("E < 0 (linear_elastic)", edit(strip_deck, "E = 1.0e4", "E = -1.0e4"), EXIT_INPUT,
             [r"{at:-1.0e4}: " + out_of_range("E", r"\[\[region\]\] #1 material \(linear_elastic\)", "-10000",
                                               "(0, inf)")], mesh=strip))
    add(Case("E = 0 (epithelium_membrane)", edit(m5_deck, "E = 50e3", "E = 0"), EXIT_INPUT,
             [r"{at:0, nu}: " + out_of_range("E", r"\[\[surface\]\] #1 law \(epithelium_membrane\)", "0", "(0, inf)")]))

    # --- Δt ≤ 0, t_end < Δt --------------------------------------------------------------
    add(Case("dt = 0", edit(m5_deck, "dt = 1.25e-5", "dt = 0.0"), EXIT_INPUT,
             [r"{at:dt = |0.0}: " + out_of_range("dt", r"\[time\]", "0", "(0, inf)")]))
    add(Case("dt < 0", edit(m5_deck, "dt = 1.25e-5", "dt = -1.25e-5"), EXIT_INPUT,
             [r"{at:-1.25e-5}: " + out_of_range("dt", r"\[time\]", "-1.25e-05", "(0, inf)")]))
    add(Case("0 < t_end < dt", edit(m5_deck, "t_end = 1.0e-4", "t_end = 1.0e-6"), EXIT_INPUT,
             [r"{line:[time]}: \[time\] t_end = 1e-06 s is shorter than dt = 1\.25e-05 s"]))
    add(Case("t_end < 0", edit(m5_deck, "t_end = 1.0e-4", "t_end = -1.0e-4"), EXIT_INPUT,
             [r"{at:-1.0e-4}: " + out_of_range("t_end", r"\[time\]", "-1e-04", "[0, inf)")]))

    add(Case("t_end / dt beyond an int of steps", edit(edit(m5_deck, "t_end = 1.0e-4", "t_end = 1.0"),
                                                        "dt = 1.25e-5", "dt = 1.0e-12"), EXIT_INPUT,
             [r"{line:[time]}: \[time\] t_end / dt = 1e\+12 steps is more than the 2147483647 a run can take"]))

    # --- counts the kernel keeps as int: 2^32 load levels used to wrap to 0 (no static solve) -
    add(Case("load_steps = 2^32", edit(strip_deck, "[[dirichlet]]", "[static]\nload_steps = 4294967296\n\n[[dirichlet]]"),
             EXIT_INPUT, [r"{at:4294967296}: " + out_of_range("load_steps", r"\[static\]", "4294967296",
                                                               "[1, 2147483647]")], mesh=strip))

    # --- v ≤ 0: a swelling ratio is a volume ratio V/V0 ------------------------------------
    add(Case("v = 0 (through ${v})", edit(m5_deck, "v = 1.3", "v = 0.0"), EXIT_INPUT,
             [r'{at:"${v} \(\$\{v\} from {at:v = |0.0}\): ' + out_of_range("v", REGION1, "0", "(0, inf)")]))
    add(Case("v < 0", edit(m5_deck, "v = 1.0 }", "v = -1.0 }"), EXIT_INPUT,
             [r"{at:-1.0}: " + out_of_range("v", r"\[\[region\]\] #2 material \(swelling_svk\)", "-1", "(0, inf)")]))

    # --- flow: r_sep < 1, p_sub < 0 -------------------------------------------------------
    add(Case("r_sep < 1", edit(m5_deck, "r_sep = 1.2", "r_sep = 0.9"), EXIT_INPUT,
             [r"{at:0.9}: " + out_of_range("r_sep", r"\[flow\] \(bernoulli_separation\)", "0.9", "[1, inf)")]))
    add(Case("p_sub < 0", edit(m5_deck, "p_sub = 300.0", "p_sub = -300.0"), EXIT_INPUT,
             [r"{at:-300.0}: " + out_of_range("p_sub", r"\[flow\] \(bernoulli_separation\)", "-300", "[0, inf)")]))

    # --- the flow's facet group must be one open chain -------------------------------------
    add(Case("flow facets in two pieces", strip_deck, EXIT_INPUT,
             [AT_FLOW_FACETS + r": facet group 'pressure' of mesh {mesh} is not an open chain",
              r"several pieces"],
             mesh=strip_mesh(pressure=[(4, 5, 6), (6, 7, 8)])))
    add(Case("flow facets with a branch", strip_deck, EXIT_INPUT,
             [AT_FLOW_FACETS + r": facet group 'pressure' of mesh {mesh} is not a single chain: node \d+ has 3 facets"],
             mesh=strip_mesh(pressure=STRIP_PRESSURE + [(13, 2, 6)])))

    # --- triangles: mixed orientation, zero area --------------------------------------------
    mixed = [(e, a, c, b) if e == 10 else (e, a, b, c) for e, a, b, c in STRIP_TRIANGLES]
    add(Case("one inverted triangle among counter-clockwise ones", strip_deck, EXIT_INPUT,
             [AT_MESH_FILE + r": mesh {mesh}: triangle 10 \(nodes 2, 6, 7\) is inverted: it is clockwise while "
              r"triangle 7 \(nodes 1, 2, 6\) and 4 others are counter-clockwise \(inverted: 1 of 6 triangles\)"],
             mesh=strip_mesh(triangles=mixed)))
    flat = [(9, 1, 2, 3) if e == 9 else (e, a, b, c) for e, a, b, c in STRIP_TRIANGLES]
    add(Case("zero-area triangle", strip_deck, EXIT_INPUT,
             [AT_MESH_FILE + r": mesh {mesh}: triangle 9 \(nodes 1, 2, 3\) has zero area"],
             mesh=strip_mesh(triangles=flat)))

    # --- duplicate node ids (refused by the reader, here end to end) ------------------------
    dup = [(6, x, y) if i == 7 else (i, x, y) for i, x, y in STRIP_NODES]
    add(Case("duplicate node id", strip_deck, EXIT_INPUT,
             [AT_MESH_FILE + r": {mesh}:18: duplicate node id 6 in \$Nodes \(first defined at line 17\)"],
             mesh=strip_mesh(nodes=dup)))

    # --- a time grid that does not reach t_end, bytes that are not a mesh (issue 11) -------------
    add(Case("t_end not a whole number of steps dt", edit(strip_deck, "t_end = 5.0e-5", "t_end = 5.5e-5"), EXIT_INPUT,
             [r"{line:[time]}: \[time\] t_end = 5\.5e-05 s is not a whole number of time steps dt = 1e-05 s "
              r"\(t_end / dt = 5\.5\); the run would end at 6e-05 s instead"], mesh=strip_mesh()))
    add(Case("mesh of terminal control sequences: shown escaped", strip_deck, EXIT_INPUT,
             [AT_MESH_FILE + r": {mesh}:1: expected \$MeshFormat .*found '\\x1b\[2J\\x1b\]0;x\\x07'"],
             mesh="\x1b[2J\x1b]0;x\x07\n"))
    add(Case("mesh of NUL bytes: a line over 1 MiB refused", strip_deck, EXIT_INPUT,
             [AT_MESH_FILE + r": {mesh}:2: a line longer than 1 MiB: this is not a Gmsh ASCII mesh"],
             mesh="$MeshFormat\n" + "\0" * ((1 << 20) + 16)))

    # --- signals and constants: a name no plugin publishes is refused, listing the published --
    published = r"published signals: glottal_width_m, flow_rate_m2_s, contact_force_n_per_m, contact_length_m"
    add(Case("postprocessor reads an unpublished signal", edit(m5_deck, "[contact]", '[[postprocess]]\ntype = '
             '"glottal_width"\nsignal = "glottal_widht_m"\n\n[contact]'), EXIT_INPUT,
             [r"\[\[postprocess\]\] #1 \(glottal_width\) reads the signal 'glottal_widht_m', which no plugin "
              r"publishes; did you mean 'glottal_width_m'\? " + published], command="check"))
    add(Case("flow's p_sup from an unpublished signal", edit(m5_deck, "r_sep = 1.2\n", 'r_sep = 1.2\n'
             'p_sup_from = "tract_pressure_pa"\n'), EXIT_INPUT,
             [r"\[flow\] \(bernoulli_separation\) reads the signal 'tract_pressure_pa', which no plugin publishes"],
             command="check"))
    add(Case("contact plane from an unpublished constant", edit(m5_deck, 'plane_from = "y_contact_m"',
             'plane_from = "y_contct_m"'), EXIT_INPUT,
             [r"\[contact\] \(cubic_penalty\) plane_from reads the constant 'y_contct_m', which no plugin "
              r"publishes; did you mean 'y_contact_m'\? published constants: y_mid_m, y_contact_m, area_lower_bound_m"],
             command="check"))
    add(Case("contact without a plane", edit(m5_deck, 'plane_from = "y_contact_m"\n', ''), EXIT_INPUT,
             [r"\[contact\] needs its plane: plane_from = .* or plane_at = <position c in m>"], command="check"))
    add(Case("collision of a contact block that does not exist", edit(m5_deck, "[contact]", '[[postprocess]]\n'
             'type = "collision"\ncontact = "left"\n\n[contact]'), EXIT_INPUT,
             [r"\[\[postprocess\]\] #1 \(collision\): there is no contact block named 'left'; contact blocks of "
              r"the deck: contact"], command="check"))

    # --- models that are wrong but would run (run/model_checks.hpp) -------------------------
    # A body free to move: no Dirichlet at all, one component only, an island of the mesh.
    no_support = edit(strip_deck, '[[dirichlet]]\nfacets = "fixed"\n', '')
    add(Case("no [[dirichlet]]: a rigid body", no_support, EXIT_INPUT,
             [r"deck\.toml: the model can move as a rigid body: the mesh is free in 3 of its 3 rigid motions "
              r"\(translation in x, translation in y and a rotation in the x-y plane\).*No \[\[dirichlet\]\] block "
              r"fixes any of its nodes"], mesh=strip, command="check"))
    add(Case("[[dirichlet]] fixing only x: free in y", edit(strip_deck, 'facets = "fixed"\n',
             'facets = "fixed"\ncomponents = "x"\n'), EXIT_INPUT,
             [r"the mesh is free in 2 of its 3 rigid motions \(translation in y and a rotation in the x-y plane\).*"
              r"components = \"xy\""],
             mesh=strip, command="check"))
    island_nodes = STRIP_NODES + [(9, 5, 0), (10, 6, 0), (11, 5, 1)]
    add(Case("a disconnected island", strip_deck, EXIT_INPUT,
             [r"the part of the mesh that holds node 9 at \(0\.005, 0\) m \(3 of 11 nodes, not connected to "
              r"the rest\) is free in 3 of its 3 rigid motions"],
             mesh=strip_mesh(nodes=island_nodes, triangles=STRIP_TRIANGLES + [(13, 9, 10, 11)]), command="check"))
    add(Case("an orphan node (in no triangle)", strip_deck, EXIT_INPUT,
             [AT_MESH_FILE + r": mesh '{mesh}': node 9 at \(0\.004, 0\.002\) m belongs to no triangle: it would "
              r"have no stiffness"], mesh=strip_mesh(nodes=STRIP_NODES + [(9, 4, 2)]), command="check"))
    add(Case("a triangle given twice", strip_deck, EXIT_INPUT,
             [AT_MESH_FILE + r": mesh '{mesh}': triangle 13 \(nodes 1, 2, 6\) repeats triangle 7: a cell given "
              r"twice counts twice"], mesh=strip_mesh(triangles=STRIP_TRIANGLES + [(13, 1, 2, 6)]), command="check"))
    add(Case("a flow on the clamped wall", edit(strip_deck, 'facets = "pressure"', 'facets = "fixed"'), EXIT_INPUT,
             ['{at:separation"\nfacets = |"fixed"}' + r": \[flow\] \(bernoulli_separation\) loads facets 'fixed', whose "
              r"nodes are all fixed by \[\[dirichlet\]\]: it would have no effect"], mesh=strip, command="check"))
    add(Case("a mesh scaled by 1e-30: the tolerance is met by u = 0", edit(strip_deck, "scale = 1e-3", "scale = 1e-33"),
             EXIT_INPUT, [r"deck\.toml: \[newton\] abs_tol = 1e-11 N/m is not small against this "
                          r"model's force scale [0-9.e+-]+ N/m.*Check \[mesh\] scale"], mesh=strip, command="check"))
    add(Case("Newmark gamma < 1/2", edit(strip_deck, "[[dirichlet]]", "[newmark]\ngamma = 0.4\n\n[[dirichlet]]"),
             EXIT_INPUT, [r"{at:0.4}: " + out_of_range("gamma", r"\[newmark\]", "0.4", "[0.5, 1]")], mesh=strip,
             command="check"))
    add(Case("Newmark beta absurd", edit(strip_deck, "[[dirichlet]]", "[newmark]\nbeta = 1e6\n\n[[dirichlet]]"),
             EXIT_INPUT, [r"{at:1e6}: " + out_of_range("beta", r"\[newmark\]", "1e+06", "(0, 1]")], mesh=strip,
             command="check"))
    add(Case("Newmark beta < gamma/2", edit(strip_deck, "[[dirichlet]]",
                                             "[newmark]\ngamma = 0.6\nbeta = 0.2\n\n[[dirichlet]]"),
             EXIT_INPUT, [r"{line:[newmark]}: \[newmark\] beta = 0\.2 is below gamma/2 = 0\.3: the scheme is then "
                          r"only conditionally stable"], mesh=strip, command="check"))
    add(Case("the contact correction without a reused Jacobian", edit(strip_deck, "[[dirichlet]]",
             "[newton]\njacobian = \"exact\"\ncontact_update = \"woodbury\"\n\n[[dirichlet]]"),
             EXIT_INPUT, [r'{at:"woodbury"}: ' r"\[newton\] contact_update = \"woodbury\" corrects a reused "
                          r"factorisation: it needs jacobian = \"reuse\" and secant = \"none\""], mesh=strip,
             command="check"))
    add(Case("contact plane below the fold (contact_offset > half_gap)", edit(m5_deck, "r_sep = 1.2\n",
             "r_sep = 1.2\ncontact_offset = 4e-4\n"), EXIT_INPUT,
             [r"\[flow\] \(bernoulli_separation\).*contact_offset = 0\.0004 m is larger than half_gap = 0\.0003 m: "
              r"the contact plane .* \(inside the fold at rest\)"], command="check"))

    # --- a --set of a named value the deck does not have is a typo, not a new value ---------
    for cmd in ("check", "run"):
        add(Case(f"{cmd} --set params.V (the deck has v)", m5_deck, EXIT_INPUT,
                 [r"unknown named value in override '--set params\.V=1\.0': the deck .*deck\.toml has no 'V' in "
                  r"\[params\]; did you mean 'v'\? Its named values: nu, v"],
                 command=cmd, extra=["--set", "params.V=1.0"]))

    # --- everything the run can know before the first step is checked by `check` -----------
    glottal = '[[postprocess]]\ntype = "glottal_width"\n\n'
    add(Case("a postprocessor given twice", edit(m5_deck, "[contact]", glottal + glottal + "[contact]"), EXIT_INPUT,
             [r"\[\[postprocess\]\] #2 \(glottal_width\) repeats \[\[postprocess\]\] #1 \(glottal_width\) with "
              r"the same parameters"], command="check"))
    def failed_summary_kept(out: str):
        summary = json.load(open(os.path.join(out, "summary.json")))
        if summary.get("status") != "failed" or "spl_db" not in summary.get("failure", ""):
            raise Failure(f"summary status {summary.get('status')!r}, failure {summary.get('failure')!r}")
        if not os.path.exists(os.path.join(out, "timeseries.csv")):
            raise Failure("the time steps' timeseries.csv is gone")

    spl = '[[postprocess]]\ntype = "spl"\nr = {}\n\n'
    add(Case("two postprocessors writing one summary key (known only at the end)",
             edit(edit(m5_deck, "[contact]", spl.format(1.0) + spl.format(2.0) + "[contact]"), "[mesh]",
                  "[static]\nload_steps = 30\n\n[mesh]"), EXIT_INPUT,
             [r"\[\[postprocess\]\] #2 \(spl\) writes the summary key 'spl_db', which \[\[postprocess\]\] #1 "
              r"\(spl\) wrote already"], check=failed_summary_kept, keeps_results=True))
    add(Case("two probes with one column name", edit(m5_deck, "[[dirichlet]]",
             '[output]\nprobes = "separation-inf, separation-inf"\n\n[[dirichlet]]'), EXIT_INPUT,
             [r"the timeseries column 'u_x_separation-inf_m' would be written twice: by \[output\] probes "
              r"\('separation-inf'\) and by \[output\] probes"], command="check"))


# ---------------------------------------------------------------------------------------------
# Running


class Failure(Exception):
    pass


def expand(pattern: str, deck_path: str, deck_text: str, mesh_path: str) -> str:
    def sub(m):
        kind, arg = m.group(1), m.group(2)
        if kind == "mesh":
            return re.escape(mesh_path)
        if kind == "line":
            return re.escape(f"{deck_path}:{pos(deck_text, arg).split(':')[0]}:") + r"\d+"
        return re.escape(f"{deck_path}:{pos(deck_text, arg)}")

    return re.sub(r"\{(at|line|mesh)(?::([^}]*))?\}", sub, pattern)


def leftovers(folder: str) -> List[str]:
    found = []
    for root, _, files in os.walk(folder):
        for f in files:
            if f in RESULT_NAMES or f.endswith((".vtu", ".pvd", ".csv", ".json")):
                found.append(os.path.relpath(os.path.join(root, f), folder))
    return sorted(found)


def run_case(c: Case, folder: str):
    deck_text = c.deck()
    deck_path = os.path.join(folder, "deck.toml")
    mesh_path = os.path.join(folder, "mesh.msh")
    with open(deck_path, "w") as f:
        f.write(deck_text)
    if c.mesh is not None:
        with open(mesh_path, "w") as f:
            f.write(c.mesh)
    out = os.path.join(folder, "out")
    argv = [args.vfsim, c.command, deck_path] + (["-o", out, "-q"] if c.command == "run" else []) + c.extra
    env = dict(os.environ)
    env.pop("VFSIM_PLUGIN_PATH", None)
    r = subprocess.run(argv, capture_output=True, text=True, env=env, timeout=300)
    if args.verbose:
        print(f"      $ {' '.join(argv)}\n      exit {r.returncode}; stderr: {r.stderr.strip()[:600]}")
    try:
        if r.returncode != c.code:
            raise Failure(f"exit status {r.returncode}, expected {c.code}")
        for p in c.stderr:
            p = expand(p, deck_path, deck_text, mesh_path)
            if not re.search(p, r.stderr):
                raise Failure(f"stderr does not match /{p}/")
        if c.keeps_results:
            c.check(out)
        elif c.code != EXIT_OK:
            if leftovers(out):
                raise Failure(f"a refused deck left result files in {out}: {', '.join(leftovers(out))}")
        elif c.check:
            c.check(out)
    except Failure as e:
        raise Failure(f"{e}\n  command: {' '.join(argv)}\n  exit status: {r.returncode}\n"
                      f"  stderr: {r.stderr.strip()[:3000]}") from None


def slug(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_")[:60]


def main() -> int:
    global args
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("vfsim")
    ap.add_argument("source_dir")
    ap.add_argument("scratch_dir")
    ap.add_argument("-k", dest="select", default="", help="run only the cases whose name contains this")
    ap.add_argument("-v", dest="verbose", action="store_true", help="print every command and its stderr")
    args = ap.parse_args()
    args.vfsim = os.path.abspath(args.vfsim)
    args.source_dir = os.path.abspath(args.source_dir)
    args.scratch_dir = os.path.abspath(args.scratch_dir)
    shutil.rmtree(args.scratch_dir, ignore_errors=True)
    os.makedirs(args.scratch_dir)
    build_cases()

    failures, count = [], 0
    for i, c in enumerate(CASES):
        if args.select and args.select not in c.name:
            continue
        count += 1
        folder = os.path.join(args.scratch_dir, f"{i:02d}_{slug(c.name)}")
        os.makedirs(folder)
        try:
            run_case(c, folder)
            print(f"ok    {c.name}")
        except Failure as e:
            failures.append(c.name)
            print(f"FAIL  {c.name}\n  {e}")
        except Exception:
            failures.append(c.name)
            print(f"FAIL  {c.name}\n{traceback.format_exc()}")
    print(f"\n{count - len(failures)} of {count} bad-value cases passed")
    for f in failures:
        print(f"  failed: {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
