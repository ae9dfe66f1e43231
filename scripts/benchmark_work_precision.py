#!/usr/bin/python3
"""Work-precision of the immersed (cut-cell) particle against the body-fitted
one, on the problem of issue 9: a disk (d = 1 um) held at the centre of the
D = 2 um pore (x = 10.5 um), steady Stokes (tests/coupling/pore_particle.prm).
Quantities: the drag and the rise of dp_total over the particle-free flow.
Reference: the body-fitted solution (run mode `body-fitted particle') on its
finest mesh here, extrapolated (Richardson, the order observed from its three
finest levels).

  scripts/benchmark_work_precision.py            run, print, plot
  scripts/benchmark_work_precision.py --plot-only

Immersed: d/h = 4, 8, 16 at the particle (Pore refinements 1..3 on
Global refinements 1; pore refinement margin 1.5 um). Body-fitted: surface
cells per diameter 16, 32 and Global refinements 0, 1, 2. Wall time: the
run's own (one rank; set-up, mesh, solve; for the body-fitted runs the gmsh
meshing too, without the particle-free run that both methods need for the
rise), the smallest of --repeat runs (default 1). Prints a markdown
table and draws doc/figures/work_precision_pore.png. Not a test: the numbers
are machine-dependent."""
import csv
import os
import re
import subprocess
import sys
from script_help import answer_help  # noqa: E402

answer_help(__doc__, ["--plot-only", "--repeat"])

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
binary = os.environ.get("PERMEATE_BINARY", os.path.join(root, "build", "permeate"))
out = os.path.join(root, "output", "work-precision")
os.makedirs(out, exist_ok=True)
pore = os.path.join(root, "tests", "coupling", "pore_particle.prm")
bf_base = os.path.join(root, "parameters", "body-fitted-particle.prm")
repeat = int(sys.argv[sys.argv.index("--repeat") + 1]) if "--repeat" in sys.argv else 1


def write(base, overrides, name):
    sys.path.insert(0, os.path.join(root, "scripts"))
    from prm_overrides import apply_overrides  # permeate refuses an entry set twice
    over = dict(overrides, **{"Simulation control/Output directory": f"{out}/{name}",
                              "Simulation control/Progress": "off"})
    path = os.path.join(out, name + ".prm")
    open(path, "w").write(apply_overrides(open(base).read(), over))
    return path


def run(path):
    best = None
    for _ in range(repeat):
        p = subprocess.run([binary, path], capture_output=True, text=True, check=True)
        m = re.search(r"wall time ([0-9.]+) s", p.stdout)
        t = float(m.group(1)) if m else float("nan")
        best = t if best is None else min(best, t)
    return best, p.stdout


def rows(path):
    return list(csv.DictReader(open(path)))


results = {"immersed": [], "body-fitted": []}
if "--plot-only" not in sys.argv:
    _, _ = run(write(pore, {"Particles/Initial particles": "", "Mesh/Pore refinements": 3},
                     "free_flow"))
    free_dp = float(rows(f"{out}/free_flow/time_series.csv")[-1]["dp_total"])
    for n in range(1, 4):
        name = f"immersed_{n}"
        t, log = run(write(pore, {"Mesh/Pore refinements": n, "Particles/Motion": "fixed"}, name))
        dofs = int(re.search(r"([0-9]+) DOFs", log).group(1))
        dp = float(rows(f"{out}/{name}/time_series.csv")[-1]["dp_total"])
        drag = float(rows(f"{out}/{name}/particles.csv")[-1]["fh_x"])
        # The particle-free flow on the same mesh: dp_total rise.
        t0, _ = run(write(pore, {"Mesh/Pore refinements": n, "Particles/Initial particles": ""},
                          name + "_free"))
        dp0 = float(rows(f"{out}/{name}_free/time_series.csv")[-1]["dp_total"])
        results["immersed"].append((f"d/h = {2**(n + 1)}", dofs, t, drag, dp - dp0))
    for cells, level in [(16, 0), (32, 0), (32, 1), (32, 2)]:
        name = f"bf_{cells}_{level}"
        _, _ = run(write(bf_base, {"Mesh/Global refinements": level,
                                   "Body-fitted particle/Motion": "held",
                                   "Body-fitted particle/Surface cells per diameter": cells,
                                   "Body-fitted particle/Positions": "10.5e-6, 3e-6"}, name))
        r = rows(f"{out}/{name}/body_fitted.csv")[-1]
        # The position's own wall time (gmsh, set-up, solve); the
        # particle-free reference is needed by both methods for the rise.
        t = min(float(q["wall_time"]) for q in [r])
        results["body-fitted"].append((f"{cells} cells/d, level {level}", int(r["dofs"]), t,
                                       float(r["drag"]), float(r["dp_total_rise"])))
    with open(f"{out}/results.csv", "w") as f:
        w = csv.writer(f)
        w.writerow(["method", "mesh", "dofs", "wall_time", "drag", "dp_rise"])
        for m, rs in results.items():
            for r in rs:
                w.writerow([m] + list(r))
else:
    for r in rows(f"{out}/results.csv"):
        results[r["method"]].append((r["mesh"], int(r["dofs"]), float(r["wall_time"]),
                                     float(r["drag"]), float(r["dp_rise"])))

# Reference: Richardson extrapolation of the three finest body-fitted levels.
import math
bf = results["body-fitted"][-3:]
ref = []
for j in (3, 4):
    a, b, c = (r[j] for r in bf)
    p = math.log(abs((a - b) / (b - c)), 2) if (b - c) != 0 and (a - b) != 0 else 2.0
    ref.append((c + (c - b) / (2**p - 1), p))
(drag_ref, p_drag), (dp_ref, p_dp) = ref
print(f"reference (body-fitted, extrapolated): drag {drag_ref:.7g} N/m (order {p_drag:.2f}), "
      f"dp_total rise {dp_ref:.6g} Pa (order {p_dp:.2f})\n")
print("| method | mesh | DOFs | wall time [s] | drag [N/m] | error | dp_total rise [Pa] | error |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for m, rs in results.items():
    for mesh, dofs, t, drag, dp in rs:
        print(f"| {m} | {mesh} | {dofs} | {t:.2f} | {drag:.6g} | {abs(drag / drag_ref - 1):.2e} "
              f"| {dp:.5g} | {abs(dp / dp_ref - 1):.2e} |")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    for m, style in [("immersed", "o-"), ("body-fitted", "s--")]:
        rs = results[m]
        t = [r[2] for r in rs]
        ax[0].loglog(t, [max(abs(r[3] / drag_ref - 1), 1e-8) for r in rs], style, label=m)
        ax[1].loglog(t, [max(abs(r[4] / dp_ref - 1), 1e-8) for r in rs], style, label=m)
    for a, title in zip(ax, ["drag", "rise of dp_total"]):
        a.set_xlabel("wall time [s], one rank")
        a.set_ylabel("relative error")
        a.set_title(f"held disk in the pore: {title}")
        a.grid(True, which="both", alpha=0.3)
        a.legend()
    fig.tight_layout()
    path = os.path.join(root, "doc", "figures", "work_precision_pore.png")
    fig.savefig(path, dpi=110)
    print(f"\nfigure: {os.path.relpath(path, root)}")
except ImportError:
    print("matplotlib not available: no figure")
