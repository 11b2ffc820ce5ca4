#!/usr/bin/env python3
"""vfsim grow: a swelling-growth ("vicious cycle") study, physics-spec-3d-growth.md Part B.

    vfsim grow STUDY.toml [-o DIR] [--quiet]      (runs /usr/bin/python3 -I grow_study.py …)
    vfsim grow STUDY.toml -o DIR --neutral        the linearised growth rate K* (neutral_rate.py, B9)

Every growth step n = 0 … n_steps − 1 (slow time T in hours):
  1. the compensated voicing run (compensation.py, B5): Newton on x = Δp_sub (Pa) so that the
     voice output y = p_rms of the last half of the record (Pa, B4; the spl postprocessor's
     p_rms_last_half_pa) equals the target y* = y of the unswollen model at p_sub0;
  2. the damage rate D_c of that run (a cell array of its averages.vtu, all cells), the rates
     and the step ΔT (growth_law.py, B6), v_{n+1}.
Folders (each voicing run a normal `vfsim run` folder, voicing.py):
  DIR/study.json              the study as resolved (a rerun with other parameters is refused)
  DIR/target/                 the target run (v ≡ 1, x = 0) when v_0 ≢ 1; else steps/000/run_k0
  DIR/steps/NNN/swelling.txt  v_n per mesh cell (17 significant digits: exact round trip), the
                              field the voicing runs read (cell_parameter_rule = "file")
  DIR/steps/NNN/run_kK/       the voicing run of compensation iteration K (x_K); fd_kK/ its
                              finite-difference run (x_K + fd_step)
  DIR/steps/NNN/voicing       → the converged run_kK (symlink)
  DIR/steps/NNN/rates.csv     per cell: region, measure, v_n, D, R_d, R_h, v_{n+1} (17 digits)
  DIR/steps/NNN/swelling_next.txt   v_{n+1}
  DIR/steps/NNN/step.json     T, ΔT, p_sub, x, y*, y, iterations, residuals (written last: the
                              step is finished when it exists); timing.json: wall times
  DIR/growth.csv              one row per finished step (growth_table.py)
Resume: rerun the same command. Finished steps are read back, the unfinished step replays its
finished voicing runs from their folders and continues an interrupted run from its checkpoint;
the result is bit for bit an uninterrupted study's. SIGINT/SIGTERM: the running voicing run
finishes its time step and checkpoints, growth.csv is written, exit 130/143.
Exit status: 0 done, 1 bad study/deck or a failed voicing run, 2 usage, 3 compensation failed,
4 … interrupted (128 + signal), 7 another `vfsim grow` is writing into DIR.
"""

import argparse
import fcntl
import json
import os
import sys
import time
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # -I leaves the script's folder out

from compensation import CompensationFailed, compensate  # noqa: E402
from growth_config import StudyError, parse_override, read_study  # noqa: E402
from growth_fields import read_cell_array, read_values, write_values  # noqa: E402
from growth_law import growth_step  # noqa: E402
from growth_mesh import CellMesh, volume_mean  # noqa: E402
from growth_table import write_growth_csv  # noqa: E402
from voicing import Interrupted, RunFailed, SignalState, run_voicing  # noqa: E402

PROG = "vfsim grow"


def log(msg):
    print(f"{PROG}: {msg}", file=sys.stderr, flush=True)


class Model:
    """What the driver needs from the base deck: the swelling regions, the spl postprocessor,
    p_sub0, the mesh, and the --set overrides of a voicing run."""

    def __init__(self, study):
        self.study = study
        g = study["growth"]
        with open(study["deck"], "rb") as f:
            deck = tomllib.load(f)
        overrides = dict(parse_override(o) for o in study["set"])
        deck_dir = os.path.dirname(study["deck"])
        mesh_file = overrides.get("mesh.file", deck.get("mesh", {}).get("file"))
        if not isinstance(mesh_file, str):
            raise StudyError(f"{study['deck']}: [mesh] file is missing")
        self.mesh = CellMesh(os.path.normpath(os.path.join(deck_dir, mesh_file)))
        regions = deck.get("region", [])
        self.region_names = [r.get("cells", "") for r in regions]
        swelling = g["swelling_regions"]
        if swelling is None:
            swelling = [r.get("cells") for r in regions if "v" in r.get("material", {})]
        for name in swelling:
            if name not in self.region_names:
                raise StudyError(
                    f"{study['file']}: [growth].swelling_regions names '{name}'; the deck's regions: "
                    + ", ".join(self.region_names)
                )
            if "v" not in regions[self.region_names.index(name)].get("material", {}):
                raise StudyError(f"{study['file']}: the material of region '{name}' has no swelling ratio v")
        self.swelling_regions = swelling
        for name in g["initial"]:
            if name not in self.region_names:
                raise StudyError(f"{study['file']}: [growth].initial names '{name}', not a region of the deck")
        spl = [i for i, p in enumerate(deck.get("postprocess", [])) if p.get("type") == "spl"]
        if len(spl) != 1:
            raise StudyError(f"{study['deck']}: a growth study needs exactly one [[postprocess]] type = \"spl\"")
        self.spl_index = spl[0]
        flow = deck.get("flow")
        if not isinstance(flow, dict):
            raise StudyError(f"{study['deck']}: a growth study needs one [flow] table (p_sub is the compensation input)")
        self.p_sub0 = g["p_sub0"] if g["p_sub0"] is not None else float(overrides.get("flow.p_sub", flow.get("p_sub")))
        self.swells = [r in swelling for r in self.mesh.region]
        self.v0 = [float(g["initial"].get(r, 1.0)) if r in swelling else 1.0 for r in self.mesh.region]

    def overrides(self, swelling_file, x):
        g = self.study["growth"]
        out = list(self.study["set"])
        out += [f"time.dt={g['dt_v']!r}", f"time.t_end={(g['n_t'] - 1) * g['dt_v']!r}"]
        out += [f"flow.p_sub={self.p_sub0 + x!r}", f"flow.y_max_from=\"{g['planes']}\""]
        out += [f"postprocess.{self.spl_index}.p_rms_window=\"last_half\""]
        if g["density"] == "reference":
            out.append('model.density="reference"')
        for name in self.swelling_regions:
            i = self.region_names.index(name)
            out += [f'region.{i}.cell_parameter="v"', f'region.{i}.cell_parameter_rule="file"']
            out += [f'region.{i}.cell_parameter_file="{swelling_file}"']
            out += [f'region.{i}.cell_parameter_density="{"per_cell" if g["density"] == "per_cell" else "mean"}"']
        return out


class Driver:
    def __init__(self, study, out, vfsim, quiet):
        self.study, self.out, self.vfsim, self.quiet = study, out, vfsim, quiet
        self.model = Model(study)
        self.signals = SignalState()

    def voice(self, folder, swelling_file, x, label):
        """y (Pa) of the voicing run in `folder` at v from `swelling_file`, p_sub = p_sub0 + x."""
        g = self.study["growth"]
        summary = run_voicing(
            self.vfsim,
            self.study["deck"],
            self.model.overrides(swelling_file, x),
            folder,
            label,
            self.signals,
            g["checkpoint_every"],
        )
        self.check_swelling(summary, swelling_file, folder)
        y = summary.get("p_rms_last_half_pa")
        if y is None:
            raise RunFailed(f"{folder}/summary.json has no p_rms_last_half_pa (the spl postprocessor's voice output)")
        return float(y), summary

    def check_swelling(self, summary, swelling_file, folder):
        """The run's per-region volume means of v equal ours: our cell order and regions are the kernel's."""
        v = read_values(swelling_file)
        for name in self.model.swelling_regions:
            ours = volume_mean(v, self.model.mesh.measure, self.model.mesh.cells_of(name))
            theirs = summary.get(f"{name}_v_mean")
            if theirs is None or abs(ours - theirs) > 1e-12 * abs(ours):
                raise RunFailed(
                    f"{folder}: the run's {name}_v_mean = {theirs} differs from the field's {ours!r}: the mesh "
                    f"{self.model.mesh.path} was not read in the kernel's cell order"
                )

    def run(self):
        g, c = self.study["growth"], self.study["compensation"]
        os.makedirs(os.path.join(self.out, "steps"), exist_ok=True)
        self.signals.install()
        v = self.model.v0
        T, x = 0.0, 0.0
        all_ones = all(val == 1.0 for val in v)
        steps = os.path.join(self.out, "steps")
        first = os.path.join(steps, "000")
        os.makedirs(first, exist_ok=True)
        write_values(os.path.join(first, "swelling.txt"), v, keep_if_equal=True)
        if all_ones:  # B7: the target run and step 0's first compensation run are one simulation
            target_folder = os.path.join(first, "run_k0")
            swelling_target = os.path.join(first, "swelling.txt")
        else:
            target_folder = os.path.join(self.out, "target")
            os.makedirs(target_folder, exist_ok=True)
            swelling_target = os.path.join(self.out, "target_swelling.txt")
            write_values(swelling_target, [1.0] * len(v), keep_if_equal=True)
        target, _ = self.voice(target_folder, swelling_target, 0.0, f"[target] v = 1, x = 0:")
        log(f"target y* = {target!r} Pa (p_rms of the last half at p_sub0 = {self.model.p_sub0} Pa, v = 1)")
        for n in range(g["n_steps"]):
            sd = os.path.join(steps, f"{n:03d}")
            done = os.path.join(sd, "step.json")
            if os.path.exists(done):
                with open(done, encoding="utf-8") as f:
                    rec = json.load(f)
                v, T, x = read_values(os.path.join(sd, "swelling_next.txt")), rec["T_next_h"], rec["x_pa"]
                if not self.quiet:
                    log(f"step {n}: done (T = {rec['T_h']!r} h, ΔT = {rec['dT_h']!r} h)")
                continue
            os.makedirs(sd, exist_ok=True)
            swelling_file = os.path.join(sd, "swelling.txt")
            write_values(swelling_file, v, keep_if_equal=True)
            wall0 = time.monotonic()
            runs = []

            def voice_k(xk, k, fd):
                name = f"{'fd' if fd else 'run'}_k{k}"
                label = f"[step {n + 1}/{g['n_steps']} T = {T:.4g} h, iteration {k}{' FD' if fd else ''}]"
                y, summary = self.voice(os.path.join(sd, name), swelling_file, xk, label)
                runs.append(name)
                if not fd:
                    results[k] = summary
                return y

            results = {}
            x, k, y, residuals = compensate(
                voice_k,
                target,
                x,
                c["abs_tol"],
                c["rel_tol"],
                c["max_iterations"],
                c["divergence_window"],
                c["fd_step"],
                lambda m: log(f"step {n}: compensation {m}"),
            )
            converged = os.path.join(sd, f"run_k{k}")
            link = os.path.join(sd, "voicing")
            if os.path.islink(link):
                os.remove(link)
            os.symlink(f"run_k{k}", link)
            damage = read_cell_array(os.path.join(converged, "averages.vtu"), g["damage_field"])
            if len(damage) != len(v):
                raise RunFailed(f"{converged}/averages.vtu has {len(damage)} cells, the mesh {len(v)}")
            R_d, R_h, dT, v_next = growth_step(
                v, damage, self.model.swells, g["K_d"], g["K_h"], g["dv_max"], g["dT_max"]
            )
            self.write_rates(sd, v, damage, R_d, R_h, v_next)
            write_values(os.path.join(sd, "swelling_next.txt"), v_next)
            summary = results[k]
            rec = {
                "step": n,
                "T_h": T,
                "dT_h": dT,
                "T_next_h": T + dT,
                "x_pa": x,
                "p_sub_pa": self.model.p_sub0 + x,
                "y_target_pa": target,
                "y_pa": y,
                "updates": k,
                "voicing_runs": 2 * k + 1,
                "residuals_pa": residuals,
                "voicing_run": f"run_k{k}",
                "f0_hz": summary.get("f0_hz"),
                "spl_db": summary.get("spl_db"),
                "damage_field": g["damage_field"],
                "window_samples": summary.get("p_rms_last_half_samples"),
            }
            _write_json(os.path.join(sd, "timing.json"), {"wall_s": time.monotonic() - wall0, "runs": runs})
            _write_json(done, rec)  # last: the step is finished
            log(
                f"step {n}: T = {T:.6g} h, ΔT = {dT:.6g} h, p_sub = {self.model.p_sub0 + x:.6g} Pa after {k} "
                f"update(s), y = {y:.9g} Pa, max v_next = {max(v_next):.6g} ({time.monotonic() - wall0:.1f} s)"
            )
            v, T = v_next, T + dT
            write_growth_csv(self.out, self.model)
        write_growth_csv(self.out, self.model)
        log(f"done: {g['n_steps']} steps in {self.out}/growth.csv")
        return 0

    def write_rates(self, sd, v, damage, R_d, R_h, v_next):
        m = self.model.mesh
        rows = ["cell,region,measure,v,damage,R_d_per_h,R_h_per_h,v_next"]
        for i in range(len(v)):
            vals = ",".join(repr(float(z)) for z in (m.measure[i], v[i], damage[i], R_d[i], R_h[i], v_next[i]))
            rows.append(f"{i},{m.region[i]},{vals}")
        tmp = os.path.join(sd, "rates.csv.partial")
        with open(tmp, "w", encoding="utf-8") as f:
            f.write("\n".join(rows) + "\n")
        os.replace(tmp, os.path.join(sd, "rates.csv"))


def _write_json(path, obj):
    tmp = path + ".partial"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(obj, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


def check_same_study(out, study):
    """DIR/study.json: the study as first run; a rerun with other parameters is refused."""
    path = os.path.join(out, "study.json")
    resolved = {k: study[k] for k in ("deck", "set", "growth", "compensation")}
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            old = json.load(f)
        if old != json.loads(json.dumps(resolved)):
            diff = [k for k in resolved if json.loads(json.dumps(resolved[k])) != old.get(k)]
            raise StudyError(
                f"{out} holds a growth study with other parameters ({', '.join(diff)} differ; see {path}): "
                "choose another -o folder or remove it"
            )
    else:
        _write_json(path, resolved)


def main(argv):
    ap = argparse.ArgumentParser(prog=PROG, description="swelling-growth study (physics-spec-3d-growth.md B)")
    ap.add_argument("study")
    ap.add_argument("-o", "--output")
    ap.add_argument("--vfsim", required=True, help=argparse.SUPPRESS)
    ap.add_argument("-q", "--quiet", action="store_true")
    ap.add_argument("--neutral", action="store_true", help="the linearised growth rate K* (B9) into DIR/neutral.json")
    a = ap.parse_args(argv)
    try:
        study = read_study(a.study)
        out = a.output or os.path.join("results", os.path.splitext(os.path.basename(a.study))[0])
        out = os.path.abspath(out)  # the runs' decks name the swelling files; relative to the deck otherwise
        os.makedirs(out, exist_ok=True)
        lock = open(os.path.join(out, ".grow.lock"), "w")
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            log(f"error: another `vfsim grow` is writing into {out}")
            return 7
        check_same_study(out, study)
        driver = Driver(study, out, a.vfsim, a.quiet)
        if a.neutral:
            from neutral_rate import neutral_rate

            driver.signals.install()
            r = neutral_rate(driver)
            log(f"K* = {r['y']['K_star']!r} h⁻¹ per W m⁻³ (y held), {r['spl']['K_star']!r} (SPL held): {out}/neutral.json")
            return 0
        return driver.run()
    except StudyError as e:
        log(f"error: {e}")
        return 1
    except (ValueError, OSError) as e:
        log(f"error: {e}")
        return 1
    except Interrupted:
        sig = driver.signals.signum
        write_growth_csv(out, driver.model)
        log(f"interrupted; growth.csv holds the finished steps; resume with: vfsim grow {a.study} -o {out}")
        return 128 + sig
    except RunFailed as e:
        log(f"error: {e}")
        return 1
    except CompensationFailed as e:
        log(f"error: the compensation failed: {e}")
        return 3


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
