#!/usr/bin/python3
"""Does a change of the code move any result? Runs a set of scenes with two
permeate binaries and compares what they write: every CSV file and every
line of run_summary.txt must be the same to the byte, except wall times,
the timer table and the scene's own path. For refactoring (a move of code
must not change a digit); not a test, since it needs two builds.

  scripts/compare_binaries.py OLD_BINARY NEW_BINARY [--work DIR]

The scenes (chosen to pass through every job of the flow solver): the
default passage (local update, capacitance), a free particle with the local
update and with `Particle operator = refactorise', the sedimentation
(moving band, implicit convection), the particle-free pore flow with the
direct and with the iterative solver, DFG 2D-1 (steady), the manufactured
solution and the variable-step BDF2 convergence studies. About 4 minutes
per binary on one core. Exit code 1 when anything differs."""
import os
import subprocess
import sys

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(root, "scripts"))
from prm_overrides import apply_overrides  # noqa: E402

SCENES = [
    ("default", "parameters/default.prm", {}),
    ("free", "tests/coupling/free_particle.prm", {}),
    ("free_refactorise", "tests/coupling/free_particle.prm",
     {"Fluid solver/Particle operator": "refactorise"}),
    ("sedimentation", "tests/coupling/sedimentation.prm", {}),
    ("pore", "parameters/pore-flow.prm", {}),
    ("pore_iterative", "parameters/pore-flow.prm",
     {"Fluid solver/Linear solver": "iterative"}),
    ("dfg1", "parameters/dfg-2d-1.prm", {}),
    ("manufactured", "tests/fluid/manufactured.prm", {}),
    ("bdf_variable", "tests/fluid/bdf_variable.prm", {}),
]


def run_all(binary, out):
    os.makedirs(out, exist_ok=True)
    codes = {}
    for name, base, over in SCENES:
        text = apply_overrides(open(os.path.join(root, base)).read(),
                               {**over, "Simulation control/Output directory":
                                os.path.join(out, name)})
        prm = os.path.join(out, name + ".prm")
        open(prm, "w").write(text)
        p = subprocess.run([binary, prm], cwd=root, capture_output=True,
                           text=True, timeout=1200)
        codes[name] = p.returncode
        print(f"  {name}: exit {p.returncode}", flush=True)
    return codes


def comparable(path, lines):
    """The lines of a written file that must not change."""
    name = os.path.basename(path)
    if name == "run_summary.txt":
        return [l for l in lines if "|" not in l and "wall" not in l
                and not l.startswith(("scene:", "permeate convergence study"))]
    if name.endswith(".csv") and lines and "wall" in lines[0]:
        keep = [i for i, h in enumerate(lines[0].split(",")) if "wall" not in h]
        return [",".join(f for i, f in enumerate(l.split(",")) if i in keep)
                for l in lines]
    return lines


def compare(a, b):
    differ = 0
    for top, _, files in os.walk(a):
        for f in sorted(files):
            if not f.endswith((".csv", ".txt")):
                continue
            pa = os.path.join(top, f)
            rel = os.path.relpath(pa, a)
            pb = os.path.join(b, rel)
            if not os.path.exists(pb):
                print(f"  missing in the new run: {rel}")
                differ += 1
                continue
            la = comparable(pa, open(pa).read().splitlines())
            lb = comparable(pb, open(pb).read().splitlines())
            if la != lb:
                differ += 1
                first = next((i for i, (x, y) in enumerate(zip(la, lb)) if x != y),
                             min(len(la), len(lb)))
                print(f"  differs: {rel}, line {first + 1}")
    return differ


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    old, new = (os.path.abspath(x) for x in argv[:2])
    work = (os.path.abspath(argv[argv.index("--work") + 1]) if "--work" in argv
            else os.path.join(root, "output", "compare_binaries"))
    print(f"old: {old}")
    codes_old = run_all(old, os.path.join(work, "old"))
    print(f"new: {new}")
    codes_new = run_all(new, os.path.join(work, "new"))
    differ = compare(os.path.join(work, "old"), os.path.join(work, "new"))
    differ += sum(codes_old[k] != codes_new[k] for k in codes_old)
    print(f"{len(SCENES)} scenes: {'identical' if not differ else str(differ) + ' differences'}"
          " (wall times aside)")
    return 1 if differ else 0


if __name__ == "__main__":
    from script_help import answer_help

    answer_help(__doc__, ["--work"])
    sys.exit(main(sys.argv[1:]))
