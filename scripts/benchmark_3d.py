#!/usr/bin/python3
"""Speed of the 3D flow solver (issue 19): the steady Stokes flow in the
round tube of parameters/tube-3d.prm (Hagen-Poiseuille, L = 4 um, diameter
1 um) at several global refinements, with the iterative solver (FGMRES with
the block Schur preconditioner: AMG on the velocity block) and, on request,
the direct one (MUMPS). Prints for each level and rank count: cells, DOFs,
Krylov iterations of the one linear solve, the wall time of the whole run
and of its assembly, preconditioner set-up and linear solve (timer sections
of run_summary.txt), and the relative error of dp_total against the exact
8 mu U L / R^2. Not a test: the times are machine-dependent.

  scripts/benchmark_3d.py [--levels 1,2,3] [--ranks 1,2]
                          [--solvers iterative,direct]
                          [--set 'Sub/Entry=value' ...]

--set changes the scene (e.g. --set 'Geometry/Length=1e-6' for a shorter
tube; the exact dp_total follows the length)."""
import os
import re
import subprocess
import sys
import tempfile
from script_help import answer_help  # noqa: E402
from run_summary import set_overrides, timer_sections  # noqa: E402

answer_help(__doc__, ["--levels", "--ranks", "--set", "--solvers"])

os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(root, "scripts"))
from prm_overrides import apply_overrides  # noqa: E402

binary = os.environ.get("PERMEATE_BINARY", os.path.join(root, "build", "permeate"))
base = open(os.path.join(root, "parameters", "tube-3d.prm")).read()


def listed(name, default):
    if name in sys.argv:
        return sys.argv[sys.argv.index(name) + 1].split(",")
    return default


levels = [int(x) for x in listed("--levels", ["1", "2", "3"])]
ranks = [int(x) for x in listed("--ranks", ["1", "2"])]
solvers = listed("--solvers", ["iterative"])
extra = set_overrides(sys.argv)
work = tempfile.mkdtemp(prefix="permeate-3d-")
# Hagen-Poiseuille: 8 mu U L / R^2 (water, U = 0.5 m/s, R = 0.5 um).
length = float(extra.get("Geometry/Length", 4e-6))
dp_exact = 8 * 1e-3 * 0.5 * length / 0.5e-6**2


def section(summary, name):
    return timer_sections(summary).get(name, float("nan"))


print("| solver | ranks | level | cells | DOFs | Krylov its | wall [s] | assembly [s] "
      "| preconditioner [s] | linear solve [s] | dp_total rel. error |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for solver in solvers:
    for n in ranks:
        for level in levels:
            d = os.path.join(work, f"{solver}_{n}_{level}")
            path = d + ".prm"
            open(path, "w").write(apply_overrides(base, {
                **extra,
                "Simulation control/Run mode": "steady",
                "Simulation control/Output directory": d,
                "Mesh/Global refinements": level,
                "Fluid solver/Linear solver": solver,
                "Output/Field format": "none"}))
            cmd = [binary, path] if n == 1 else ["mpirun", "-np", str(n), binary, path]
            subprocess.run(cmd, check=True, capture_output=True)
            s = open(os.path.join(d, "run_summary.txt")).read()
            cells, dofs = re.search(r"(\d+) cells, (\d+) DOFs", s).groups()
            its = re.search(r"(\d+) Krylov iterations", s)
            wall = float(re.search(r"^wall time:\s+([0-9.]+)", s, re.M).group(1))
            dp = float(re.search(r"dp_total = ([0-9.e+-]+)", s).group(1))
            prec = section(s, "preconditioner setup")
            if prec != prec:  # the direct solver's factorisation
                prec = section(s, "factorisation")
            print(f"| {solver} | {n} | {level} | {cells} | {dofs} | "
                  f"{its.group(1) if its and solver == 'iterative' else '-'} | {wall:.1f} | "
                  f"{section(s, 'assembly (matrix + rhs)'):.1f} | {prec:.1f} | "
                  f"{section(s, 'linear solve'):.1f} | {abs(dp - dp_exact) / dp_exact:.2e} |",
                  flush=True)
