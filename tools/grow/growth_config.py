"""The study file of `vfsim grow` (physics-spec-3d-growth.md B2), read and checked.

Units: SI, slow (tissue) time T in HOURS as in the spec. K_d in h⁻¹ per (W m⁻³) of the damage
field (the spec's CGS value × 10: 1 erg cm⁻³ s⁻¹ = 0.1 W m⁻³), K_h in h⁻¹, dT_max in h,
pressures in Pa, dt_v in s.

    deck = "../decks/m5_swelling.toml"        # base deck, relative to the study file
    set = ["params.m_slope=0.0"]               # --set overrides of every voicing run
    [growth]
    n_steps = 5                                # growth steps n = 0 … n_steps − 1
    n_t = 8192                                 # samples per voicing run: t_end = (n_t − 1) dt_v
    dt_v = 5e-5                                # s
    p_sub0 = 400.0                             # Pa (default: the deck's flow p_sub)
    K_d = 0.0                                  # h⁻¹ per (W m⁻³)
    K_h = 0.13862943611198905                  # h⁻¹ (ln 2 / 5 h)
    dv_max = 0.05                              # largest |Δv_c| per step
    dT_max = 1.0                               # h
    damage_field = "viscous_dissipation_mean_w_m3"   # cell array of averages.vtu
    swelling_regions = ["cover", "body"]       # regions whose v grows (B1: all)
    density = "reference"                      # "reference" (B1: ρ not updated) | "per_cell"
    planes = "reference"                       # "reference" (B1: Y_mid, Y_c of the unswollen fold) | "swollen"
    initial = { cover = 1.0, body = 1.0 }      # uniform v_0 per region (default 1)
    checkpoint_every = 1000                    # time steps between checkpoints of a voicing run
    [compensation]
    abs_tol = 1e-4                             # Pa
    rel_tol = 1e-8
    max_iterations = 10                        # failed when k > max_iterations
    divergence_window = 4                      # failed when k ≥ w and |r_{k−w}| < |r_k|
    fd_step = 10.0                             # Pa
"""

import math
import os
import tomllib

GROWTH_KEYS = {
    "n_steps": (int, 1),
    "n_t": (int, 8192),
    "dt_v": (float, 5e-5),
    "p_sub0": (float, None),
    "K_d": (float, 0.0),
    "K_h": (float, math.log(2) / 5),
    "dv_max": (float, 0.05),
    "dT_max": (float, 1.0),
    "damage_field": (str, "viscous_dissipation_mean_w_m3"),
    "swelling_regions": (list, None),
    "density": (str, "reference"),
    "planes": (str, "reference"),
    "initial": (dict, {}),
    "checkpoint_every": (int, 1000),
}
COMPENSATION_KEYS = {
    "abs_tol": (float, 1e-4),
    "rel_tol": (float, 1e-8),
    "max_iterations": (int, 10),
    "divergence_window": (int, 4),
    "fd_step": (float, 10.0),
}
CHOICES = {"density": ("reference", "per_cell"), "planes": ("reference", "swollen")}


class StudyError(Exception):
    pass


def _section(table, keys, where, path):
    out = {}
    for k in table:
        if k not in keys:
            raise StudyError(f"{path}: unknown key '{k}' in {where}; valid keys: {', '.join(keys)}")
    for k, (kind, default) in keys.items():
        if k not in table:
            out[k] = default
            continue
        x = table[k]
        if kind is float and isinstance(x, int) and not isinstance(x, bool):
            x = float(x)
        if not isinstance(x, kind) or isinstance(x, bool):
            raise StudyError(f"{path}: {where}.{k} must be a {kind.__name__}, got {x!r}")
        out[k] = x
    return out


def read_study(path):
    """The study as a dict; raises StudyError naming the file and the key."""
    try:
        with open(path, "rb") as f:
            doc = tomllib.load(f)
    except OSError as e:
        raise StudyError(f"{path}: cannot read: {e.strerror}")
    except tomllib.TOMLDecodeError as e:
        raise StudyError(f"{path}: {e}")
    for k in doc:
        if k not in ("deck", "set", "growth", "compensation"):
            raise StudyError(f"{path}: unknown key '{k}'; valid keys: deck, set, growth, compensation")
    if not isinstance(doc.get("deck"), str):
        raise StudyError(f"{path}: 'deck' (the base deck, relative to the study file) is required")
    study = {
        "file": os.path.abspath(path),
        "deck": os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), doc["deck"])),
        "set": doc.get("set", []),
    }
    if not isinstance(study["set"], list) or not all(isinstance(s, str) for s in study["set"]):
        raise StudyError(f"{path}: 'set' must be a list of \"key=value\" strings")
    study["growth"] = g = _section(doc.get("growth", {}), GROWTH_KEYS, "[growth]", path)
    study["compensation"] = c = _section(doc.get("compensation", {}), COMPENSATION_KEYS, "[compensation]", path)
    for k, allowed in CHOICES.items():
        if g[k] not in allowed:
            raise StudyError(f"{path}: [growth].{k} = {g[k]!r}; one of {', '.join(allowed)}")
    positive = [("n_steps", g), ("n_t", g), ("dt_v", g), ("dv_max", g), ("dT_max", g), ("checkpoint_every", g)]
    positive += [("fd_step", c), ("max_iterations", c), ("divergence_window", c)]
    for k, sec in positive:
        if not sec[k] > 0:
            raise StudyError(f"{path}: {k} must be > 0, got {sec[k]}")
    if g["n_t"] < 2:
        raise StudyError(f"{path}: [growth].n_t must be at least 2 samples")
    for k in ("K_d", "K_h"):
        if not (math.isfinite(g[k]) and g[k] >= 0):
            raise StudyError(f"{path}: [growth].{k} must be finite and >= 0, got {g[k]}")
    for k, x in g["initial"].items():
        if not isinstance(x, (int, float)) or not x > 0:
            raise StudyError(f"{path}: [growth].initial.{k} must be a positive number, got {x!r}")
    return study


def parse_override(text):
    """('dotted.key', value) of a "key=value" override (value as TOML)."""
    key, sep, value = text.partition("=")
    if not sep:
        raise StudyError(f"override '{text}' is not key=value")
    try:
        return key.strip(), tomllib.loads("x = " + value)["x"]
    except tomllib.TOMLDecodeError:
        return key.strip(), value
