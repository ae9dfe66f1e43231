"""The fast path never ends a run (Fluid solver/Particle operator = local
update; source/fluid/flow_linear_solver.cc, FlowLinearSolver::solve): when
FGMRES of the local update does not converge, the solve is redone with the
whole operator assembled and factorised, and the run goes on. Forced here:
the patch preconditioner (4-5 FGMRES iterations per step on this mesh) with
`Linear max iterations = 2', so that every solve of the local update fails.

Scene: the single-particle passage's first 12 steps (one free particle with
DEM contact and DLVO, d/h = 4). Checked: the run completes; run_summary.txt
counts the fallbacks (at least one per step: 12 or more); the first failure
is reported on the terminal; and the time series and particle track agree
with the reference path (`Particle operator = refactorise', a new
factorisation every step) to 1e-8 of each column's scale -- the fallback
solves the same system with the same direct solver (the local update to the
linear tolerance). So do the local update's
own solves with either preconditioner (capacitance, patch), which must not
fall back here."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/parameters/single-particle.prm"
dt = 1.88e-8
common = {"Time stepping/End time": 12 * dt, "Output/Field format": "none"}
forced = scene(base, {**common, "Fluid solver/Particle preconditioner": "patch",
                      "Fluid solver/Linear max iterations": 2}, "forced")
p = run(forced)
summary = open("forced/run_summary.txt").read()
work = summary.split("work:")[1].split("\n")[0]
fallbacks = int(work.split("local-update fallbacks")[0].split(",")[-1])
print("forced:", work.strip())
check_true("the forced run reports the first failure", "the local update failed" in p.stdout)
check_true("every step fell back (12 steps, >= 12 fallbacks)", fallbacks >= 12, f"({fallbacks})")

reference = scene(base, {**common, "Fluid solver/Particle operator": "refactorise"}, "reference")
run(reference)
# The local update itself, with either preconditioner (no fallback).
for name in ["capacitance", "patch"]:
    run(scene(base, {**common, "Fluid solver/Particle preconditioner": name}, name))
    work = open(name + "/run_summary.txt").read().split("work:")[1].split("\n")[0]
    check_true(f"{name}: no fallback", " 0 local-update fallbacks" in work, f"({work.strip()})")
for run_name, f in [(r, f) for r in ["forced", "capacitance", "patch"]
                    for f in ["time_series.csv", "particles.csv"]]:
    a, b = read_csv(run_name + "/" + f), read_csv("reference/" + f)
    check_true(f"{run_name} {f}: same rows", len(a) == len(b), f"({len(a)} vs {len(b)})")
    worst, where = 0.0, ""
    for col in a[0]:
        scale = max(abs(r[col]) for r in a) or 1.0
        for x, y in zip(a, b):
            d = abs(x[col] - y[col]) / scale
            if d > worst:
                worst, where = d, col
    # 1e-8: the local update solves to the linear tolerance (relative
    # residual 1e-10), not exactly. Since the capacitance preconditioner is
    # applied once (2026-12-24; a residual of 1e-13 to 1e-12 of the
    # right-hand side) instead of twice, omega differs from the reference
    # path by 2.4e-9 of its scale (3.3e-8 rad/s of 13.5, three units of its
    # tenth printed digit); it was within 1e-9 before. The fallback itself
    # (forced) stays within 7.4e-11.
    check_true(f"{run_name} {f}: against refactorise within 1e-8 of each column's scale",
               worst <= 1e-8, f"(largest {worst:.3g}, in {where})")
finish()
