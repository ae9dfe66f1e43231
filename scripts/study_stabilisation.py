#!/usr/bin/python3
"""Stabilisations of the moving cut-cell scheme, measured on the single
passage (issue 20): the scene of `coupling.passage_time_step`
(parameters/paper/fig08-single-particle.prm on the uniform 0.25 um mesh,
d/h = 4) at the paper's dt = 1.88e-8 s, dt/2 and dt/4, for each case of
ghost penalties and grad-div.

Per case and time step it prints
* jumps: the steps whose second difference of tmp_plane,
  |T(n+1) - 2 T(n) + T(n-1)| / TMP0, exceeds 0.2 % (the issue's "no
  step-to-step jump larger than 0.2 % of TMP0 beyond the smooth signal": a
  smooth signal's second difference is of order dt^2 T'', here below 1e-4),
  and the largest second difference, without the steps where the disk's
  surface touches or leaves the planes of tmp_plane (a kink of the signal
  itself); the same for dp_total (whose planes the disk never crosses);
* the inlet and outlet peaks of tmp_plane / TMP0 - 1 and its mean in the
  middle of the pore (9.5 < x < 10.5 um), as in the test;
and per case the observed order from the three steps and the distance of
the paper's dt from the dt -> 0 extrapolation (Richardson from dt/2 and dt/4
with the observed order when it lies in (0.5, 4), else 2).

With --held, instead: the drag on the disk held in the pore
(tests/coupling/pore_particle.prm, steady Stokes, d/h = 4, 8, 16 as in
scripts/benchmark_work_precision.py) for each case, and its error against
the body-fitted extrapolation 0.3970724 N/m of that script (doc/coupling.md).

  scripts/study_stabilisation.py [--permeate build/permeate] [--out DIR]
      [--cases gu:gp:graddiv,...] [--steps 1,2,4] [--held] [--no-run]
      [--set 'Sub/Entry=value' ...]

A prescribed motion through Stokes flow (no coupling, a linear problem):
  --set 'Particles/Motion=prescribed' --set 'Fluid solver/Convection=off'
  --set 'Particles/Initial particles=1.0e-6, 3e-6, 1.0, 0'
  --set 'Time stepping/End time=6e-6' --steps 8

About 20 s + 40 s + 80 s per case on one core (--held: about 30 s)."""
import argparse
import csv
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from prm_overrides import apply_overrides  # noqa: E402

DT0 = 1.88e-8


def rows(path):
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(path))]


# Where the disk's surface touches or leaves the planes of tmp_plane (the
# pore's inlet at 5.5 um and outlet at 15.5 um, d = 1 um): the plane's fluid
# section changes there as the square root of the distance travelled, a kink
# of the signal itself, not a numerical kick; those rows are not counted.
PLANE_CROSSINGS = (5.0e-6, 6.0e-6, 15.0e-6, 16.0e-6)


def second_differences(values, xs, skip_crossings):
    v0 = values[0]
    d2 = []
    for i in range(1, len(values) - 1):
        if skip_crossings and any(abs(xs[i] - c) < 0.1e-6 for c in PLANE_CROSSINGS):
            continue
        d2.append(abs(values[i + 1] - 2 * values[i] + values[i - 1]) / v0)
    return d2


def signature(out):
    ts, ps = rows(out + "/time_series.csv"), rows(out + "/particles.csv")
    t0 = ts[0]["tmp_plane"]
    # (the particle is removed before the outlet: later rows count as far away)
    xs = [p["x"] for p in ps] + [1.0] * (len(ts) - len(ps))
    d2_plane = second_differences([r["tmp_plane"] for r in ts], xs, True)
    d2_total = second_differences([r["dp_total"] for r in ts], xs, False)
    rel = [(p["x"], r["tmp_plane"] / t0 - 1) for r, p in zip(ts, ps)]
    middle = [v for x, v in rel if 9.5e-6 < x < 10.5e-6]
    return {
        "jumps": sum(v > 2e-3 for v in d2_plane),
        "max d2": max(d2_plane),
        "jumps total": sum(v > 2e-3 for v in d2_total),
        "max d2 total": max(d2_total),
        "inlet peak": max((v for x, v in rel if 3.5e-6 < x < 9e-6), default=math.nan),
        "outlet peak": max((v for x, v in rel if 12e-6 < x < 19e-6), default=math.nan),
        "middle": sum(middle) / len(middle) if middle else math.nan,
        "max |fh_y|": max(abs(p["fh_y"]) for p in ps),
        "steps": len(ts) - 1,
    }


BODY_FITTED_DRAG = 0.3970724  # N/m, scripts/benchmark_work_precision.py


def held(a, case_list, extra):
    base = open(os.path.join(ROOT, "tests/coupling/pore_particle.prm")).read()
    print("| ghost penalty u / p | grad-div | drag d/h = 4 / 8 / 16 [N/m] | error d/h = 4 / 8 / 16 "
          "| order 8 -> 16 |")
    print("|---|---:|---|---|---:|")
    for case in case_list:
        gu, gp, gd = case.split(":")
        drags = []
        for n in (1, 2, 3):
            out = f"held-gu{gu}-gp{gp}-gd{gd}-{n}"
            with open(out + ".prm", "w") as f:
                f.write(apply_overrides(base, {
                    "Mesh/Pore refinements": str(n), "Particles/Motion": "fixed",
                    "Particles/Coupling/Ghost penalty velocity": gu,
                    "Particles/Coupling/Ghost penalty pressure": gp,
                    "Fluid solver/Grad-div stabilization": gd,
                    "Simulation control/Output directory": out,
                    "Simulation control/Progress": "off", **extra}))
            subprocess.run([a.permeate, out + ".prm"], check=True, capture_output=True)
            drags.append(rows(out + "/particles.csv")[-1]["fh_x"])
        err = [abs(d / BODY_FITTED_DRAG - 1) for d in drags]
        order = math.log(err[1] / err[2], 2) if err[2] > 0 else float("nan")
        print(f"| {gu} / {gp} | {gd} | {' / '.join(f'{d:.7g}' for d in drags)} | "
              f"{' / '.join(f'{e:.1e}' for e in err)} | {order:.2f} |", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--permeate", default=os.path.join(ROOT, "build/permeate"))
    ap.add_argument("--out", default="stabilisation_study")
    ap.add_argument("--cases", default="0.3:0.3:0,0.1:0.1:0,0.1:0.1:0.1,0.1:0.1:1",
                    help="ghost penalty velocity:pressure:grad-div triples")
    ap.add_argument("--steps", default="1,2,4", help="divisors of the paper's dt")
    ap.add_argument("--held", action="store_true", help="the held disk's drag instead")
    ap.add_argument("--no-run", action="store_true",
                    help="read the outputs of an earlier run in --out instead of running")
    ap.add_argument("--set", action="append", default=[],
                    help="Sub/Entry=value applied to every case")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    os.chdir(a.out)
    extra = dict(s.split("=", 1) for s in a.set)
    if a.held:
        held(a, a.cases.split(","), extra)
        return
    base = open(os.path.join(ROOT, "parameters/paper/fig08-single-particle.prm")).read()
    divisors = [int(k) for k in a.steps.split(",")]
    print("| ghost penalty u / p | grad-div | dt | steps | tmp_plane: jumps > 0.2 % / largest "
          "| dp_total: jumps / largest | inlet peak | outlet peak | middle | max abs fh_y [N/m] |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    summary = []
    for case in a.cases.split(","):
        gu, gp, gd = case.split(":")
        sig = []
        for k in divisors:
            out = f"gu{gu}-gp{gp}-gd{gd}-dt{k}"
            overrides = {
                "Mesh/Coarse cell size": "0.25e-6", "Mesh/Global refinements": "0",
                "Mesh/Pore refinements": "0", "Time stepping/Time step": repr(DT0 / k),
                "Particles/Coupling/Ghost penalty velocity": gu,
                "Particles/Coupling/Ghost penalty pressure": gp,
                "Fluid solver/Grad-div stabilization": gd,
                "Output/Field format": "none",
                "Simulation control/Output directory": out,
                "Simulation control/Progress": "off"}
            overrides.update(extra)
            with open(out + ".prm", "w") as f:
                f.write(apply_overrides(base, overrides))
            if not a.no_run:
                r = subprocess.run([a.permeate, out + ".prm"], capture_output=True, text=True)
                open(out + ".log", "w").write(r.stdout + r.stderr)
            log = open(out + ".log").read() if os.path.exists(out + ".log") else ""
            if "the run stopped" in log:
                stop = log[log.index("the run stopped"):].split(":")[1].split(";")[0]
                print(f"| {gu} / {gp} | {gd} | dt/{k} | stopped: {stop.strip()} | | | | | | |",
                      flush=True)
                continue
            s = signature(out)
            sig.append(s)
            print(f"| {gu} / {gp} | {gd} | dt/{k} | {s['steps']} | {s['jumps']} / "
                  f"{s['max d2']:.1e} | {s['jumps total']} / {s['max d2 total']:.1e} | "
                  f"{s['inlet peak']:.5f} | {s['outlet peak']:.5f} | "
                  f"{s['middle']:.5f} | {s['max |fh_y|']:.2e} |", flush=True)
        if len(sig) == 3:
            line = []
            for q in ["inlet peak", "outlet peak", "middle"]:
                x, y, z = (s[q] for s in sig)
                order = (math.log(abs((x - y) / (y - z)), 2)
                         if x != y and y != z else float("nan"))
                p = order if 0.5 < order < 4 else 2.0
                limit = z + (z - y) / (2**p - 1)
                mono = (x - y) * (y - z) > 0
                line.append(f"{q}: order {order:.2f}{'' if mono else ' (not monotone)'}, "
                            f"dt -> 0 {limit:.5f}, paper's dt {x / limit - 1:+.2%}")
            summary.append(f"* {gu} / {gp}, grad-div {gd}: " + "; ".join(line))
    print()
    print("\n".join(summary))


if __name__ == "__main__":
    main()
