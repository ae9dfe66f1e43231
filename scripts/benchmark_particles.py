#!/usr/bin/python3
"""Cost of a coupled step against the number of particles (issue 21): the
D = 5 um pore scene of the paper's Fig. 12 (parameters/paper/fig12-volume-
fraction.prm, d/h = 4, explicit convection, the paper's time step) with the
feed off and N particles held on a grid upstream of the pore and inside it
(free particles, released at the start with the inflow velocity), N = 0, 1,
4, 16, 32 by default.

Per step = (wall(S + M steps) - wall(S steps)) / M with S = 5 and M = 20
(--steps M), so that set-up and the steady start cancel; the ratio to N = 0
is printed with the bound 1 + 0.1 N of the issue. Not a test: the figures
are machine dependent.

--repeat R runs R rounds, each of every N in turn (short and long run), and
prints the median over the rounds of the per-step cost and of the ratio to
N = 0 of the same round, with the ratio's range. The machine's speed
drifts (the same run took 12.7 to 19.3 s of CPU on 2026-12-25), and a ratio
within one round holds better than one between runs minutes apart; a wide
range says the figure is not settled. The four factorisations of A0 at the
start (about 2 s together) vary by about 0.2 s between runs, +-10 ms a step
over the default 20 steps: against the 25-50 ms of a particle-free step,
--steps 100 gives a ratio that holds.

  scripts/benchmark_particles.py [--np P] [--repeat R] [--steps M]
                                 [--counts 0,1,4,16,32]
                                 [--set 'Sub/Entry=value' ...] [--sections]

With --sections, where the time of a step goes: the TimerOutput sections
of run_summary.txt, (long - short) / M per step, for every N (the first
round)."""
import os
import re
import statistics
import subprocess
import sys
import tempfile

# Open MPI refuses to run as root unless told that it is intended (the CI
# machines run as root).
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(root, "scripts"))
from prm_overrides import apply_overrides  # noqa: E402
from script_help import answer_help  # noqa: E402
from run_summary import set_overrides, timer_sections  # noqa: E402

answer_help(__doc__, ["--counts", "--np", "--repeat", "--sections", "--set",
                      "--steps"])

binary = os.environ.get("PERMEATE_BINARY", os.path.join(root, "build", "permeate"))
base = os.path.join(root, "parameters", "paper", "fig12-volume-fraction.prm")


def arg(name, default):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


ranks, repeat = int(arg("--np", 1)), int(arg("--repeat", 1))
window, start_steps = int(arg("--steps", 20)), 5
counts = [int(c) for c in arg("--counts", "0,1,4,16,32").split(",")]
extra = set_overrides(sys.argv)
dt = 1.88e-8


def positions():
    """Particle centres [m]: inside the pore (x 6.25..14.75 um, y 1.5..4.5
    um, 1.5 d apart) first, then upstream (x 1.5..4.5 um, y 0.9..5.1 um), so
    that every N has particles in the pore and, from N = 16, upstream."""
    pore = [(x * 1e-6, y * 1e-6) for x in (6.5, 8, 9.5, 11, 12.5, 14)
            for y in (1.5, 3, 4.5)]
    upstream = [(x * 1e-6, y * 1e-6) for x in (1.5, 3, 4.5)
                for y in (0.9, 2.3, 3.7, 5.1)]
    order = []
    for k in range(max(len(pore), len(upstream))):
        if k < len(pore):
            order.append(pore[k])
        if k < len(upstream):
            order.append(upstream[k])
    return order


work = tempfile.mkdtemp(prefix="permeate-particles-")


def run(n, steps):
    """One run of N particles over STEPS steps: (wall time [s], summary)."""
    d = os.path.join(work, f"n{n}_{steps}")
    over = dict(extra)
    over.update({
        "Simulation control/Output directory": d,
        "Simulation control/Progress": "off",
        "Output/Field format": "none",
        "Time stepping/End time": steps * dt,
        "Particles/Feed/Enabled": "false",
        "Particles/Initial particles": "; ".join(
            f"{x:.4e}, {y:.4e}, 1.0, 0" for x, y in positions()[:n])})
    path = d + ".prm"
    open(path, "w").write(apply_overrides(open(base).read(), over))
    cmd = [binary, path] if ranks == 1 else ["mpirun", "-np", str(ranks), binary, path]
    subprocess.run(cmd, check=True, capture_output=True)
    summary = open(os.path.join(d, "run_summary.txt")).read()
    t = float(re.search(r"^wall time:\s+([0-9.]+)", summary, re.M).group(1))
    return t, summary


# Rounds: every N in turn, so that a drift of the machine's speed falls on
# all N of a round alike.
step, first = {n: [] for n in counts}, {}
for r in range(repeat):
    for n in counts:
        long_t, summary = run(n, start_steps + window)
        short_t, short_summary = run(n, start_steps)
        step[n].append((long_t - short_t) / window)
        if r == 0:
            first[n] = (summary, short_summary)

breakdown = {}
print(f"D = 5 um pore, {ranks} rank(s); per step from {start_steps + window} - "
      f"{start_steps} steps, median of {repeat} round(s)\n")
print("| N | DOFs | per step [ms] | / N = 0 (range) | bound 1 + 0.1 N | "
      "Krylov its / step | fallbacks |")
print("|---:|---:|---:|---:|---:|---:|---:|")
for n in counts:
    summary, short_summary = first[n]
    dofs = re.search(r"(\d+) DOFs", summary).group(1)
    its = lambda s: int(re.search(r"(\d+) Krylov iterations", s).group(1))
    fb = re.search(r"(\d+) local-update fallbacks", summary)
    ratio = "-"
    if 0 in step:
        ratios = [a / b for a, b in zip(step[n], step[0])]
        ratio = f"{statistics.median(ratios):.2f} ({min(ratios):.2f}-{max(ratios):.2f})"
    print(f"| {n} | {dofs} | {statistics.median(step[n]) * 1e3:.1f} | {ratio} | {1 + 0.1 * n:.1f} | "
          f"{(its(summary) - its(short_summary)) / window:.1f} | "
          f"{fb.group(1) if fb else '-'} |")
    a, b = timer_sections(short_summary), timer_sections(summary)
    breakdown[n] = {k: (b[k] - a.get(k, 0)) / window for k in b}

if "--sections" in sys.argv:
    names = sorted({k for d in breakdown.values() for k in d})
    print("\nper step [ms] by timer section (nested sections are inside their parents)\n")
    print("| section | " + " | ".join(f"N = {n}" for n in counts) + " |")
    print("|---|" + "---:|" * len(counts))
    for k in names:
        print(f"| {k} | " + " | ".join(f"{breakdown[n].get(k, 0) * 1e3:.1f}" for n in counts) + " |")
