#!/usr/bin/python3
"""The TMP signature of one particle on the pore's centre line, two ways:
the quasi-steady body-fitted solution (run mode `body-fitted particle',
force-free disk at 40 positions, Stokes: one gmsh mesh and one steady solve
per position) and the unsteady immersed (cut-cell) run of the paper's
single-particle scene at low Reynolds number, where the quasi-steady
solution is the exact reference (U = 0.01 m/s, dt x 100, Convection = off,
no DEM forces; the mesh of parameters/paper/fig08-single-particle.prm,
d/h = 4). Both as the rise of tmp_plane and dp_total over the
particle-free value, relative to it (Stokes: independent of U).

  scripts/plot_signature.py DIR      DIR holds bf_line/, lowre/ and
                                     lowre_free/ (the runs of
                                     parameters/studies/signature-*.prm)
Draws doc/figures/signature_body_fitted_vs_immersed.png and prints the
differences at the positions of the body-fitted sweep."""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from script_help import answer_help  # noqa: E402

answer_help(__doc__)

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
d = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "output", "signature")
bf = list(csv.DictReader(open(os.path.join(d, "bf_line", "body_fitted.csv"))))
free, bf = bf[0], [r for r in bf[1:] if r["x"] != "nan"]
ts = list(csv.DictReader(open(os.path.join(d, "lowre", "time_series.csv"))))
ps = list(csv.DictReader(open(os.path.join(d, "lowre", "particles.csv"))))
# The particle-free flow of the same mesh and inflow (lowre_free/, a steady
# Stokes run): the rises are relative to it, as the body-fitted ones are to
# their own particle-free mesh.
pf = list(csv.DictReader(open(os.path.join(d, "lowre_free", "time_series.csv"))))[-1]
t0 = {k: float(pf[k]) for k in ("tmp_plane", "dp_total")}
# Row 0 is the steady start with the particle at its prescribed initial
# velocity, before it is released: not a force-free state.
ts, ps = ts[1:], ps[1:]
xi = np.array([float(p["x"]) for p in ps])
imm = {k: np.array([float(r[k]) / t0[k] - 1 for r in ts[:len(ps)]]) for k in t0}
xb = np.array([float(r["x"]) for r in bf])
ref = {k: np.array([float(r[k + "_rise"]) / float(free[k]) for r in bf]) for k in t0}

fig, ax = plt.subplots(1, 2, figsize=(11, 3.8))
for a, k in zip(ax, ("tmp_plane", "dp_total")):
    a.plot(xi * 1e6, imm[k] * 100, "-", label="immersed, unsteady (U = 0.01 m/s)")
    a.plot(xb * 1e6, ref[k] * 100, "ko", ms=4, label="body-fitted, quasi-steady")
    for x in (5.5, 15.5):
        a.axvline(x, color="grey", lw=0.8)
    a.set_xlabel("particle centre x [um] (membrane 5.5 ... 15.5 um)")
    a.set_ylabel(f"{k} rise / particle-free value [%]")
    a.grid(alpha=0.3)
    a.legend(fontsize=8)
fig.suptitle("One particle (d = 1 um) through the D = 2 um pore, Stokes")
fig.tight_layout()
path = os.path.join(root, "doc", "figures", "signature_body_fitted_vs_immersed.png")
fig.savefig(path, dpi=110)
print(f"figure: {os.path.relpath(path, root)}")
print("x [um] | tmp_plane rise bf / immersed [%] | dp_total rise bf / immersed [%]")
for j, x in enumerate(xb):
    if xi.min() <= x <= xi.max():
        vals = [(ref[k][j], np.interp(x, xi, imm[k])) for k in t0]
        print(f"{x * 1e6:6.2f} | {vals[0][0] * 100:8.4f} / {vals[0][1] * 100:8.4f} | "
              f"{vals[1][0] * 100:8.4f} / {vals[1][1] * 100:8.4f}")
