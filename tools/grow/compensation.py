"""The compensation solve of a growth step (physics-spec-3d-growth.md B5): Newton on the
subglottal-pressure increment x (Pa) so that the voice output y(v, x) (Pa) equals the target y*.

    r_k = y* − y(v, x_k);  converged when |r_k| ≤ abs_tol or |r_k|/|r_0| ≤ rel_tol (or r_0 = 0);
    failed when r_k is NaN, when k > max_iterations, or when k ≥ w and |r_{k−w}| < |r_k|
    (w = divergence_window); otherwise J_k = [y(v, x_k + h) − y(v, x_k)]/h from one extra run
    and x_{k+1} = x_k + r_k/J_k.
`voice(x, k, fd)` runs (or reads back) one voicing run and returns its y; the runs are
deterministic, so a resumed solve replays the finished runs from their folders and reaches the
same iterates bit for bit.
"""

import math


class CompensationFailed(Exception):
    pass


def compensate(voice, target, x0, abs_tol, rel_tol, max_iterations, divergence_window, fd_step, log):
    """(x, k, y, residuals): the converged input, its iteration, its output and |r_0| … |r_k|."""
    x = x0
    residuals = []
    k = 0
    while True:
        y = voice(x, k, False)
        r = target - y
        if math.isnan(r):
            raise CompensationFailed(f"iteration {k}: the voice output is NaN at x = {x!r} Pa")
        residuals.append(abs(r))
        r0 = residuals[0]
        converged = abs(r) <= abs_tol or r0 == 0 or abs(r) / r0 <= rel_tol
        log(f"iteration {k}: x = {x:+.6g} Pa, y = {y:.9g} Pa, |r| = {abs(r):.3e} Pa" + (" (converged)" if converged else ""))
        if converged:
            return x, k, y, residuals
        if k > max_iterations:
            raise CompensationFailed(f"no convergence after {k} updates (|r| = {abs(r):.3e} Pa)")
        if k >= divergence_window and residuals[k - divergence_window] < abs(r):
            raise CompensationFailed(
                f"diverging: |r_{k}| = {abs(r):.3e} Pa > |r_{k - divergence_window}| = "
                f"{residuals[k - divergence_window]:.3e} Pa"
            )
        y_fd = voice(x + fd_step, k, True)
        J = (y_fd - y) / fd_step
        if not (math.isfinite(J) and J != 0):
            raise CompensationFailed(f"iteration {k}: the slope dy/dx = {J!r} (Pa per Pa) cannot be used")
        x = x + r / J
        k += 1
