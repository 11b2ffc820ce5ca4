#!/usr/bin/python3
"""`vfsim schema` and `vfsim describe`.

    check_schema.py VFSIM SOURCE_DIR SCRATCH_DIR

1. `vfsim schema -o SCRATCH/deck.schema.json` writes a valid JSON Schema (draft 2020-12);
2. every shipped deck (inputs/decks/*.toml, tests/validation/reference_nu045.toml), read with
   tomllib and converted to JSON, validates against it;
3. decks with a misspelt key (in a plugin table, a kernel section, at the top level), an
   unknown type, a value out of range, a wrong type or a malformed ${...} reference fail it;
4. `vfsim describe` (no argument) prints every registered type, every parameter of each with
   its unit (the types and parameters are taken from the schema's definitions);
5. `vfsim schema` without -o writes the same schema to standard output.
Needs python3-jsonschema (Debian package); tomllib needs Python >= 3.11.
"""
import copy
import glob
import json
import os
import re
import subprocess
import sys
import tomllib

try:
    import jsonschema
except ImportError:
    print("python3-jsonschema is missing (apt-get install python3-jsonschema)")
    sys.exit(1)


class Checks:
    def __init__(self):
        self.failed = []

    def __call__(self, ok, what):
        print(("  ok    " if ok else "  FAIL  ") + what, flush=True)
        if not ok:
            self.failed.append(what)
        return ok


def as_json(obj):
    """TOML data as JSON text and back (what a JSON-based tool would see)."""
    return json.loads(json.dumps(obj))


def errors(validator, deck):
    return sorted(validator.iter_errors(as_json(deck)), key=lambda e: list(e.absolute_path))


def main() -> int:
    vfsim, source, scratch = sys.argv[1:4]
    os.makedirs(scratch, exist_ok=True)
    check = Checks()
    env = dict(os.environ)
    env.pop("VFSIM_PLUGIN_PATH", None)

    # 1. the schema itself
    path = os.path.join(scratch, "deck.schema.json")
    r = subprocess.run([vfsim, "schema", "-o", path], capture_output=True, text=True, env=env)
    if not check(r.returncode == 0 and os.path.exists(path), f"vfsim schema -o {path} (exit {r.returncode}) {r.stderr}"):
        return 1
    schema = json.load(open(path))
    try:
        jsonschema.Draft202012Validator.check_schema(schema)
        check(True, "the schema is a valid draft 2020-12 JSON Schema")
    except jsonschema.SchemaError as e:
        check(False, f"the schema is a valid JSON Schema: {e.message}")
        return 1
    v = jsonschema.Draft202012Validator(schema)
    stdout = subprocess.run([vfsim, "schema"], capture_output=True, text=True, env=env).stdout
    check(json.loads(stdout) == schema, "vfsim schema without -o prints the same schema")

    # 2. every shipped deck validates
    decks = sorted(glob.glob(os.path.join(source, "inputs", "decks", "*.toml")))
    decks.append(os.path.join(source, "tests", "validation", "reference_nu045.toml"))
    loaded = {}
    for d in decks:
        with open(d, "rb") as f:
            loaded[d] = tomllib.load(f)
        errs = errors(v, loaded[d])
        check(not errs, f"{os.path.relpath(d, source)} validates"
              + "".join(f"\n          {list(e.absolute_path)}: {e.message[:300]}" for e in errs[:5]))

    # 3. broken variants of the default deck fail, each for its reason
    base = loaded[os.path.join(source, "inputs", "decks", "m5_swelling.toml")]

    def variant(edit):
        d = copy.deepcopy(base)
        edit(d)
        return d

    def rename(table, old, new):
        table[new] = table.pop(old)

    bad = {
        "misspelt key in [flow] (p_sbu)": lambda d: rename(d["flow"], "p_sub", "p_sbu"),
        "misspelt key in a material (nuu)": lambda d: rename(d["region"][0]["material"], "nu", "nuu"),
        "misspelt key in [time] (t_edn)": lambda d: rename(d["time"], "t_end", "t_edn"),
        "misspelt top-level section [outptu]": lambda d: rename(d, "output", "outptu"),
        "misspelt key in [[region]] (cels)": lambda d: rename(d["region"][1], "cells", "cels"),
        "unknown material type": lambda d: d["region"][0]["material"].update(type="swelling_svx"),
        "E out of range (E = -1)": lambda d: d["region"][1]["material"].update(E=-1.0),
        "nu at its open bound (nu = 0.5)": lambda d: d["region"][1]["material"].update(nu=0.5),
        "wrong type (load_steps = \"30\")": lambda d: d["static"].update(load_steps="30"),
        "enum value not allowed (stiffness_law = cubic)": lambda d: d["region"][0]["material"].update(stiffness_law="cubic"),
        "malformed reference (\"${1v}\")": lambda d: d["region"][0]["material"].update(v="${1v}"),
        "missing required key (contact k)": lambda d: d["contact"].pop("k"),
        "flow key of another flow type (r_sep in bernoulli_fixed_separation)":
            lambda d: d["flow"].update(type="bernoulli_fixed_separation"),
    }
    for what, edit in bad.items():
        errs = errors(v, variant(edit))
        check(bool(errs), f"rejected: {what}" + (f"  [{errs[0].message[:120]}]" if errs else ""))
    good = {
        "swapped laws (swelling_neohookean, bernoulli_fixed_separation without r_sep)":
            lambda d: (d["region"][0]["material"].update(type="swelling_neohookean"),
                       d["region"][1]["material"].update(type="swelling_neohookean"),
                       d.__setitem__("flow", {"type": "bernoulli_fixed_separation", "facets": "pressure",
                                              "p_sub": 300.0})),
        "a ${name} reference where a number is expected": lambda d: d["flow"].update(p_sub="${v}"),
    }
    for what, edit in good.items():
        errs = errors(v, variant(edit))
        check(not errs, f"accepted: {what}" + "".join(f"\n          {e.message[:200]}" for e in errs[:3]))

    # 4. vfsim describe prints every type and every parameter with its unit
    r = subprocess.run([vfsim, "describe"], capture_output=True, text=True, env=env)
    check(r.returncode == 0, f"vfsim describe (no argument) exits 0 ({r.returncode})")
    text = r.stdout
    sections = {m.group(1): m.start() for m in re.finditer(r"^## `([^`]+)`", text, re.M)}
    types = 0
    for name, d in schema["$defs"].items():
        if "." not in name:
            continue
        types += 1
        type_name = name.split(".", 1)[1]
        if not check(type_name in sections, f"describe lists {type_name}"):
            continue
        start = sections[type_name]
        end = min([p for p in sections.values() if p > start] + [len(text)])
        body = text[start:end]
        missing = []
        for key, prop in d["properties"].items():
            if key in ("type", "facets"):
                continue
            unit = re.search(r"\[([^\]]+)\]$", prop.get("description", ""))
            row = re.search(r"^\| `" + re.escape(key) + r"` \| [^|]+ \| ([^|]+) \|", body, re.M)
            if not row or (unit and row.group(1).strip() != unit.group(1)) or not prop.get("description"):
                missing.append(key)
        check(not missing, f"describe {type_name}: every parameter with unit and doc"
              + (f" (missing/wrong: {missing})" if missing else f" ({len(d['properties']) - 1} keys)"))
    check(types >= 8, f"the schema describes {types} plugin types (>= the 8 shipped laws)")

    print(f"\n{len(check.failed)} check(s) failed" if check.failed else "\nall schema checks passed")
    return 1 if check.failed else 0


if __name__ == "__main__":
    sys.exit(main())
