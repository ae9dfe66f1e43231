#!/usr/bin/python3
"""Accuracy and cost of the immersed-boundary coupling on the DFG 2D-1
cylinder held as a fixed particle in a channel mesh not fitted to it:
C_D and C_L against the reference for refinement levels around the
particle; DOFs and wall time beside each. Prints a markdown table (doc/coupling.md) and draws
doc/figures/immersed_dfg_work_precision.png (error against DOFs and wall
time, beside the body-fitted solver of benchmarks/results/dfg-2d-1-q2).
--plot-only redraws from the last runs. Not a test."""
import csv
import os
import re
import subprocess
import sys
from script_help import answer_help  # noqa: E402

answer_help(__doc__, ["--plot-only"])

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
out = os.path.join(root, "output", "immersed-study")
os.makedirs(out, exist_ok=True)
CD, CL = 5.57953523384, 0.010618948146
base = {
    "Simulation control/Run mode": "unsteady", "Simulation control/Progress": "off",
    "Physical properties/Fluid density": 1, "Physical properties/Kinematic viscosity": 1e-3,
    "Geometry/Type": "channel", "Geometry/Length": 2.2, "Geometry/Height": 0.41,
    "Geometry/Lateral boundary": "no-slip", "Mesh/Coarse cell size": 0.05125,
    "Mesh/Global refinements": 0, "Mesh/Particle refinement margin": 0.05,
    "Inflow/Profile": "parabolic", "Inflow/Mean velocity": 0.2,
    "Time stepping/Time step": 0.02, "Time stepping/End time": 3,
    "Output/Field format": "none", "Output/Time series interval": 10,
    "Particles/Initial particles": "0.2, 0.2", "Particles/Diameter": 0.1,
    "Particles/Motion": "fixed", "Particles/DEM/Forces": ""}
# The cut-cell immersed boundary (Nitsche, doc/coupling.md) at three
# refinement levels around the particle (d/h = 7.8, 15.6, 31.2).
cases = [(f"level {l}, cut cell", {"Mesh/Particle refinements": l}) for l in [2, 3, 4]]
plot_only = "--plot-only" in sys.argv
results = {}
print("| case | DOFs | C_D | error C_D | C_L | wall time [s] |")
print("|---|---|---|---|---|---|")
for i, (name, over) in enumerate(cases):
    d = os.path.join(out, f"case{i}")
    prm = d + ".prm"
    with open(prm, "w") as f:
        for k, v in {**base, **over, "Simulation control/Output directory": d}.items():
            parts = k.split("/")
            f.write("".join(f"subsection {s}\n" for s in parts[:-1]))
            f.write(f"  set {parts[-1]} = {v}\n" + "end\n" * (len(parts) - 1))
    if not plot_only:
        subprocess.run([os.path.join(root, "build", "permeate"), prm], check=True,
                       stdout=subprocess.DEVNULL)
    p = list(csv.DictReader(open(d + "/particles.csv")))[-1]
    summary = open(d + "/run_summary.txt").read()
    dofs = re.search(r"cells, (\d+) DOFs", summary).group(1)
    wall = float(re.search(r"^wall time:\s+([0-9.]+)", summary, re.M).group(1))
    cd = 2 * float(p["fh_x"]) / (0.2**2 * 0.1)
    cl = 2 * float(p["fh_y"]) / (0.2**2 * 0.1)
    print(f"| {name} | {dofs} | {cd:.4f} | {abs(cd - CD) / CD:.2e} | {cl:.4f} | {wall:.1f} |",
          flush=True)
    results[name] = (int(dofs), wall, abs(cd - CD) / CD)

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, ax = plt.subplots(1, 2, figsize=(11, 4))
body = list(csv.DictReader(open(os.path.join(root, "benchmarks", "results", "dfg-2d-1-q2",
                                             "convergence.csv"))))
series = {"body-fitted Q2/Q1 (steady)": [(int(r["dofs"]), float(r["wall_time"]),
                                          float(r["drag_coefficient_error"])) for r in body]}
series["immersed, cut cell (Nitsche)"] = sorted(results.values())
for label, pts in series.items():
    style = "ks-" if label.startswith("body") else "o-"
    ax[0].loglog([p[0] for p in pts], [p[2] for p in pts], style, label=label)
    ax[1].loglog([p[1] for p in pts], [p[2] for p in pts], style, label=label)
ax[0].set_xlabel("DOFs")
ax[1].set_xlabel("wall time [s] (immersed: 150 time steps to steady state)")
for a in ax:
    a.set_ylabel("relative error of C_D")
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=8)
ax[0].set_title("DFG 2D-1 cylinder: error against DOFs")
ax[1].set_title("... and against wall time")
fig.tight_layout()
fig.savefig(os.path.join(root, "doc", "figures", "immersed_dfg_work_precision.png"), dpi=110)
