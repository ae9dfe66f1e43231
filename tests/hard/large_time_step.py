"""Hard case: the paper's single-particle passage
(parameters/paper/fig08-single-particle.prm: D = 2 um, d = 1 um, Re = 1,
the uniform 0.25 um mesh, d/h = 4, all DEM forces) at 10 times the paper's
time step, dt = 1.88e-7 s (43 steps for the whole passage). A step then
carries the particle up to 0.75 um = 3 cells (at 4 m/s in the pore), 7.5
times the paper's 0.1 cell, and the fluid it uncovers has no history of
its own (the extension band, 3 |V| dt, reaches 2.25 um into the particle).

Checked:
* the run exits 0 with every value of time_series.csv and particles.csv
  finite;
* the particle stays off the walls (contact force zero throughout) and on
  the centre line within 0.05 d (measured 0.0125 d = 1.25e-8 m; at the
  paper's dt 1e-9 m: the lateral force's step-to-step oscillation, seeded
  by the cut-cell quadrature, grows with dt, doc/coupling.md);
* while it crosses the middle of the pore (9.5 < x < 11.5 um) its velocity
  is within 1% of the force-free velocity of a disk fitted to the mesh at
  x = 10.5 um (run mode `body-fitted particle', Motion = free, the same
  Navier-Stokes problem; 3.998 m/s): the fully developed slit flow gives a
  quasi-steady velocity there whatever the time step (measured -0.27%);
* it is removed one diameter before the outlet (last x beyond 19.4 um:
  the last step before removal may be up to 0.6 um short of 20 um at this
  time step), and afterwards the TMP (tmp_plane) is back within 1e-3 of
  its particle-free value;
* the kinetic energy never grows faster than the inflow supplies it
  (hard_checks.check_energy)."""
import math
import os
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *  # noqa: E402,F403
sys.path.insert(0, os.path.join(sys.argv[1], "hard"))
from hard_checks import check_energy, check_finite  # noqa: E402

project = sys.argv[2]
fig08 = os.path.join(project, "parameters", "paper", "fig08-single-particle.prm")
dt = 10 * 1.88e-8

out = "dt10"
run(scene(fig08, {"Time stepping/Time step": dt, "Output/Field format": "none",
                  "Output/Energy diagnostics": "true"}, out))
check_finite(out)
ts = read_csv(out + "/time_series.csv")
ps = read_csv(out + "/particles.csv")
check_true("no wall contact", max(abs(p["f_contact_x"]) + abs(p["f_contact_y"]) for p in ps) == 0)
dy = max(abs(p["y"] - 3e-6) for p in ps)
check_true("on the centre line within 0.05 d", dy < 0.05e-6, f"(max |y - 3 um| = {dy:.3g} m)")

# The force-free velocity of the body-fitted disk in the middle of the pore.
ref = "body_fitted"
run(scene(fig08, {"Simulation control/Run mode": "body-fitted particle",
                  "Body-fitted particle/Positions": "10.5e-6, 3e-6",
                  "Body-fitted particle/Motion": "free",
                  "Body-fitted particle/Particle-free reference": "false",
                  "Particles/Initial particles": None, "Fluid solver/Convection": "implicit",
                  "Output/Field format": "none"}, ref))
v_ref = read_csv(ref + "/body_fitted.csv")[-1]["vx"]
middle = [p["vx"] for p in ps if 9.5e-6 < p["x"] < 11.5e-6]
check_true("steps with the particle in the middle of the pore", len(middle) >= 2,
           f"({len(middle)})")
worst = max(middle, key=lambda v: abs(v - v_ref)) if middle else float("nan")
check("velocity in the middle of the pore (the step farthest from the body-fitted "
      "force-free disk's)", worst, v_ref, rel=0.01)

after = [r for r in ts if r["n_particles"] == 0]
check_true("removed before the end", len(after) > 0)
check_true("removed one diameter before the outlet", 19.4e-6 < ps[-1]["x"] <= 20.05e-6,
           f"(last x = {ps[-1]['x']:.5g} m)")
t0 = ts[0]["tmp_plane"]
back = max(abs(r["tmp_plane"] / t0 - 1) for r in after) if after else math.nan
check_true("TMP back to its particle-free value after the passage", back < 1e-3,
           f"(max |tmp_plane / TMP0 - 1| = {back:.3g})")
check_energy(out, 1.0, 6e-6)
finish()
