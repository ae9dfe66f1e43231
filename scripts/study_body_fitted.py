#!/usr/bin/env python3
"""Mesh-convergence studies of the body-fitted particle reference (run mode
`body-fitted particle', doc/validation.md section "Body-fitted particle
reference"): every case is run at successive Mesh/Global refinements (the
gmsh mesh halved each level: nested meshes), and each quantity is given per
level with the observed order p = log2(|v1 - v0| / |v2 - v1|) of the last
three levels and the Richardson extrapolation v2 + (v2 - v1) / (2^p - 1).

  scripts/study_body_fitted.py [--permeate build/permeate] [--out DIR]
                               [--cases a,b,c,d,sweep] [--sweep-level 1]

Cases (the lead's reference numbers):
  a      held disk at the pore centre (10.5, 3) um, levels 0-3, with the
         particle-free values;
  b      free disk on the centre line at 11 positions, levels 0-2: V_x and
         the rise of dp_total, tmp_plane, tmp_corner;
  c      cylinder translating between walls (Faxen), k = 0.1 ... 0.5,
         levels 0-2: F / (mu U);
  d      held disk off-centre at (10.5, 2.6) um, levels 0-3;
  sweep  free disk on the centre line, 40 positions x = 1 ... 20 um, one
         level: doc/data/body_fitted_centre_line.csv.
Writes DIR/<case>/... and, for the sweep, doc/data/. Runs on one rank.
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from prm_overrides import apply_overrides  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PORE = os.path.join(ROOT, "parameters", "body-fitted-particle.prm")
FAXEN = os.path.join(ROOT, "tests", "reference", "translating_cylinder.prm")
CENTRE_LINE = [3.5, 4.5, 5.0, 5.5, 6.0, 7.5, 10.5, 13.5, 15.5, 16.0, 17.0]


def faxen(k):
    """Faxen's series (benchmarks.md): F / (mu U) of a cylinder of radius a
    midway between walls 2l apart, k = a / l."""
    return 4 * math.pi / (math.log(1 / k) - 0.9157 + 1.7244 * k**2
                          - 1.7302 * k**4 + 2.4056 * k**6 - 4.5913 * k**8)


def write_scene(base, overrides, path, out):
    over = {**overrides, "Simulation control/Output directory": out,
            "Simulation control/Progress": "off"}
    with open(path, "w") as f:
        f.write(apply_overrides(open(base).read(), over))


def run(permeate, base, overrides, out):
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if os.path.isdir(out):
        shutil.rmtree(out)
    prm = out + ".prm"
    write_scene(base, overrides, prm, out)
    p = subprocess.run([permeate, prm], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{prm} failed:\n{p.stdout}\n{p.stderr}")
    with open(os.path.join(out, "body_fitted.csv")) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def extrapolate(values):
    """(order, extrapolated value, error estimate of the finest level)."""
    if len(values) < 3:
        return float("nan"), values[-1], abs(values[-1] - values[-2])
    v0, v1, v2 = values[-3:]
    d1, d2 = v1 - v0, v2 - v1
    if d2 == 0:
        return float("inf"), v2, 0.0
    if d1 == 0 or d1 * d2 < 0 or abs(d1 / d2) <= 1.05:
        # Not monotone (or not converging): no extrapolation; the last
        # difference is the error estimate.
        return float("nan"), v2, abs(d2)
    p = math.log2(abs(d1 / d2))
    ext = v2 + d2 / (2**p - 1)
    return p, ext, abs(ext - v2)


def table(title, rows, quantities, fmt="{:.7g}"):
    """rows: list of (level, row dict). Markdown: value per level, order,
    extrapolated value, estimated error of the finest level."""
    lines = [f"\n{title}\n", "| quantity | " + " | ".join(f"level {l}" for l, _ in rows)
             + " | order | extrapolated | est. error of finest |",
             "|---" * (len(rows) + 4) + "|"]
    for q in quantities:
        v = [r[q] for _, r in rows]
        p, ext, err = extrapolate(v)
        lines.append(f"| {q} | " + " | ".join(fmt.format(x) for x in v)
                     + f" | {p:.2f} | {fmt.format(ext)} | {err:.2g} |")
    lines.append("| cells | " + " | ".join(str(int(r['cells'])) for _, r in rows) + " | | | |")
    lines.append("| DOFs | " + " | ".join(str(int(r['dofs'])) for _, r in rows) + " | | | |")
    lines.append("| wall time [s] | " + " | ".join(f"{r['wall_time']:.2f}" for _, r in rows)
                 + " | | | |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--permeate", default=os.path.join(ROOT, "build", "permeate"))
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "body-fitted-study"))
    ap.add_argument("--cases", default="a,b,c,d,sweep")
    ap.add_argument("--sweep-level", type=int, default=1)
    ap.add_argument("--max-level", type=int, default=3)
    args = ap.parse_args()
    cases = args.cases.split(",")
    report = []

    def emit(text):
        print(text, flush=True)
        report.append(text)

    if "a" in cases or "d" in cases:
        for case, y in (("a", 3.0), ("d", 2.6)):
            if case not in cases:
                continue
            levels = range(0, args.max_level + 1)
            rows, free = [], []
            for l in levels:
                r = run(args.permeate, PORE,
                        {"Mesh/Global refinements": l,
                         "Body-fitted particle/Positions": f"10.5e-6, {y}e-6",
                         "Body-fitted particle/Motion": "held",
                         "Body-fitted particle/Particle-free reference":
                             "true" if case == "a" else "false"},
                        os.path.join(args.out, case, f"level{l}"))
                rows.append((l, r[-1]))
                if case == "a":
                    free.append((l, r[0]))
            emit(table(f"Case {case}: held disk at (10.5, {y}) um, Stokes", rows,
                       ["drag", "lift", "torque", "dp_total", "tmp_plane", "tmp_corner",
                        "dp_total_rise", "tmp_plane_rise", "tmp_corner_rise"]))
            if case == "a":
                emit(table("Case a: the particle-free values (same mesh sizes)", free,
                           ["dp_total", "tmp_plane", "tmp_corner", "flux"]))

    if "b" in cases:
        levels = range(0, min(args.max_level, 2) + 1)
        per_level = {}
        for l in levels:
            per_level[l] = run(args.permeate, PORE,
                               {"Mesh/Global refinements": l,
                                "Body-fitted particle/Positions":
                                    "; ".join(f"{x}e-6, 3e-6" for x in CENTRE_LINE),
                                "Body-fitted particle/Motion": "free"},
                               os.path.join(args.out, "b", f"level{l}"))
        emit(table("Case b: particle-free reference row", [(l, per_level[l][0]) for l in levels],
                   ["dp_total", "tmp_plane", "tmp_corner"]))
        for q in ("vx", "dp_total_rise", "tmp_plane_rise", "tmp_corner_rise", "omega"):
            lines = [f"\nCase b: free disk on the centre line y = 3 um, {q}\n",
                     "| x [um] | " + " | ".join(f"level {l}" for l in levels)
                     + " | order | extrapolated | est. error of finest |",
                     "|---" * (len(levels) + 4) + "|"]
            for i, x in enumerate(CENTRE_LINE):
                v = [per_level[l][i + 1][q] for l in levels]
                p, ext, err = extrapolate(v)
                lines.append(f"| {x} | " + " | ".join(f"{a:.7g}" for a in v)
                             + f" | {p:.2f} | {ext:.7g} | {err:.2g} |")
            emit("\n".join(lines))
        l = max(levels)
        emit(f"\nCase b, level {l}: {int(per_level[l][1]['dofs'])}-"
             f"{max(int(r['dofs']) for r in per_level[l][1:])} DOFs, "
             f"{sum(r['wall_time'] for r in per_level[l]):.1f} s for "
             f"{len(per_level[l])} solves")

    if "c" in cases:
        levels = range(0, min(args.max_level, 2) + 1)
        lines = ["\nCase c: cylinder translating midway between walls, F/(mu U)\n",
                 "| k = a/l | " + " | ".join(f"level {l}" for l in levels)
                 + " | order | extrapolated | Faxen series | rel. difference | R asymmetry | DOFs (finest) | wall time (finest) [s] |",
                 "|---" * (len(levels) + 8) + "|"]
        for k in (0.1, 0.2, 0.3, 0.4, 0.5):
            rs = [run(args.permeate, FAXEN,
                      {"Mesh/Global refinements": l, "Particles/Diameter": 2 * k},
                      os.path.join(args.out, "c", f"k{k}_level{l}"))[-1] for l in levels]
            v = [-r["drag"] for r in rs]
            p, ext, err = extrapolate(v)
            f = faxen(k)
            lines.append(f"| {k} | " + " | ".join(f"{a:.9g}" for a in v)
                         + f" | {p:.2f} | {ext:.9g} | {f:.6g} | {(ext - f) / f:.2e} | "
                         f"{rs[-1]['r_asymmetry']:.1e} | {int(rs[-1]['dofs'])} | "
                         f"{rs[-1]['wall_time']:.2f} |")
        emit("\n".join(lines))

    if "sweep" in cases:
        xs = [1 + 19 * i / 39 for i in range(40)]
        out = os.path.join(args.out, "sweep")
        rows = run(args.permeate, PORE,
                   {"Mesh/Global refinements": args.sweep_level,
                    "Body-fitted particle/Positions": "; ".join(f"{x:.6g}e-6, 3e-6" for x in xs),
                    "Body-fitted particle/Motion": "free"}, out)
        data = os.path.join(ROOT, "doc", "data")
        os.makedirs(data, exist_ok=True)
        shutil.copy(os.path.join(out, "body_fitted.csv"),
                    os.path.join(data, "body_fitted_centre_line.csv"))
        emit(f"\nSweep: 40 free positions at level {args.sweep_level}, "
             f"{sum(r['wall_time'] for r in rows):.1f} s in all, "
             f"{int(rows[1]['dofs'])}-{max(int(r['dofs']) for r in rows[1:])} DOFs; "
             "doc/data/body_fitted_centre_line.csv")

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "report.md"), "a") as f:
        f.write("\n".join(report) + "\n")


if __name__ == "__main__":
    main()
