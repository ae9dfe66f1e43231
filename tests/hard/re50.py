"""Hard case: the pore scene (parameters/pore-flow.prm, D = 2 um) at Re = 50
(`Inflow/Mean velocity = 50`; Re = U d / nu with d = 1 um).

Before: the steady start's Newton iteration diverged (residual 4e9 after
25 iterations) and the run from rest blew up within 100 steps: the jet
leaves the pore at ~200 m/s, its recirculation reaches the open outlet,
and the do-nothing condition lets energy in where fluid enters there. Now
the outlet carries a backflow stabilisation (the boundary term
OutletBackflow, source/fluid/boundary_terms.cc; zero where the flow
leaves), and a steady Newton iteration that does not converge falls back
to continuation in Re from the Stokes solution
(NavierStokesSolver::solve_steady_by_continuation()).

Checked:
* steady runs on the structured mesh (Global refinements 0 and 1) exit 0,
  so Newton converged to 1e-10 (else the run stops); all values finite;
* mesh independence: dp_total changes by < 1e-3 between the two levels
  (measured 6.6e-5), tmp_plane by < 3% (2.5%; it converges like h^0.54,
  doc/fluid.md);
* an independent mesh: the gmsh (unstructured) particle-free mesh of the
  body-fitted reference (run mode `body-fitted particle', first row of
  body_fitted.csv) agrees with the structured level 1 at about the same
  size: dp_total within 1e-3 (3.7e-4), tmp_plane within 1% (1.0e-3),
  tmp_corner within 2% (6.5e-3);
* the unsteady run from rest (implicit convection, the paper's time step,
  80 steps) stays finite and reaches the steady solution: its final
  tmp_corner, tmp_plane and dp_total are within 1e-5 of the steady ones
  (measured <= 1.3e-6), with the kinetic energy bounded by the inflow's
  power at every step after the impulsive first one (hard_checks.py);
* explicit convection (the default scene's choice) is far outside its
  stability limit at Re = 50 (it still blows up at 1/100 of the paper's
  time step): the run stops with the blow-up message naming `Fluid
  solver/Convection' and `Time stepping/Time step', instead of ending with
  exit 0 and values of 1e142 Pa as before.
* at Re = 200 on level 0 Newton from the initial state does not converge
  even so: the steady solve goes through the continuation (Stokes, 1, 2,
  ..., 128, 200) and converges; with `Nonlinear max iterations' = 3 not
  even its first step converges, and the run stops naming the entries.
(The same run from rest on level 0 does not settle: the coarse mesh gives
a bounded oscillation of tmp_corner by about +-12%; not checked here.)"""
import os
import subprocess
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *  # noqa: E402,F403
sys.path.insert(0, os.path.join(sys.argv[1], "hard"))
from hard_checks import check_energy, check_finite  # noqa: E402

project = sys.argv[2]
default = os.path.join(project, "parameters", "pore-flow.prm")
U = 50.0
base = {"Inflow/Mean velocity": U, "Output/Field format": "none"}
QUANTITIES = ("tmp_corner", "tmp_plane", "dp_total")

# 1. Steady solves on two structured meshes.
steady = {}
for g in (0, 1):
    out = f"steady_{g}"
    run(scene(default, {**base, "Simulation control/Run mode": "steady",
                        "Fluid solver/Convection": "implicit",
                        "Mesh/Global refinements": g}, out))
    check_finite(out)
    steady[g] = read_csv(out + "/time_series.csv")[-1]
check(f"dp_total, level 0 against level 1", steady[0]["dp_total"], steady[1]["dp_total"],
      rel=1e-3)
check(f"tmp_plane, level 0 against level 1", steady[0]["tmp_plane"], steady[1]["tmp_plane"],
      rel=0.03)

# 2. The same steady flow on the body-fitted reference's gmsh mesh (no
# particle: the first row of body_fitted.csv; the held disk of the second
# row is only there because the run mode needs one position).
out = "gmsh"
run(scene(default, {**base, "Simulation control/Run mode": "body-fitted particle",
                    "Fluid solver/Convection": "implicit",
                    "Mesh/Global refinements": 0, "Mesh/Pore refinements": 0,
                    "Body-fitted particle/Positions": "2e-6, 3e-6"}, out))
ref = read_csv(out + "/body_fitted.csv")[0]
for q, tol in zip(QUANTITIES, (0.02, 0.01, 1e-3)):
    check(f"{q}: structured level 1 against the gmsh mesh", steady[1][q], ref[q], rel=tol)

# 3. From rest, implicit convection, the paper's time step: to the steady state.
out = "from_rest"
run(scene(default, {**base, "Mesh/Global refinements": 1,
                    "Fluid solver/Convection": "implicit",
                    "Time stepping/Initial condition": "rest",
                    "Time stepping/End time": 80 * 1.88e-8,
                    "Output/Energy diagnostics": "true"}, out))
check_finite(out)
last = read_csv(out + "/time_series.csv")[-1]
for q in QUANTITIES:
    check(f"{q}: from rest after 80 steps against the steady solve", last[q], steady[1][q],
          rel=1e-5)
check_energy(out, U, 6e-6, skip=1)

# 4. Explicit convection: a stop naming the entries, not a silent blow-up.
out = "explicit"
prm = scene(default, {**base, "Mesh/Global refinements": 0,
                      "Time stepping/End time": 40 * 1.88e-8}, out)
p = subprocess.run([PERMEATE, prm], capture_output=True, text=True, timeout=600)
msg = p.stdout + p.stderr
print(msg[-600:])
check_true("explicit convection at Re = 50: the run stops (exit 1)", p.returncode == 1,
           f"(exit {p.returncode})")
check_true("the stop says the flow blew up and names the entries",
           "the run stopped: the flow blew up" in msg and "`Fluid solver/Convection = implicit'"
           in msg and "`Time stepping/Time step'" in msg)
check_finite(out)

# 5. Where Newton from the initial state fails even with the outlet
# stabilised (Re = 200 on level 0), the steady solve continues in Re from
# the Stokes solution; and a stop with the entries named when not even its
# first step converges.
out = "re200"
p = run(scene(default, {**base, "Inflow/Mean velocity": 200.0,
                        "Simulation control/Run mode": "steady",
                        "Fluid solver/Convection": "implicit",
                        "Mesh/Global refinements": 0}, out))
check_true("Re = 200: the steady solve went through the continuation in Re and converged",
           "continuation in Re: Stokes, 1, 2," in p.stdout and ", 200\n" in p.stdout)
check_finite(out)
out = "re200_stop"
prm = scene(default, {**base, "Inflow/Mean velocity": 200.0,
                      "Simulation control/Run mode": "steady",
                      "Fluid solver/Convection": "implicit",
                      "Fluid solver/Nonlinear max iterations": 3,
                      "Mesh/Global refinements": 0}, out)
p = subprocess.run([PERMEATE, prm], capture_output=True, text=True, timeout=600)
msg = p.stdout + p.stderr
check_true("continuation whose first step cannot converge: exit 1 naming the entries",
           p.returncode == 1 and "neither from the initial state at Re = 200 nor from the "
           "Stokes solution" in msg and "`Fluid solver/Nonlinear max iterations'" in msg,
           msg[-300:])
finish()
