#!/usr/bin/python3
"""Clogging statistics (issue 18): the scene parameters/studies/clogging.prm
(one pore of width W in a 2 um thick membrane, monodisperse disks of
d = 1 um fed at phi = 0.15, constant pressure giving U = 1 m/s while the
pore is open) run for several W/d and feed seeds; for each run, whether the
pore clogged within the run and how many particles passed before it did
(N*).

  scripts/clogging_statistics.py [--widths 1.5,2,2.5,3] [--seeds 1,2,3]
      [--phi 0.15] [--speed 1] [--steps 1500] [--jobs 2]
      [--csv doc/data/clogging.csv] [--plot doc/figures/clogging.png]
      [--snapshots out.png --snapshot-runs name,name] [--analyse-only]
      [--merge earlier.csv]

--merge adds the rows of a CSV this script wrote earlier (other seeds; the
runs themselves need not be present) to the summary, the CSV and the plot;
a case run now replaces the merged row of the same W/d, seed, phi and U.

--phi and --speed take lists (the feed's volume fraction; the mean velocity
U the pressure drop is set for, with the time step 1.88e-8 s / U so that a
run of S steps covers the same feed per step).

Definitions (the script's, stated in doc/filtration.md):
* passages: the particles that particles.csv has had in place 3
  (Domain::place_of's "passed": downstream of the membrane, no longer
  meeting the pore; disks resting on the outlet face included), counted by
  id (cumulative: the outlet removes them later; the run summary's "passed
  the membrane over the run" counts the same);
* clogged: over the last 10% of the run the flux stays below 0.25 J0
  (J0 the particle-free flux at t = 0) and at least one particle is in the
  pore or at the membrane face (capture postprocessor). Not its
  `particles_at_rest': the disks of a closed arch vibrate in their contacts
  at 1e-4 to 2e-3 m/s from step to step (while their positions move by
  1e-13 m per step), across the 1e-3 m/s rest speed. 0.25 lies
  above the leak of a closed two-disk arch (7.9% of J0, coupling.arch) and
  below the flux of particles merely crowding the pore (about 0.3 J0 in the
  W/d = 2 runs);
* N*: the passages at the onset of the clog, the last time the flux fell
  below 0.25 J0 before the end.

The pressure drop for each W is p = U H mu (32 / (pi W^2) + 12 T / W^3)
(Hasimoto 1958 for the slit ends, Poiseuille inside; about 1% off the
computed flux, fluid.several_pores). Each run writes clogging-W<w>-s<seed>/
under the working directory (PERMEATE_BINARY: the executable, default
build/permeate)."""
import csv
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(root, "scripts"))
from prm_overrides import apply_overrides  # noqa: E402

binary = os.environ.get("PERMEATE_BINARY", os.path.join(root, "build", "permeate"))
base = os.path.join(root, "parameters", "studies", "clogging.prm")
U, H, MU, T, D_P = 1.0, 6e-6, 1e-3, 2e-6, 1e-6
DT = 1.88e-8        # the time step at U = 1 m/s
PHI = 0.15


def arg(name, default):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def pressure_for(width, speed=U):
    return speed * H * MU * (32 / (math.pi * width ** 2) + 12 * T / width ** 3)


def run_name(ratio, seed, phi=PHI, speed=U):
    name = f"clogging-W{ratio:g}-s{seed}"
    if phi != PHI:
        name += f"-phi{phi:g}"
    if speed != U:
        name += f"-U{speed:g}"
    return name


def run_one(ratio, seed, steps, phi=PHI, speed=U):
    """One run; the time step scales as 1/speed (the same Courant number and
    the same distance per step), the feed's rate with phi and speed."""
    name = run_name(ratio, seed, phi, speed)
    width = ratio * D_P
    over = {"Simulation control/Output directory": name,
            "Simulation control/Progress": "off",
            "Geometry/Membrane/Pore width": f"{width:.12g}",
            "Inflow/Pressure drop": f"{pressure_for(width, speed):.12g}",
            "Inflow/Mean velocity": f"{speed:.12g}",
            "Time stepping/Time step": f"{DT / speed:.12g}",
            "Time stepping/End time": f"{steps * DT / speed:.12g}",
            "Particles/Feed/Volume fraction": f"{phi:.12g}",
            "Particles/Feed/Seed": str(seed)}
    with open(name + ".prm", "w") as f:
        f.write(apply_overrides(open(base).read(), over))
    if not os.path.exists(os.path.join(name, "run_summary.txt")):
        with open(name + ".log", "w") as log:
            subprocess.run([binary, name + ".prm"], stdout=log, stderr=subprocess.STDOUT,
                           check=True)
    return analyse(name, ratio, seed, phi, speed)


def analyse(name, ratio, seed, phi=PHI, speed=U):
    ts = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(name + "/time_series.csv"))]
    tracks = list(csv.DictReader(open(name + "/particles.csv")))
    first_passed = {}
    for r in tracks:
        if int(float(r["place"])) == 3:  # Domain::place_of: passed
            first_passed.setdefault(r["id"], float(r["time"]))
    times = sorted(first_passed.values())

    def passages_at(t):
        return sum(1 for s in times if s <= t + 1e-15)

    J0 = ts[0]["flux"]
    tail = ts[int(0.9 * len(ts)):]
    blocking = [k for k in ts[0] if k.startswith("particles_in_pore_")] + ["particles_at_face"]
    clogged = all(r["flux"] < 0.25 * J0 for r in tail) and all(
        sum(r[k] for k in blocking) >= 1 for r in tail)
    onset = None
    if clogged:
        onset = ts[-1]["time"]
        for r in reversed(ts):
            if r["flux"] >= 0.25 * J0:
                break
            onset = r["time"]
    fed = max(int(r["id"]) for r in tracks) if tracks else 0
    return {"W/d": ratio, "seed": seed, "phi": phi, "U": speed, "steps": len(ts) - 1, "fed": fed,
            "passages": len(times), "clogged": int(clogged),
            "N_star": passages_at(onset) if clogged else "",
            "clog_time": f"{onset:.6g}" if clogged else "",
            "final_flux/J0": f"{ts[-1]['flux'] / J0:.4g}",
            "min_flux/J0": f"{min(r['flux'] for r in ts) / J0:.4g}",
            "at_rest_end": int(ts[-1]["particles_at_rest"])}


def merged(rows, path):
    """@p rows with those of the CSV @p path that this run did not redo,
    typed as analyse() types them, sorted by W/d, phi, U and seed."""
    key = lambda r: (r["W/d"], r["phi"], r["U"], r["seed"])  # noqa: E731
    done = {key(r) for r in rows}
    out = list(rows)
    for r in csv.DictReader(open(path)):
        typed = dict(r)
        for k in ("W/d", "phi", "U"):
            typed[k] = float(r[k])
        for k in ("seed", "steps", "fed", "passages", "clogged", "at_rest_end"):
            typed[k] = int(r[k])
        typed["N_star"] = int(r["N_star"]) if r["N_star"] else ""
        if key(typed) not in done:
            out.append(typed)
    return sorted(out, key=key)


def wilson(fraction, n, z=1.96):
    """The Wilson 95% interval of a binomial fraction from n trials."""
    centre = (fraction + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(fraction * (1 - fraction) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ratios = sorted({r["W/d"] for r in rows})
    frac = [sum(r["clogged"] for r in rows if r["W/d"] == w)
            / sum(1 for r in rows if r["W/d"] == w) for w in ratios]
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
    n_seeds = [sum(1 for r in rows if r["W/d"] == w) for w in ratios]
    lo, hi = zip(*(wilson(f, n) for f, n in zip(frac, n_seeds)))
    a.errorbar(ratios, frac, yerr=[[f - l for f, l in zip(frac, lo)], [h - f for f, h in zip(frac, hi)]],
               fmt="o-", capsize=3)
    a.set_xlabel("W/d")
    a.set_ylabel("fraction of seeds clogged (Wilson 95%)")
    a.set_ylim(-0.05, 1.05)
    a.set_title(f"within {rows[0]['steps']} steps ({', '.join(str(n) for n in n_seeds)} seeds)")
    for r in rows:
        if r["clogged"]:
            b.plot(r["W/d"], r["N_star"], "o", color="C1")
        else:
            b.plot(r["W/d"], r["passages"], "^", color="C0", mfc="none")
    b.set_xlabel("W/d")
    b.set_ylabel("passages")
    b.set_title("N* (filled) / passages of open runs (hollow)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def snapshots(names, path):
    """The end of each named run: the membrane (grey), the disks coloured by
    place (particles.csv `place': 0 suspended, 1 at the face, 2 in the pore,
    3 passed) and the flux left, J/J0."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Rectangle
    fig, axes = plt.subplots(1, len(names), figsize=(3.2 * len(names), 2.6), squeeze=False)
    colours = {0: "C0", 1: "C2", 2: "C3", 3: "C7"}
    for ax, name in zip(axes[0], names):
        prm = open(name + ".prm").read()
        width = float(prm.split("set Pore width")[1].split("=")[1].split()[0])
        tracks = list(csv.DictReader(open(name + "/particles.csv")))
        ts = list(csv.DictReader(open(name + "/time_series.csv")))
        last = tracks[-1]["time"]
        y0, y1 = 3e-6 - width / 2, 3e-6 + width / 2
        for lo, hi in ((0, y0), (y1, H)):
            ax.add_patch(Rectangle((4e-6, lo), T, hi - lo, color="0.7"))
        for r in tracks:
            if r["time"] == last:
                ax.add_patch(Circle((float(r["x"]), float(r["y"])), 0.5 * float(r["d"]),
                                    color=colours[int(float(r["place"]))], alpha=0.8))
        ax.set_xlim(0, 10e-6)
        ax.set_ylim(0, H)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"W/d = {width / D_P:g}, t = {float(last) * 1e6:.3g} us, "
                     f"J/J0 = {float(ts[-1]['flux']) / float(ts[0]['flux']):.2g}", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=150)


def main():
    ratios = [float(w) for w in arg("--widths", "1.5,2,2.5,3").split(",")]
    seeds = [int(s) for s in arg("--seeds", "1,2,3").split(",")]
    steps = int(arg("--steps", "1500"))
    jobs = int(arg("--jobs", "2"))
    phis = [float(v) for v in arg("--phi", str(PHI)).split(",")]
    speeds = [float(v) for v in arg("--speed", str(U)).split(",")]
    cases = [(w, s, f, u) for w in ratios for s in seeds for f in phis for u in speeds]
    if "--analyse-only" in sys.argv:
        rows = [analyse(run_name(*c), *c) for c in cases]
    else:
        with ThreadPoolExecutor(jobs) as pool:
            rows = list(pool.map(lambda c: run_one(c[0], c[1], steps, c[2], c[3]), cases))
    if arg("--merge", ""):
        rows = merged(rows, arg("--merge", ""))
        ratios = sorted({r["W/d"] for r in rows})
    keys = list(rows[0].keys())
    print(",".join(keys))
    for r in rows:
        print(",".join(str(r[k]) for k in keys))
    out = arg("--csv", "")
    if out:
        with open(out, "w", newline="") as f:
            w = csv.DictWriter(f, keys)
            w.writeheader()
            w.writerows(rows)
    for ratio in ratios:
        for phi in phis:
            for speed in speeds:
                sel = [r for r in rows if (r["W/d"], r["phi"], r["U"]) == (ratio, phi, speed)]
                k, n = sum(r["clogged"] for r in sel), max(len(sel), 1)
                lo, hi = wilson(k / n, n)
                print(f"W/d = {ratio:g}, phi = {phi:g}, U = {speed:g} m/s: "
                      f"{k} of {len(sel)} seeds clogged (95% interval {lo:.2f}-{hi:.2f}); "
                      f"N* = {[r['N_star'] for r in sel if r['clogged']]}; "
                      f"passages = {[r['passages'] for r in sel]}")
    if arg("--snapshots", ""):
        snapshots(arg("--snapshot-runs", "").split(","), arg("--snapshots", ""))
    if arg("--plot", ""):
        plot([r for r in rows if (r["phi"], r["U"]) == (phis[0], speeds[0])], arg("--plot", ""))


if __name__ == "__main__":
    from script_help import answer_help

    answer_help(__doc__, ["--analyse-only", "--csv", "--jobs", "--merge",
                          "--phi", "--plot", "--seeds", "--snapshot-runs",
                          "--snapshots", "--speed", "--steps", "--widths"])
    main()
