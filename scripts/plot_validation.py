#!/usr/bin/python3
"""Figures and tables of doc/validation.md from the benchmark CSV files
(benchmarks/results/*/convergence.csv, written by scripts/benchmark_fluid.sh).

Writes doc/figures/dfg_work_precision.png and doc/figures/pore_convergence.png
and prints the markdown tables."""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from script_help import answer_help  # noqa: E402

answer_help(__doc__)

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
results = os.path.join(root, "benchmarks", "results")
figures = os.path.join(root, "doc", "figures")
os.makedirs(figures, exist_ok=True)


def load(name):
    path = os.path.join(results, name, "convergence.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def table(rows, columns, title):
    print(f"\n{title}\n")
    print("| " + " | ".join(c[0] for c in columns) + " |")
    print("|" + "---|" * len(columns))
    for r in rows:
        print("| " + " | ".join(fmt(r) for _, fmt in columns) + " |")


# DFG 2D-1: error against wall time (work-precision) and DOFs.
fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
for name, label, marker in [("dfg-2d-1-q2", "permeate Q2/Q1", "o"),
                            ("dfg-2d-1-q3", "permeate Q3/Q2", "s")]:
    rows = load(name)
    if not rows:
        continue
    for q, style in [("drag_coefficient", "-"), ("lift_coefficient", "--"), ("dp_probe", ":")]:
        ax[0].loglog([r["wall_time"] for r in rows], [r[q + "_error"] for r in rows],
                     marker=marker, linestyle=style, label=f"{label}: {q}")
        ax[1].loglog([r["dofs"] for r in rows], [r[q + "_error"] for r in rows],
                     marker=marker, linestyle=style, label=f"{label}: {q}")
    table(rows, [("level", lambda r: f"{int(r['level'])}"),
                 ("cells", lambda r: f"{int(r['cells'])}"),
                 ("DOFs", lambda r: f"{int(r['dofs'])}"),
                 ("C_D", lambda r: f"{r['drag_coefficient']:.10f}"),
                 ("err C_D", lambda r: f"{r['drag_coefficient_error']:.2e}"),
                 ("C_L", lambda r: f"{r['lift_coefficient']:.8f}"),
                 ("err C_L", lambda r: f"{r['lift_coefficient_error']:.2e}"),
                 ("dp", lambda r: f"{r['dp_probe']:.8f}"),
                 ("err dp", lambda r: f"{r['dp_probe_error']:.2e}"),
                 ("wall time [s]", lambda r: f"{r['wall_time']:.3f}")],
          f"DFG 2D-1, {label} (errors relative to C_D = 5.57953523384, "
          "C_L = 0.010618948146, dp = 0.11752016697)")
# The independent P2/P1 solver quoted in the issue (direct solver, polygonal
# cylinder), CPU seconds on this machine.
ax[0].loglog([7, 75, 190], [1e-3, 1e-4, 6e-5], "k^-", label="P2/P1 polygonal (reference solver)")
ax[1].loglog([31e3, 245e3, 484e3], [1e-3, 1e-4, 6e-5], "k^-", label="P2/P1 polygonal (reference solver)")
ax[0].set_xlabel("wall time [s] (2 MPI ranks)")
ax[1].set_xlabel("degrees of freedom")
for a in ax:
    a.set_ylabel("relative error")
    a.grid(True, which="both", alpha=0.3)
ax[0].set_title("DFG 2D-1: error against wall time")
ax[1].set_title("DFG 2D-1: error against DOFs")
ax[1].legend(fontsize=6.5)
fig.tight_layout()
fig.savefig(os.path.join(figures, "dfg_work_precision.png"), dpi=110)

# The pore problem: each quantity against DOFs, relative to the finest level.
rows = load("pore")
if rows:
    mu, U, H, D, L = 1e-3, 1.0, 6e-6, 2e-6, 10e-6
    est = mu * U * H * (32 / (math.pi * D**2) + 12 * L / D**3)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    dofs = [r["dofs"] for r in rows]
    for q in ["tmp_corner", "tmp_vertex", "tmp_plane", "dp_total"]:
        ax[0].semilogx(dofs, [r[q] / 1e3 for r in rows], "o-", label=q)
        ax[1].loglog(dofs[:-1], [abs(r[q] - rows[-1][q]) / abs(rows[-1][q]) for r in rows[:-1]],
                     "o-", label=q)
    ax[0].axhline(est / 1e3, color="k", linestyle=":", label="additive slit estimate")
    ax[0].set_ylabel("pressure difference [kPa]")
    ax[1].set_ylabel("relative difference to the finest level")
    for a in ax:
        a.set_xlabel("degrees of freedom")
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    ax[0].set_title("Pore D = 2 um, Re = 1: TMP definitions under refinement")
    ax[1].set_title("distance to the finest level")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "pore_convergence.png"), dpi=110)
    table(rows, [("level", lambda r: f"{int(r['level'])}"),
                 ("cells", lambda r: f"{int(r['cells'])}"),
                 ("DOFs", lambda r: f"{int(r['dofs'])}"),
                 ("tmp_corner [Pa]", lambda r: f"{r['tmp_corner']:.1f}"),
                 ("tmp_vertex [Pa]", lambda r: f"{r['tmp_vertex']:.1f}"),
                 ("tmp_plane [Pa]", lambda r: f"{r['tmp_plane']:.1f}"),
                 ("dp_total [Pa]", lambda r: f"{r['dp_total']:.1f}"),
                 ("dp_total / estimate - 1", lambda r: f"{r['dp_total'] / est - 1:.2e}"),
                 ("flux / (U H) - 1", lambda r: f"{r['flux'] / (U * H) - 1:.1e}"),
                 ("wall time [s]", lambda r: f"{r['wall_time']:.2f}")],
          f"Pore D = 2 um (additive slit estimate {est:.1f} Pa)")
