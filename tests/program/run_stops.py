"""What a user can trust about a run's end and its output directory:

* the files of an earlier run in the output directory are removed (only the
  names permeate writes), other files stay;
* a run-time stop ends every rank with the message (1 and 2 ranks), exits
  non-zero, prints no TimerOutput noise and writes run_summary.txt saying
  that the run stopped and why;
* a particle is never lost silently: leaving through the inlet stops the
  run naming the particle."""
import os
import subprocess
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

project = sys.argv[2]
default = os.path.join(project, "parameters", "pore-flow.prm")
cheap = {"Mesh/Global refinements": 0, "Mesh/Corner refinements": 1,
         "Mesh/Pore refinements": 0, "Time stepping/End time": 3.76e-8,
         "Output/Field format": "none"}


def run_limited(prm, ranks=1, timeout=120):
    cmd = [PERMEATE, prm]
    if ranks > 1:
        cmd = [MPIEXEC, "-np", str(ranks)] + cmd
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        return None, "timeout"


# 1. Stale output of an earlier run.
prm = scene(default, cheap, "stale")
os.makedirs("stale")
stale = ["particles.csv", "solution.pvd", "solution_0007.0.vtu", "solution_0007.pvtu",
         "solution-0003.h5", "convergence.csv"]
for f in stale + ["notes.txt"]:
    open(os.path.join("stale", f), "w").write("from an earlier run\n")
rc, msg = run_limited(prm)
check_true("run into a used output directory exits 0", rc == 0, msg[-300:])
for f in stale:
    check_true(f"stale {f} removed", not os.path.exists(os.path.join("stale", f)))
check_true("a file permeate does not write (notes.txt) is kept",
           os.path.exists(os.path.join("stale", "notes.txt")))
check_true("the new time series is there", os.path.exists("stale/time_series.csv"))

# 2. A run-time stop (Newton cannot converge in one iteration), 1 and 2 ranks.
for ranks in (1, 2):
    name = f"newton_stop_{ranks}"
    prm = scene(default, {**cheap, "Simulation control/Run mode": "steady",
                          "Fluid solver/Convection": "implicit",
                          "Fluid solver/Nonlinear max iterations": 1}, name)
    rc, msg = run_limited(prm, ranks)
    check_true(f"{ranks} rank(s): the stop ends the run (no hang)", rc is not None)
    check_true(f"{ranks} rank(s): non-zero exit", rc not in (0, None), f"(exit {rc})")
    check_true(f"{ranks} rank(s): the message says why",
               "the run stopped" in msg and "Newton" in msg, msg[-300:])
    check_true(f"{ranks} rank(s): no TimerOutput noise",
               "TimerOutput objects finalize" not in msg)
    summary = os.path.join(name, "run_summary.txt")
    text = open(summary).read() if os.path.exists(summary) else ""
    check_true(f"{ranks} rank(s): run_summary.txt says the run stopped and why",
               "STOPPED" in text and "Newton" in text, text[:200])

# 3. A particle leaving through the inlet is an error naming it.
prm = scene(default, {**cheap, "Particles/Initial particles": "0.6e-6, 3e-6, -100, 0",
                      "Particles/Motion": "prescribed"}, "inlet_loss")
rc, msg = run_limited(prm)
check_true("a particle leaving through the inlet stops the run", rc == 1, f"(exit {rc})")
check_true("the message names the particle and the reason",
           "particle 1 left the domain through the inlet" in msg, msg[-300:])

# 4. An output directory that cannot be created, on 2 ranks: every rank ends.
open("blocker", "w").write("a file\n")
prm = scene(default, {**cheap, "Simulation control/Output directory": "blocker/out"},
            "blocked")
rc, msg = run_limited(prm, 2)
check_true("2 ranks, uncreatable output directory: no hang", rc is not None)
check_true("2 ranks, uncreatable output directory: exit 2 naming the entry",
           rc == 2 and "Output directory" in msg, msg[-300:])
finish()
