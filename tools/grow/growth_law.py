"""The growth step of a growth study (physics-spec-3d-growth.md B6): explicit Euler in slow time.

    R_d,c = K_d D_c          (h⁻¹; D_c the damage rate of the compensated run, W m⁻³)
    R_h,c = −K_h (v_c − 1)   (h⁻¹)
    ΔT    = min(ΔT_max, dv_max / max_c |R_c|)   (h; ΔT_max when R ≡ 0)
    v'_c  = v_c + ΔT R_c     on every swelling cell, no clipping; T' = T + ΔT
Cells that do not swell (not in a swelling region) keep R = 0 and v = their value.
"""


def growth_step(v, damage, swelling, K_d, K_h, dv_max, dT_max):
    """(R_d, R_h, ΔT, v_next): lists per cell; `swelling[c]` says whether cell c grows."""
    n = len(v)
    R_d = [K_d * damage[c] if swelling[c] else 0.0 for c in range(n)]
    R_h = [-K_h * (v[c] - 1.0) if swelling[c] else 0.0 for c in range(n)]
    R = [R_d[c] + R_h[c] for c in range(n)]
    peak = max(abs(r) for r in R)
    dT = dT_max if peak == 0 else min(dT_max, dv_max / peak)
    v_next = [v[c] + dT * R[c] for c in range(n)]
    return R_d, R_h, dT, v_next
