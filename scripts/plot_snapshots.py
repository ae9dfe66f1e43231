#!/usr/bin/python3
"""Velocity and pressure contour snapshots with the particles drawn, as the
paper's Figs 6-7 (single particle), 10-11 (volume fraction) and 13-14 (pore
size), from the PVTU/VTU fields and particles.csv that scripts/run_paper.py
leaves in output/paper/. Reads deal.II's VTU pieces with meshio (Debian
package python3-meshio).

  scripts/plot_snapshots.py            all studies that have output
"""
import csv
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np

import meshio

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
out = os.path.join(root, "output", "paper")
figures = os.path.join(root, "doc", "figures")


def read_step(pvtu):
    """All pieces of one PVTU record: {"points": ..., field: ...} as 2D
    arrays (one row per point)."""
    base = os.path.dirname(pvtu)
    pieces = [meshio.read(os.path.join(base, n))
              for n in re.findall(r'Source="([^"]+)"', open(pvtu).read())]
    step = {"points": np.concatenate([m.points for m in pieces])}
    for k in pieces[0].point_data:
        v = np.concatenate([m.point_data[k] for m in pieces])
        step[k] = v.reshape(len(v), -1).astype(float)
    return step


def pvd_records(d):
    text = open(os.path.join(d, "solution.pvd")).read()
    return [(float(t), os.path.join(d, f)) for t, f in
            re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


def particles_at(d, t):
    rows = list(csv.DictReader(open(os.path.join(d, "particles.csv"))))
    if not rows:
        return []
    times = sorted({float(r["time"]) for r in rows})
    tt = min(times, key=lambda s: abs(s - t))
    return [(float(r["x"]), float(r["y"])) for r in rows if float(r["time"]) == tt]


def geometry(d):
    """Membrane faces and pore walls [m] from the run's scene file."""
    prm = open(d + ".prm").read() if os.path.exists(d + ".prm") else ""
    def last(name, default):
        v = re.findall(rf"set {name}\s*=\s*([0-9.eE+-]+)", prm)
        return float(v[-1]) if v else default
    D, yc = last("Pore width", 2e-6), last("Pore centre", 3e-6)
    return 5.5e-6, 15.5e-6, yc - D / 2, yc + D / 2


def panel(ax, step, field, d, t, vmin=None, vmax=None):
    x, y = step["points"][:, 0] * 1e6, step["points"][:, 1] * 1e6
    if field == "speed":
        v = np.linalg.norm(step["velocity"][:, :2], axis=1)
    else:
        v = step["pressure"][:, 0] / 1e3
    # Unique points (patches share vertices), then a Delaunay triangulation
    # with the membrane's triangles masked.
    key = np.round(x * 1e4).astype(np.int64) * 10**9 + np.round(y * 1e4).astype(np.int64)
    _, idx = np.unique(key, return_index=True)
    x, y, v = x[idx], y[idx], v[idx]
    tri = mtri.Triangulation(x, y)
    x0, x1, y0, y1 = [g * 1e6 for g in geometry(d)]
    cx, cy = x[tri.triangles].mean(axis=1), y[tri.triangles].mean(axis=1)
    tri.set_mask((cx > x0) & (cx < x1) & ((cy < y0) | (cy > y1)))
    c = ax.tricontourf(tri, v, levels=30, cmap="jet", vmin=vmin, vmax=vmax)
    for (px, py) in particles_at(d, t):
        ax.add_patch(plt.Circle((px * 1e6, py * 1e6), 0.5, fill=False, color="w", lw=1.2))
    ax.add_patch(plt.Rectangle((x0, 0), x1 - x0, y0, color="0.5"))
    ax.add_patch(plt.Rectangle((x0, y1), x1 - x0, 6 - y1, color="0.5"))
    ax.set_aspect("equal")
    ax.set_xlim(0, 21)
    ax.set_ylim(0, 6)
    ax.set_title(f"t = {t * 1e6:.2f} us", fontsize=8)
    ax.tick_params(labelsize=6)
    return c


def snapshots(study, cases, times, name):
    fig, axes = plt.subplots(len(cases) * len(times), 2, figsize=(10, 1.9 * len(cases) * len(times)))
    axes = np.atleast_2d(axes)
    k = 0
    for case in cases:
        d = os.path.join(out, study, case)
        recs = pvd_records(d)
        for t in times:
            tt, f = min(recs, key=lambda r: abs(r[0] - t))
            step = read_step(f)
            for j, field in enumerate(["speed", "pressure"]):
                c = panel(axes[k, j], step, field, d, tt)
                fig.colorbar(c, ax=axes[k, j], shrink=0.8,
                             label=("|u| [m/s]" if field == "speed" else "p [kPa]"))
                axes[k, j].set_ylabel(case, fontsize=7)
            k += 1
    fig.tight_layout()
    fig.savefig(os.path.join(figures, name), dpi=100)
    print("wrote", name)


if __name__ == "__main__":
    from script_help import answer_help

    answer_help(__doc__)
    if os.path.isdir(os.path.join(out, "fig08", "single")):
        snapshots("fig08", ["single"], [0, 2.6e-6, 3.2e-6, 4.4e-6, 5.7e-6, 7.5e-6],
                  "paper_fig06_07_snapshots.png")
    if os.path.isdir(os.path.join(out, "fig12")):
        snapshots("fig12", ["phi0.05", "phi0.1", "phi0.15"], [1.6e-5], "paper_fig10_11_snapshots.png")
    if os.path.isdir(os.path.join(out, "fig15")):
        snapshots("fig15", ["D2um", "D3um", "D5um"], [1.6e-5], "paper_fig13_14_snapshots.png")
