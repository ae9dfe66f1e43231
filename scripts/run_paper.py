#!/usr/bin/python3
"""Run the scenes of Ishigami et al. 2013 (section 3) and draw the figures.

  scripts/run_paper.py fig05|fig08|fig12|fig15|all [--np N] [--plot-only]
                       [--set 'Subsection/Entry=value' ...]

Each study runs parameters/paper/<scene>.prm, once per case of its sweep,
into output/paper/<study>/<case>/, then writes doc/figures/paper_<study>*.png
and prints the numbers doc/paper-reproduction.md quotes. --set overrides
entries of every case (e.g. a coarser mesh for a quick look). The binary is
build/permeate, or $PERMEATE_BINARY if set."""
import argparse
import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from prm_overrides import apply_overrides  # noqa: E402
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
figures = os.path.join(root, "doc", "figures")
STUDIES = {
    "fig05": ("fig05-drag.prm", "Re",
              {f"Re{re:g}": {"Physical properties/Kinematic viscosity": 1e-6 / re}
               for re in [0.5, 1, 2, 5, 10, 20, 40]}),
    "fig08": ("fig08-single-particle.prm", "case", {"single": {}}),
    "fig12": ("fig12-volume-fraction.prm", "phi",
              {f"phi{p:g}": {"Particles/Feed/Volume fraction": p} for p in [0.05, 0.10, 0.15]}),
    "fig15": ("fig15-pore-size.prm", "D",
              {f"D{d:g}um": {"Geometry/Membrane/Pore width": d * 1e-6,
                             "Geometry/Membrane/Pore centre": 3e-6} for d in [2, 3, 5]}),
}


def write_scene(base, overrides, outdir, path):
    over = {**overrides, "Simulation control/Output directory": outdir,
            "Simulation control/Progress": "off"}
    open(path, "w").write(apply_overrides(open(base).read(), over))


def read(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def run(study, np_, extra, plot_only, tag=""):
    scene, _, cases = STUDIES[study]
    cases = {c + tag: o for c, o in cases.items()}
    base = os.path.join(root, "parameters", "paper", scene)
    outs = {}
    for case, over in cases.items():
        outdir = os.path.join(root, "output", "paper", study, case)
        outs[case] = outdir
        if plot_only:
            continue
        os.makedirs(outdir, exist_ok=True)
        prm = outdir + ".prm"
        write_scene(base, {**over, **extra}, outdir, prm)
        cmd = [os.environ.get("PERMEATE_BINARY", os.path.join(root, "build", "permeate")), prm]
        if np_ > 1:
            cmd = ["mpirun", "-np", str(np_)] + cmd
        t = time.time()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        print(f"{study} {case}: {time.time() - t:.1f} s wall")
    return outs


def plot_fig05(outs):
    res = []
    for case, d in outs.items():
        re = float(case[2:])
        p = read(d + "/particles.csv")
        res.append((re, 2 * p[-1]["fh_x"] / (1000 * 1.0**2 * 1e-6),
                    abs(p[-1]["fh_x"] - p[-2]["fh_x"]) / abs(p[-1]["fh_x"])))
    res.sort()
    lamb = lambda re: 8 * math.pi / (re * (2.002 - math.log(re)))
    print("\nFig. 5: drag coefficient of the held particle (15 d x 15 d domain)")
    print("| Re | C_D permeate | Lamb/Oseen (unbounded) | Dennis & Chang | last-step change |")
    print("|---|---|---|---|---|")
    dc = {20: 2.045, 40: 1.522}
    for re, cd, ch in res:
        lamb_text = f"{lamb(re):.4f}" if re <= 2 else "(not valid)"
        print(f"| {re:g} | {cd:.4f} | {lamb_text} | {dc.get(re, '')} | {ch:.1e} |")
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.loglog([r[0] for r in res], [r[1] for r in res], "o-", label="permeate (15 d x 15 d)")
    rr = [0.3 + 0.05 * i for i in range(25)]  # Lamb/Oseen holds for Re <~ 1
    ax.loglog(rr, [lamb(r) for r in rr], "k--", label="Lamb/Oseen, unbounded")
    ax.loglog(list(dc), list(dc.values()), "ks", label="Dennis & Chang 1970")
    ax.set_xlabel("Re = U d / nu")
    ax.set_ylabel("C_D")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title("Drag on a held particle (paper Fig. 5)")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "paper_fig05_drag.png"), dpi=110)


def tmp_series(d):
    ts = read(d + "/time_series.csv")
    return ts, ts[0]


def plot_fig08(outs):
    d = outs["single"]
    ts, t0 = tmp_series(d)
    ps = read(d + "/particles.csv")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    t = [r["time"] * 1e6 for r in ts]
    for q in ["tmp_corner", "tmp_plane", "tmp_vertex", "dp_total"]:
        ax[0].plot(t, [r[q] / t0[q] for r in ts], label=q)
    ax[0].set_xlabel("t [us]")
    ax[0].set_ylabel("TMP / TMP(t = 0)")
    ax[0].legend()
    ax[0].set_title("Single particle, D = 2 um (paper Fig. 8)")
    tp = [r["time"] * 1e6 for r in ps]
    ax[1].plot(tp, [math.hypot(r["fh_x"], r["fh_y"]) * 1e3 for r in ps], label="|F_h|")
    ax2 = ax[1].twinx()
    ax2.plot(tp, [r["x"] * 1e6 for r in ps], "k:", label="x of the particle")
    ax2.axhline(5.5, color="gray", lw=0.5)
    ax2.axhline(15.5, color="gray", lw=0.5)
    ax2.set_ylabel("particle x [um] (membrane 5.5-15.5)")
    ax[1].set_xlabel("t [us]")
    ax[1].set_ylabel("|F_h| [mN/m]")
    ax[1].set_title("Hydrodynamic force (paper Fig. 9)")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "paper_fig08_single_particle.png"), dpi=110)
    # Peaks: the largest tmp_plane while the particle crosses each face.
    def peak(lo, hi, ts=ts, ps=ps, t0=t0):
        rows = [(r, p) for r, p in zip(ts, ps) if lo * 1e-6 <= p["x"] <= hi * 1e-6]
        r, p = max(rows, key=lambda rp: rp[0]["tmp_plane"])
        return r["time"] * 1e6, r["tmp_plane"] / t0["tmp_plane"], r["tmp_corner"] / t0["tmp_corner"]
    onset = next(r["time"] for r in ts if abs(r["tmp_plane"] / t0["tmp_plane"] - 1) > 1e-3) * 1e6
    a, b = peak(3.5, 9), peak(12, 19)
    # Largest hydrodynamic force while the particle crosses each face.
    def fmax(rows, lo, hi):
        return max(math.hypot(p["fh_x"], p["fh_y"]) for p in rows if lo * 1e-6 <= p["x"] <= hi * 1e-6)
    fa, fb = fmax(ps, 3.5, 9), fmax(ps, 12, 19)
    # Refinement runs (run_paper.py fig08 --tag _mesh2 / _dt2 ...), if present.
    parent = os.path.dirname(d)
    rfig, rax = plt.subplots(1, 2, figsize=(11, 4))
    for other in sorted(os.listdir(parent)):
        od = os.path.join(parent, other)
        if other == "single" or not os.path.isfile(od + "/run_summary.txt"):
            continue
        ts2, t02 = tmp_series(od)
        ps2 = read(od + "/particles.csv")
        a2, b2 = peak(3.5, 9, ts2, ps2, t02), peak(12, 19, ts2, ps2, t02)
        fa2, fb2 = fmax(ps2, 3.5, 9), fmax(ps2, 12, 19)
        summary = open(od + "/run_summary.txt").read()
        dofs = summary.split("cells, ")[1].split(" DOFs")[0] if "cells, " in summary else "?"
        print(f"  refinement run {other} ({dofs} DOFs): TMP0 {t02['tmp_plane']:.1f} Pa; inlet peak "
              f"{a2[0]:.2f} us (tmp_plane x{a2[1]:.4f}, tmp_corner x{a2[2]:.4f}); outlet peak "
              f"{b2[0]:.2f} us (x{b2[1]:.4f}, x{b2[2]:.4f}); max |F_h| inlet {fa2 * 1e3:.4f} mN/m "
              f"({100 * (fa2 / fa - 1):+.2f}% vs single), outlet {fb2 * 1e3:.4f} mN/m ({100 * (fb2 / fb - 1):+.2f}%)")
        k = 0 if "_dt" in other else 1
        rax[k].plot([r["time"] * 1e6 for r in ts2], [r["tmp_plane"] / t02["tmp_plane"] for r in ts2],
                    lw=1, label=other)
    for k, title in enumerate(["time step", "mesh"]):
        rax[k].plot(t, [r["tmp_plane"] / t0["tmp_plane"] for r in ts], "k", lw=1.5, label="single")
        rax[k].set_xlabel("t [us]")
        rax[k].set_ylabel("tmp_plane / TMP(t = 0)")
        rax[k].set_title(f"Single particle: {title} refinement")
        rax[k].legend(fontsize=8)
    rfig.tight_layout()
    rfig.savefig(os.path.join(figures, "paper_fig08_refinement.png"), dpi=110)
    print(f"\nFig. 8 ({ts[0]['tmp_plane']:.1f} Pa particle-free tmp_plane): onset (|tmp_plane/TMP0 - 1| > 1e-3) at {onset:.2f} us; inlet peak "
          f"{a[0]:.2f} us (tmp_plane x{a[1]:.4f}, tmp_corner x{a[2]:.4f}); outlet peak "
          f"{b[0]:.2f} us (tmp_plane x{b[1]:.4f}, tmp_corner x{b[2]:.4f}); max |F_h| inlet "
          f"{fa * 1e3:.4f} mN/m, outlet {fb * 1e3:.4f} mN/m; paper: onset 2.2, peaks 3.1 and 5.6 us")


def plot_series(outs, study, title, label):
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    print(f"\n{title}")
    print("| case | TMP0 [Pa] (tmp_plane) | max / TMP0 | min / TMP0 over the last half | mean / TMP0 over the last half | particles at the end |")
    print("|---|---|---|---|---|---|")
    for case, d in outs.items():
        ts, t0 = tmp_series(d)
        t = [r["time"] * 1e6 for r in ts]
        for k, q in enumerate(["tmp_plane", "tmp_corner"]):
            ax[k].plot(t, [r[q] / t0[q] for r in ts], label=f"{label} {case}")
        half = [r["tmp_plane"] / t0["tmp_plane"] for r in ts if r["time"] > ts[-1]["time"] / 2]
        print(f"| {case} | {t0['tmp_plane']:.1f} | {max(r['tmp_plane'] for r in ts) / t0['tmp_plane']:.4f} "
              f"| {min(half):.4f} | {sum(half) / len(half):.4f} | {int(ts[-1]['n_particles'])} |")
    # Refinement runs (run_paper.py fig12 --tag _mesh1 / _dt2 ...), if present.
    parent = os.path.dirname(next(iter(outs.values())))
    extra = sorted(o for o in os.listdir(parent)
                   if os.path.isfile(os.path.join(parent, o, "run_summary.txt")) and o not in outs)
    if extra:
        print("\nRefinement runs (same statistics; DOFs at the end, wall time from the run summary):")
        print("| run | DOFs | wall [s] | max / TMP0 | min / TMP0 over the last half | mean / TMP0 over the last half |")
        print("|---|---|---|---|---|---|")
        for case in list(outs) + extra:
            d = os.path.join(parent, case)
            ts, t0 = tmp_series(d)
            half = [r["tmp_plane"] / t0["tmp_plane"] for r in ts if r["time"] > ts[-1]["time"] / 2]
            summary = open(d + "/run_summary.txt").read()
            dofs = summary.split("cells, ")[1].split(" DOFs")[0] if "cells, " in summary else "?"
            wall = summary.split("wall time:")[1].split()[0] if "wall time:" in summary else "?"
            print(f"| {case} | {dofs} | {wall} | {max(r['tmp_plane'] for r in ts) / t0['tmp_plane']:.4f} "
                  f"| {min(half):.4f} | {sum(half) / len(half):.4f} |")
    for k, q in enumerate(["tmp_plane", "tmp_corner"]):
        ax[k].set_xlabel("t [us]")
        ax[k].set_ylabel(f"{q} / {q}(t = 0)")
        ax[k].legend()
        ax[k].set_title(title)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, f"paper_{study}.png"), dpi=110)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("study", choices=list(STUDIES) + ["all"])
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--tag", default="",
                    help="suffix of the case directories (e.g. for a refinement study)")
    a = ap.parse_args()
    extra = dict(s.split("=", 1) for s in a.set)
    os.makedirs(figures, exist_ok=True)
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    for s in (list(STUDIES) if a.study == "all" else [a.study]):
        outs = run(s, a.np, extra, a.plot_only, a.tag)
        if a.tag:
            continue  # refinement runs are reported by the plain fig08 plot
        {"fig05": plot_fig05, "fig08": plot_fig08,
         "fig12": lambda o: plot_series(o, "fig12", "Volume fraction, D = 5 um (paper Fig. 12)", ""),
         "fig15": lambda o: plot_series(o, "fig15", "Pore size, phi = 0.05 (paper Fig. 15)", "")}[s](outs)
