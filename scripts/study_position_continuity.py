#!/usr/bin/python3
"""Is the discrete solution continuous in the particle's position? A disk held
on the centre line of the single-passage scene (parameters/paper/
fig08-single-particle.prm on the uniform 0.25 um mesh, d/h = 4, steady
Stokes), solved at positions x0, x0 + dx, ..., x1; for each case of
`Particles/Coupling' entries, the positions where the second difference of
tmp_plane or of the drag, relative to the value, exceeds 1e-4 (a smooth
dependence gives about dx^2 f'' / f, below 1e-6 at dx = 1 nm) and the
largest of them. A jump J between two positions shows as the pair +J, -J.
tmp_plane is not counted within 5 nm of x = 5.0 um, where the disk's front
touches the plane of the pore's inlet (x = 5.5 um): the plane's fluid
section changes there as a square root, a kink of the quantity itself.

Why it matters: a moving particle sees each jump of this steady response
as a kick of the pressure within one time step, whose size grows as the
step shrinks (doc/coupling.md, "Kicks at small time steps").

  scripts/study_position_continuity.py [--permeate build/permeate]
      [--out DIR] [--from 4.80e-6] [--to 5.05e-6] [--n 250]
      [--cases strip:0,strip:0.1,body:0,body:0.1]   (Extension region:band)
      [--no-run]   (read the outputs of an earlier run in --out)

About 1 s per position and case on one core."""
import argparse
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from prm_overrides import apply_overrides  # noqa: E402


PLANE_CROSSING = 5.0e-6  # the front touches the inlet plane of tmp_plane


def solve(a, base, name, x, region, band):
    if a.no_run:
        return read(name)
    with open(name + ".prm", "w") as f:
        f.write(apply_overrides(base, {
            "Mesh/Coarse cell size": "0.25e-6", "Mesh/Global refinements": "0",
            "Mesh/Pore refinements": "0", "Simulation control/Run mode": "steady",
            "Fluid solver/Convection": "off", "Particles/Motion": "fixed",
            "Particles/Initial particles": f"{x!r}, 3e-6, 0, 0",
            "Particles/Coupling/Extension region": region,
            "Particles/Coupling/Ghost penalty band": band,
            "Output/Field format": "none", "Simulation control/Output directory": name,
            "Simulation control/Progress": "off"}))
    subprocess.run([a.permeate, name + ".prm"], check=True, capture_output=True)
    return read(name)


def read(name):
    t = list(csv.DictReader(open(name + "/time_series.csv")))[-1]
    p = list(csv.DictReader(open(name + "/particles.csv")))[-1]
    return float(t["tmp_plane"]), float(p["fh_x"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--permeate", default=os.path.join(ROOT, "build/permeate"))
    ap.add_argument("--out", default="position_continuity")
    ap.add_argument("--from", dest="x0", type=float, default=4.80e-6)
    ap.add_argument("--to", dest="x1", type=float, default=5.05e-6)
    ap.add_argument("--n", type=int, default=250)
    ap.add_argument("--cases", default="strip:0,strip:0.1,body:0,body:0.1")
    ap.add_argument("--no-run", action="store_true")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    os.chdir(a.out)
    base = open(os.path.join(ROOT, "parameters/paper/fig08-single-particle.prm")).read()
    xs = [a.x0 + (a.x1 - a.x0) * i / a.n for i in range(a.n + 1)]
    print(f"| Extension region | band | positions | second differences > 1e-4 (tmp_plane / drag) "
          f"| largest (tmp_plane / drag) | at x [um] |")
    print("|---|---:|---:|---:|---:|---:|")
    for case in a.cases.split(","):
        region, band = case.split(":")
        values = [solve(a, base, f"{region}-{band}-{i:04d}", x, region, band)
                  for i, x in enumerate(xs)]
        d2 = [[abs(values[i + 1][j] - 2 * values[i][j] + values[i - 1][j]) / abs(values[i][j])
               if j == 1 or abs(xs[i] - PLANE_CROSSING) > 5e-9 else 0.
               for j in (0, 1)] for i in range(1, len(values) - 1)]
        counts = [sum(r[j] > 1e-4 for r in d2) for j in (0, 1)]
        worst = [max(r[j] for r in d2) for j in (0, 1)]
        at = xs[1 + max(range(len(d2)), key=lambda i: max(d2[i]))]
        print(f"| {region} | {band} | {len(xs)} | {counts[0]} / {counts[1]} | "
              f"{worst[0]:.1e} / {worst[1]:.1e} | {at * 1e6:.4f} |", flush=True)


if __name__ == "__main__":
    main()
