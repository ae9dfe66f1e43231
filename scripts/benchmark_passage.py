#!/usr/bin/python3
"""Speed of the coupled scheme on the paper's single passage
(parameters/single-particle.prm: D = 2 um pore, d = 1 um, d/h = 4, Re = 1,
dt = 1.88e-8 s, 425 steps, explicit convection). Prints, for the scene with
its particle and without it (the same mesh and steps):
  * the wall time of the whole run (one rank, or --np N),
  * the cost of one step: (wall(425 steps) - wall(25 steps)) / 400, so that
    set-up and the steady start cancel,
  * the ratio coupled / particle-free,
  * the timer sections of the coupled run (run_summary.txt).
Not a test: the numbers are machine-dependent (a shared 2-core machine is
noisy by +-20 %); --repeat R keeps the fastest of R runs (default 1).

  scripts/benchmark_passage.py [--np N] [--repeat R] [--steps S]
                               [--set 'Sub/Entry=value' ...]

--steps S times S steps instead of the whole passage (the first S steps:
the particle upstream of the pore); --set adds entries to both runs."""
import os
import re
import subprocess
import sys
import tempfile
from script_help import answer_help  # noqa: E402
from run_summary import set_overrides  # noqa: E402

answer_help(__doc__, ["--np", "--repeat", "--set", "--steps"])

# Open MPI refuses to run as root unless told that it is intended (the CI
# machines run as root).
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(root, "scripts"))
binary = os.environ.get("PERMEATE_BINARY", os.path.join(root, "build", "permeate"))
base = os.path.join(root, "parameters", "single-particle.prm")
arg = lambda name, default: (int(sys.argv[sys.argv.index(name) + 1])
                             if name in sys.argv else default)
ranks, repeat, steps = arg("--np", 1), arg("--repeat", 1), arg("--steps", 425)
extra = set_overrides(sys.argv)
work = tempfile.mkdtemp(prefix="permeate-passage-")


def with_overrides(text, over):
    try:
        from prm_overrides import apply_overrides
        return apply_overrides(text, over)
    except ImportError:  # older checkouts: appended overrides
        out = [text, "\n"]
        for key, value in over.items():
            parts = key.split("/")
            out += [f"subsection {s}\n" for s in parts[:-1]]
            out += [f"  set {parts[-1]} = {value}\n", "end\n" * (len(parts) - 1)]
        return "".join(out)


def run(name, over):
    best = None
    for _ in range(repeat):
        d = os.path.join(work, name)
        path = d + ".prm"
        open(path, "w").write(with_overrides(open(base).read(), dict(extra, **over, **{
            "Simulation control/Output directory": d, "Simulation control/Progress": "off",
            "Output/Field format": "none"})))
        cmd = ([binary, path] if ranks == 1 else ["mpirun", "-np", str(ranks), binary, path])
        subprocess.run(cmd, check=True, capture_output=True)
        summary = open(os.path.join(d, "run_summary.txt")).read()
        t = float(re.search(r"^wall time:\s+([0-9.]+)", summary, re.M).group(1))
        if best is None or t < best[0]:
            best = (t, summary)
    return best


rows = {}
for label, over in [("coupled", {}), ("particle-free", {"Particles/Initial particles": ""})]:
    full, summary = run(label + "_full", dict(over, **{"Time stepping/End time": steps * 1.88e-8}))
    short, _ = run(label + "_25", dict(over, **{"Time stepping/End time": 25 * 1.88e-8}))
    dofs = re.search(r"(\d+) DOFs", summary).group(1)
    rows[label] = (full, (full - short) / (steps - 25), dofs, summary)
print(f"single passage, {ranks} rank(s), {steps} steps\n")
print("| run | DOFs | wall time [s] | per step [ms] |")
print("|---|---:|---:|---:|")
for label, (full, step, dofs, _) in rows.items():
    print(f"| {label} | {dofs} | {full:.1f} | {step * 1e3:.1f} |")
ratio = rows["coupled"][1] / rows["particle-free"][1]
print(f"\ncoupled step / particle-free step: {ratio:.1f}")
print("\ntimer sections of the coupled run:")
print(rows["coupled"][3][rows["coupled"][3].index("+---"):])
