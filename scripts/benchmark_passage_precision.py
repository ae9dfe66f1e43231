#!/usr/bin/python3
"""What accuracy costs in time for a moving particle: the work-precision of
the single-particle passage (parameters/single-particle.prm: D = 2 um pore,
d = 1 um on the uniform d/4 mesh, Re = 1, explicit convection, 8 us) at
fixed steps (the paper's dt = 1.88e-8 s times 2, 1, 1/2, 1/4, 1/8) and with
adaptive steps (Time stepping/Tolerance = 1e-2 .. 3e-4).

Quantities (as tests/coupling/passage_time_step.py): the inlet and outlet
peaks of tmp_plane / TMP0 - 1 (particle at 3.5-9 um and 12-19 um), the mean
rise inside the pore (particle at 9.5-10.5 um), every step recorded. Their
reference is the Delta t -> 0 limit, Richardson-extrapolated from dt/4 and
dt/8 with order 2 (the scheme's; the observed order is printed): a
consistency reference, the same scheme in the limit, not an independent
one. Error: |value - limit| / |limit| (relative to the rise). Wall time:
the run's own (one rank; set-up and the steady start included), the
smallest of --repeat runs (default 1); steps and rejected steps from
run_summary.txt.

  scripts/benchmark_passage_precision.py [--repeat R] [--quick]
  scripts/benchmark_passage_precision.py --plot-only

--quick leaves out dt/8 (the reference is then dt/2, dt/4). Prints a
markdown table and draws doc/figures/work_precision_passage.png; the runs
stay in output/passage-precision/. Not a test: the wall times are
machine-dependent (a shared 2-core machine: +-20 %)."""
import csv
import json
import os
import re
import subprocess
import sys

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(root, "scripts"))
from prm_overrides import apply_overrides  # noqa: E402
from script_help import answer_help  # noqa: E402

answer_help(__doc__, ["--plot-only", "--quick", "--repeat"])

binary = os.environ.get("PERMEATE_BINARY", os.path.join(root, "build", "permeate"))
base = os.path.join(root, "parameters", "single-particle.prm")
out = os.path.join(root, "output", "passage-precision")
os.makedirs(out, exist_ok=True)
repeat = int(sys.argv[sys.argv.index("--repeat") + 1]) if "--repeat" in sys.argv else 1
quick = "--quick" in sys.argv
dt0 = 1.88e-8
fixed = [0.5, 1, 2, 4] + ([] if quick else [8])
tolerances = [1e-2, 3e-3, 1e-3, 3e-4]


def run(name, over):
    d = os.path.join(out, name)
    path = d + ".prm"
    open(path, "w").write(apply_overrides(open(base).read(), dict(over, **{
        "Simulation control/Output directory": d, "Simulation control/Progress": "off",
        "Output/Field format": "none", "Output/Time series interval": 1})))
    best = None
    for _ in range(repeat):
        subprocess.run([binary, path], capture_output=True, text=True, check=True)
        summary = open(os.path.join(d, "run_summary.txt")).read()
        wall = float(re.search(r"wall time:\s+([0-9.]+)", summary).group(1))
        best = wall if best is None else min(best, wall)
    steps = re.search(r"time steps:\s+(\d+) steps", summary).group(1)
    rej = re.search(r"(\d+) rejected", summary)
    return d, best, int(steps), int(rej.group(1)) if rej else 0


def quantities(d):
    rows = lambda f: list(csv.DictReader(open(os.path.join(d, f))))
    ts, ps = rows("time_series.csv"), rows("particles.csv")
    t0 = float(ts[0]["tmp_plane"])
    rel = [(float(p["x"]), float(r["tmp_plane"]) / t0 - 1) for r, p in zip(ts, ps)]
    inside = [v for x, v in rel if 9.5e-6 < x < 10.5e-6]
    return {"inlet peak": max(v for x, v in rel if 3.5e-6 < x < 9e-6),
            "outlet peak": max(v for x, v in rel if 12e-6 < x < 19e-6),
            "rise inside": sum(inside) / max(1, len(inside))}


data_file = os.path.join(out, "results.json")
if "--plot-only" in sys.argv:
    results = json.load(open(data_file))
else:
    results = []
    for k in fixed:
        d, wall, steps, rej = run(f"fixed_{k:g}", {"Time stepping/Time step": dt0 / k})
        results.append({"run": f"fixed dt/{k:g}" if k >= 1 else f"fixed {1 / k:g} dt",
                        "kind": "fixed", "k": k, "wall": wall, "steps": steps,
                        "rejected": rej, **quantities(d)})
        print(results[-1], flush=True)
    for tol in tolerances:
        d, wall, steps, rej = run(f"adaptive_{tol:g}", {"Time stepping/Tolerance": tol})
        results.append({"run": f"adaptive {tol:g}", "kind": "adaptive", "tol": tol,
                        "wall": wall, "steps": steps, "rejected": rej, **quantities(d)})
        print(results[-1], flush=True)
    json.dump(results, open(data_file, "w"), indent=1)

# The Delta t -> 0 limit from the two finest fixed runs (order 2).
fine = sorted((r for r in results if r["kind"] == "fixed"), key=lambda r: r["k"])
names = ["inlet peak", "outlet peak", "rise inside"]
limit, observed = {}, {}
for q in names:
    a, b, c = fine[-3][q], fine[-2][q], fine[-1][q]
    limit[q] = c + (c - b) / 3
    observed[q] = (__import__("math").log(abs((a - b) / (b - c)), 2)
                   if (b - c) != 0 and (a - b) != 0 else float("nan"))
print(f"\nreference (dt -> 0, Richardson order 2 from dt/{fine[-2]['k']:g} and "
      f"dt/{fine[-1]['k']:g}): " + ", ".join(
          f"{q} {limit[q]:.6g} (observed order {observed[q]:.2f})" for q in names))
print("\n| run | steps | rejected | wall time [s] | inlet peak | error | outlet peak | error "
      "| rise inside | error |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for r in results:
    err = {q: abs(r[q] - limit[q]) / abs(limit[q]) for q in names}
    r["errors"] = err
    print(f"| {r['run']} | {r['steps']} | {r['rejected']} | {r['wall']:.1f} | "
          + " | ".join(f"{r[q]:.5f} | {err[q]:.2%}" for q in names) + " |")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(0)
fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), sharey=False)
for ax, q in zip(axes, names):
    for kind, style in [("fixed", "o-"), ("adaptive", "s--")]:
        rs = [r for r in results if r["kind"] == kind and r["errors"][q] > 0]
        if kind == "fixed":
            rs = [r for r in rs if r is not fine[-1]]  # the reference's own level
        ax.loglog([r["wall"] for r in rs], [r["errors"][q] for r in rs], style,
                  label=f"{kind} steps")
        for r in rs:
            ax.annotate(r["run"].replace("fixed ", "").replace("adaptive ", "tol "),
                        (r["wall"], r["errors"][q]), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
    ax.axhline(0.01, color="grey", lw=0.8, ls=":")
    ax.set_title(q + " of tmp_plane")
    ax.set_xlabel("wall time, one rank [s]")
    ax.set_ylabel("relative error against dt -> 0")
    ax.legend(fontsize=8)
fig.suptitle("Single-particle passage (D = 2 um, d/h = 4): what accuracy costs in time")
fig.tight_layout()
path = os.path.join(root, "doc", "figures", "work_precision_passage.png")
fig.savefig(path, dpi=110)
print(f"\nwrote {path}")
