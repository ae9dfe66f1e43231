#!/usr/bin/python3
"""Coupling benchmark: wall time per fluid step of the single-particle scene
(parameters/single-particle.prm, one rank) against penalty strength, particle
count, linear solver and mesh strategy. Prints a markdown table; not a test.

Every case uses the smoothed indicator unless it says otherwise. Time per
step is the difference of a 400-step and a 100-step run divided by
300, so that set-up and the initial steady solve cancel. Krylov iterations
per step (iterative solver) come from the run summary's work line.

  scripts/benchmark_coupling.py [--cases N] [--repeat R]

--cases N runs the first N cases only; each run is repeated R times (default
3) and the fastest is kept, which removes most of the noise of a shared
machine.
"""
import os
import re
import subprocess
import sys
import tempfile

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
binary = os.environ.get("PERMEATE_BINARY", os.path.join(root, "build", "permeate"))
base = os.path.join(root, "parameters", "single-particle.prm")


def particles(n):
    """n particles upstream of the pore on a staggered grid (x, y in um)."""
    pts = [(1.0 + 1.3 * (k // 4), 0.9 + 1.4 * (k % 4) + 0.3 * ((k // 4) % 2)) for k in range(n)]
    return "; ".join(f"{x * 1e-6:g}, {y * 1e-6:g}, 1.0, 0" for x, y in pts)


CASES = [
    ("no particle", {"Particles/Initial particles": ""}),
    ("1 particle, eps/dt = 0 (direct forcing)", {}),
    ("1 particle, eps/dt = 0.1", {"Particles/Coupling/Penalty time ratio": 0.1}),
    ("1 particle, eps/dt = 1", {"Particles/Coupling/Penalty time ratio": 1}),
    ("1 particle, eps/dt = 10", {"Particles/Coupling/Penalty time ratio": 10}),
    ("4 particles", {"Particles/Initial particles": particles(4)}),
    ("8 particles", {"Particles/Initial particles": particles(8)}),
    ("12 particles", {"Particles/Initial particles": particles(12)}),
    ("1 particle, cut-cell indicator", {"Particles/Coupling/Indicator": "cut cell"}),
    ("iterative solver, no particle", {"Particles/Initial particles": "",
                                       "Fluid solver/Linear solver": "iterative"}),
    ("iterative solver, 1 particle, eps/dt = 0", {"Fluid solver/Linear solver": "iterative"}),
    ("iterative solver, 1 particle, eps/dt = 10", {"Fluid solver/Linear solver": "iterative",
                                                   "Particles/Coupling/Penalty time ratio": 10}),
    ("1 particle, moving band (+1 level, margin 0.3 um)",
     {"Mesh/Particle refinements": 1, "Mesh/Particle refinement region": "moving band",
      "Mesh/Particle refinement margin": 0.3e-6}),
    ("1 particle, static path region at the band's level (Pore refinements = 2)",
     {"Mesh/Pore refinements": 2}),
]


def write(path, overrides, outdir, steps):
    text = [open(base).read(), "\n"]
    over = {"Particles/Coupling/Indicator": "smoothed", **overrides,
            "Time stepping/End time": steps * 1.88e-8,
            "Output/Field format": "none", "Output/Time series interval": 1000,
            "Simulation control/Output directory": outdir,
            "Simulation control/Progress": "off"}
    for key, value in over.items():
        *subs, entry = key.split("/")
        text += [f"subsection {s}\n" for s in subs]
        text.append(f"  set {entry} = {value}\n")
        text.append("end\n" * len(subs))
    open(path, "w").write("".join(text))


def summary(outdir):
    s = open(outdir + "/run_summary.txt").read()
    wall = float(re.search(r"^wall time:\s+(\S+)", s, re.M).group(1))
    krylov = int(re.search(r"(\d+) Krylov iterations", s).group(1))
    dofs = re.search(r"cells, (\d+) DOFs", s).group(1)
    return wall, krylov, dofs


def main():
    cases = CASES
    repeat = int(sys.argv[sys.argv.index("--repeat") + 1]) if "--repeat" in sys.argv else 3
    if "--cases" in sys.argv:
        cases = CASES[:int(sys.argv[sys.argv.index("--cases") + 1])]
    tmp = tempfile.mkdtemp(prefix="permeate-bench-")
    env = {**os.environ, "OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}
    print("| case | DOFs (end) | ms per step | vs no particle | Krylov its per step |")
    print("|---|---|---|---|---|")
    reference = None
    for name, over in cases:
        r = {}
        for steps in (100, 400):
            best = None
            for k in range(repeat):
                out = os.path.join(tmp, f"{steps}-{k}-{abs(hash(name))}")
                prm = out + ".prm"
                write(prm, over, out, steps)
                subprocess.run([binary, prm], check=True, stdout=subprocess.DEVNULL, env=env)
                res = summary(out)
                if best is None or res[0] < best[0]:
                    best = res
            r[steps] = best
        per = (r[400][0] - r[100][0]) / 300
        its = (r[400][1] - r[100][1]) / 300
        if reference is None:
            reference = per
        print(f"| {name} | {r[400][2]} | {per * 1e3:.1f} | {100 * (per / reference - 1):+.0f}% "
              f"| {its:.1f} |", flush=True)


if __name__ == "__main__":
    main()
