#!/usr/bin/python3
"""Every kernel section declared once: the readers of the section table agree with it.

    check_sections.py DUMP_SECTIONS VFSIM SOURCE_DIR SCRATCH_DIR

DUMP_SECTIONS prints the table (kernel/src/input/sections.hpp) itself. Against it:
1. `vfsim schema`: the top-level properties are exactly the table's sections, in its order, the
   required ones required; each section (an array one as "one table or an array of them") has
   exactly the section's keys with the table's defaults and required keys; a plugin section is
   the oneOf of its kind, and every type of that kind carries the section's own keys;
2. `vfsim describe NAME` prints every key of the section with the table's default (and
   `vfsim describe` alone prints every section);
3. validation: a deck that sets every key of every section (defaults written out) is valid;
   the same deck with an unknown key in any one section is refused with file:line:col of that
   key (in [params], where any name is a value, it is accepted); an unknown section too; and the
   resolved deck of a run whose deck sets no optional key holds every default of the table.
The base deck is inputs/decks/m5_swelling.toml on the coarse M5 mesh, with the sections it
lacks filled in below; a section added to the table without a value here fails the test.
"""
import copy
import json
import os
import re
import subprocess
import sys
import tomllib


class Checks:
    def __init__(self):
        self.failed = []

    def __call__(self, ok, what):
        print(("  ok    " if ok else "  FAIL  ") + what, flush=True)
        if not ok:
            self.failed.append(what)
        return ok


# Entries for the sections the base deck does not have (required keys only).
FILL = {
    "plugins": {},
    "newmark": {},
    "traction": [{"facets": "pressure", "value": [0.0, 0.0]}],
    "model": {},
    "failure": {},
}
# Optional keys a deck needs all the same: a [[dirichlet]] names either its facets or its points.
KEEP = {("dirichlet", "facets"), ("contact", "plane_from"), ("flow", "facets")}
BOGUS = "bogus_key"


# --- a small TOML writer that knows the line of every key -------------------------------------

def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(v)


def write_deck(deck, path, bogus_in=None):
    """Writes `deck` (section name -> table or list of tables) as TOML; with `bogus_in`, the
    first entry of that section starts with `bogus_key = 1`. Returns that key's line (or 0)."""
    lines, bogus_line = [], 0
    for name, body in deck.items():
        entries = body if isinstance(body, list) else [body]
        for i, entry in enumerate(entries):
            lines.append(f"[[{name}]]" if isinstance(body, list) else f"[{name}]")
            if name == bogus_in and i == 0:
                lines.append(f"{BOGUS} = 1")
                bogus_line = len(lines)
            for k, v in entry.items():
                lines.append(f"{k} = {toml_value(v)}")
            lines.append("")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    return bogus_line


# --- the three readers --------------------------------------------------------------------------

def unwrap_array(node):
    """An array section is anyOf [item, array of item]; returns item (None if not that shape)."""
    alts = node.get("anyOf", [])
    if len(alts) == 2 and alts[1].get("type") == "array" and alts[1].get("items") == alts[0]:
        return alts[0]
    return None


def resolve(schema, node):
    ref = node.get("$ref", "")
    return schema["$defs"][ref.split("/")[-1]] if ref.startswith("#/$defs/") else None


def slug(kind):
    return kind.replace(" ", "_")


def check_schema(check, schema, table):
    props = schema["properties"]
    check(list(props) == [s["name"] for s in table],
          f"schema: the top-level keys are the table's sections in order ({len(table)})")
    check(schema.get("required") == [s["name"] for s in table if s["required"]],
          f"schema: required sections {schema.get('required')}")
    for s in table:
        node = props.get(s["name"])
        if node is None:
            continue
        item = unwrap_array(node) if s["array"] else node
        if not check(item is not None, f"schema {s['heading']}: {'an array of tables' if s['array'] else 'a table'}"):
            continue
        if s["content"] == "values":
            check(item.get("type") == "object" and "additionalProperties" in item and "properties" not in item,
                  f"schema {s['heading']}: free-form named values")
            continue
        if s["content"] == "libraries":
            check(list(item.get("properties", {})) == s["own_keys"] and item.get("additionalProperties") is False,
                  f"schema {s['heading']}: exactly the keys {s['own_keys']}")
            continue
        if s["content"] == "plugin":
            kind_def = resolve(schema, item)
            ok = kind_def is not None and item["$ref"].endswith("/" + slug(s["plugin_kind"]))
            if not check(ok, f"schema {s['heading']}: the {s['plugin_kind']} types"):
                continue
            types = [resolve(schema, r) for r in kind_def.get("oneOf", [])]
            bad = []
            for t in types:
                p = t["properties"]
                for spec in s["params"]:
                    if spec["name"] not in p or p[spec["name"]].get("default") != spec["default"] or \
                            (spec["name"] in t.get("required", [])) != (spec["default"] is None):
                        bad.append(f"{p['type'].get('const')}.{spec['name']}")
                if "type" not in t.get("required", []):
                    bad.append(f"{p['type'].get('const')}.type")
            check(types and not bad, f"schema {s['heading']}: every one of {len(types)} types has type and "
                  f"{[x['name'] for x in s['params']]}" + (f" (wrong: {bad})" if bad else ""))
            continue
        p = item.get("properties", {})
        check(list(p) == s["own_keys"] and item.get("additionalProperties") is False,
              f"schema {s['heading']}: exactly the keys {s['own_keys']}" + ("" if list(p) == s["own_keys"] else f" (schema: {list(p)})"))
        bad = [x["name"] for x in s["params"] if x["name"] in p and (p[x["name"]].get("default") != x["default"] or
               (x["name"] in item.get("required", [])) != (x["default"] is None))]
        bad += [t["key"] for t in s["sub_tables"] if t["key"] in p and
                (p[t["key"]].get("$ref") != "#/$defs/" + slug(t["kind"]) or (t["key"] in item.get("required", [])) != t["required"])]
        check(not bad, f"schema {s['heading']}: defaults and required keys as in the table" + (f" (wrong: {bad})" if bad else ""))


def default_matches(cell, spec):
    d = spec["default"]
    if d is None:
        return cell == "required"
    if isinstance(d, bool):
        return cell == ("true" if d else "false")
    if isinstance(d, str):
        return cell == f'"{d}"'
    if isinstance(d, list):  # a real list: "[0, 1]"
        try:
            xs = [float(x) for x in cell.strip("[]").split(",")]
        except ValueError:
            return False
        return len(xs) == len(d) and all(abs(x - y) <= 1e-5 * abs(y) if y else x == 0 for x, y in zip(xs, d))
    try:
        x = float(cell)
    except ValueError:
        return False
    return abs(x - d) <= 1e-5 * abs(d) if d else x == 0


def check_describe(check, vfsim, env, table):
    r = subprocess.run([vfsim, "describe"], capture_output=True, text=True, env=env)
    heads = re.findall(r"^## `([^`]+)` \(kernel section\)$", r.stdout, re.M)
    check(r.returncode == 0 and heads == [s["heading"] for s in table],
          f"describe (no argument): every section in table order ({len(heads)})")
    for s in table:
        r = subprocess.run([vfsim, "describe", s["name"]], capture_output=True, text=True, env=env)
        rows = {m.group(1): m.group(2).strip()
                for m in re.finditer(r"^\| `([^`]+)` \| [^|]+ \| [^|]+ \| ([^|]+) \|", r.stdout, re.M)}
        ok = r.returncode == 0 and f"## `{s['heading']}` (kernel section)" in r.stdout
        keys_ok = list(rows) == s["own_keys"]
        bad = [x["name"] for x in s["params"] if not default_matches(rows.get(x["name"], ""), x)]
        bad += [t["key"] for t in s["sub_tables"] if rows.get(t["key"]) != ("required" if t["required"] else "–")]
        check(ok and keys_ok and not bad, f"describe {s['name']}: every key {s['own_keys']} with its default"
              + ("" if keys_ok else f" (printed: {list(rows)})") + (f" (wrong default: {bad})" if bad else ""))


def main() -> int:
    dump, vfsim, source, scratch = (os.path.abspath(a) for a in sys.argv[1:5])
    os.makedirs(scratch, exist_ok=True)
    check = Checks()
    env = dict(os.environ)
    env.pop("VFSIM_PLUGIN_PATH", None)
    table = json.loads(subprocess.run([dump], capture_output=True, text=True, check=True).stdout)
    check(len(table) >= 17 and len({s["name"] for s in table}) == len(table),
          f"the table has {len(table)} sections, each once")

    # 1. and 2.
    schema = json.loads(subprocess.run([vfsim, "schema"], capture_output=True, text=True, env=env, check=True).stdout)
    check_schema(check, schema, table)
    check_describe(check, vfsim, env, table)

    # 3. validation: the base deck with every section, every key of every section written out
    with open(os.path.join(source, "inputs", "decks", "m5_swelling.toml"), "rb") as f:
        base = tomllib.load(f)
    base["mesh"]["file"] = os.path.join(source, "inputs", "m5", "m5_ga3_cl1.00.msh")
    deck = {}
    for s in table:
        body = copy.deepcopy(base.get(s["name"], FILL.get(s["name"])))
        if not check(body is not None, f"the test has an entry for {s['heading']}"):
            continue
        deck[s["name"]] = body
    full = copy.deepcopy(deck)
    for s in table:
        if s["name"] not in full:
            continue
        body = full[s["name"]]
        for entry in body if isinstance(body, list) else [body]:
            for spec in s["params"]:
                if spec["default"] is not None:
                    entry.setdefault(spec["name"], spec["default"])
            for l in s["string_lists"]:
                entry.setdefault(l, [])
    path = os.path.join(scratch, "every_key.toml")
    write_deck(full, path)
    r = subprocess.run([vfsim, "check", path], capture_output=True, text=True, env=env)
    check(r.returncode == 0, f"check: a deck with every key of every section set is valid ({r.stderr.strip()[:300]})")

    for s in table:
        if s["name"] not in full:
            continue
        p = os.path.join(scratch, f"unknown_key_in_{s['name']}.toml")
        line = write_deck(full, p, bogus_in=s["name"])
        r = subprocess.run([vfsim, "check", p], capture_output=True, text=True, env=env)
        if s["content"] == "values":
            check(r.returncode == 0, f"check: any key is a named value in {s['heading']} ({r.stderr.strip()[:200]})")
            continue
        pattern = re.escape(os.path.basename(p)) + f":{line}:\\d+: unknown key '{BOGUS}'"
        check(r.returncode == 1 and re.search(pattern, r.stderr),
              f"check: an unknown key in {s['heading']} is refused at line {line} ({r.stderr.strip()[:200]})")
    p = os.path.join(scratch, "unknown_section.toml")
    d = copy.deepcopy(full)
    d["bogus_section"] = {"x": 1}
    write_deck(d, p)
    line = len(open(p).read().split("\n[bogus_section]")[0].split("\n")) + 1
    r = subprocess.run([vfsim, "check", p], capture_output=True, text=True, env=env)
    check(r.returncode == 1 and re.search(re.escape(os.path.basename(p)) + f":{line}:\\d+: unknown section 'bogus_section'",
                                          r.stderr), f"check: an unknown section is refused at line {line}")

    # The defaults validation fills in: a static run (t_end = 0, no swelling) of a deck that
    # sets no optional key; its deck.resolved.toml is written before the solve.
    bare = copy.deepcopy(deck)
    bare["params"]["v"] = 1.0
    for s in table:
        if s["name"] not in bare:
            continue
        body = bare[s["name"]]
        for entry in body if isinstance(body, list) else [body]:
            for spec in s["params"]:
                if spec["default"] is not None and (s["name"], spec["name"]) not in KEEP:
                    entry.pop(spec["name"], None)
    bare["time"]["t_end"] = 0.0
    path = os.path.join(scratch, "no_optional_key.toml")
    write_deck(bare, path)
    out = os.path.join(scratch, "no_optional_key")
    r = subprocess.run([vfsim, "run", path, "-o", out, "--quiet"], capture_output=True, text=True, env=env)
    resolved_path = os.path.join(out, "deck.resolved.toml")
    if check(os.path.exists(resolved_path), f"run of a deck without optional keys writes deck.resolved.toml "
             f"(exit {r.returncode}) {r.stderr.strip()[:200]}"):
        with open(resolved_path, "rb") as f:
            resolved = tomllib.load(f)
        bad = []
        for s in table:
            body = resolved.get(s["name"], [] if s["array"] else {})
            for entry in body if isinstance(body, list) else [body]:  # [flow] written as one table
                for spec in s["params"]:
                    if spec["default"] is not None and (s["name"], spec["name"]) not in KEEP and \
                            entry.get(spec["name"]) != spec["default"]:
                        bad.append(f"{s['name']}.{spec['name']} = {entry.get(spec['name'])!r} "
                                   f"(table: {spec['default']!r})")
        n = sum(1 for s in table for x in s["params"] if x["default"] is not None and (s["name"], x["name"]) not in KEEP)
        check(not bad, f"validation fills in the table's {n} defaults" + (f": {bad}" if bad else ""))

    print(f"\n{len(check.failed)} check(s) failed" if check.failed else "\nall section checks passed")
    return 1 if check.failed else 0


if __name__ == "__main__":
    sys.exit(main())
