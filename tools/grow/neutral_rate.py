"""The linearised growth rate of a growth study (physics-spec-3d-growth.md B9): the damage-rate
constant K* above which swelling grows, from three voicing runs in DIR/neutral/:
  base      v ≡ 1, p_sub0                       → D⁰ (W m⁻³ per cell), y⁰ (Pa), SPL⁰ (dB)
  swollen   cover v = 1 + κ D⁰ with cover mean 1 + dv (A11; body 1), p_sub0   → D^α, y^α
  pressure  v ≡ 1, p_sub0 + dp                  → D^p, y^p
  δv = v_swollen − 1, α = ‖δv‖₂ (plain Euclidean norm over cells), ê = δv/α,
  dp/dα = −(∂y/∂α)/(∂y/∂p) (y held constant), Δ_c = ∂D_c/∂p · dp/dα + ∂D_c/∂α,
  K* = K_h/(ê·Δ)   (h⁻¹ per W m⁻³, as K_d);  also (b + K_h)/(ê·Δ) for b = 1 and −0.1 h⁻¹.
Projecting dv/dT = K D − K_h(v − 1) on ê gives dα/dT ≈ (K ê·Δ − K_h) α: growth when K > K*.
The reference's notebook holds SPL (whole record) constant instead of y (the last half's
p_rms, which the compensation holds): both are reported, K* from y first.
"""

import json
import os

from growth_fields import read_cell_array, write_values
from growth_mesh import volume_mean


def _distribute(d0, mesh, mean):
    """A11: cover v_c = 1 + κ D_c, Σ V_c v_c = mean V_cover; other cells 1."""
    cover = mesh.cells_of("cover")
    vol = sum(mesh.measure[c] for c in cover)
    weighted = sum(mesh.measure[c] * d0[c] for c in cover)
    kappa = (mean - 1) * vol / weighted
    v = [1.0] * len(d0)
    for c in cover:
        v[c] = 1 + kappa * d0[c]
    return v


def neutral_rate(driver, dv=0.01, dp=10.0):
    g = driver.study["growth"]
    field = g["damage_field"]
    base = os.path.join(driver.out, "neutral")
    os.makedirs(base, exist_ok=True)
    ones = os.path.join(base, "ones.txt")
    write_values(ones, [1.0] * len(driver.model.v0), keep_if_equal=True)

    def run(name, swelling, x):
        y, s = driver.voice(os.path.join(base, name), swelling, x, f"[neutral {name}]")
        return y, s["spl_db"], read_cell_array(os.path.join(base, name, "averages.vtu"), field)

    y0, spl0, d0 = run("base", ones, 0.0)
    mesh = driver.model.mesh
    v = _distribute(d0, mesh, 1 + dv)
    swollen = os.path.join(base, "swollen.txt")
    write_values(swollen, v, keep_if_equal=True)
    ya, spla, da = run("swollen", swollen, 0.0)
    yp, splp, dp_field = run("pressure", ones, dp)
    dvec = [x - 1 for x in v]
    alpha = sum(x * x for x in dvec) ** 0.5
    e = [x / alpha for x in dvec]
    out = {"alpha": alpha, "dv_mean_cover": dv, "dp_pa": dp, "K_h_per_h": g["K_h"], "damage_field": field}
    for name, (o0, oa, op) in (("y", (y0, ya, yp)), ("spl", (spl0, spla, splp))):
        dp_dalpha = -((oa - o0) / alpha) / ((op - o0) / dp)
        delta = [(dp_field[c] - d0[c]) / dp * dp_dalpha + (da[c] - d0[c]) / alpha for c in range(len(d0))]
        proj = sum(e[c] * delta[c] for c in range(len(d0)))
        out[name] = {
            "dp_dalpha_pa": dp_dalpha,
            "e_dot_delta_w_m3": proj,
            "K_star": g["K_h"] / proj,
            "K_b1": (1 + g["K_h"]) / proj,
            "K_b_minus_0.1": (-0.1 + g["K_h"]) / proj,
        }
    out["y0_pa"], out["y_swollen_pa"], out["y_pressure_pa"] = y0, ya, yp
    out["damage_cover_mean_w_m3"] = volume_mean(d0, mesh.measure, mesh.cells_of("cover"))
    with open(os.path.join(driver.out, "neutral.json"), "w", encoding="utf-8") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    return out
