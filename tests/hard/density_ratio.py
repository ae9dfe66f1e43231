"""Hard case: particle-to-fluid density ratios 0.5 and 10 in the pore scene
(fig08-single-particle.prm: D = 2 um, d = 1 um, Re = 1, d/h = 4, the
paper's time step, all DEM forces). A free particle starts at x = 4 um on
the centre line at 1.5 m/s, slower than the fluid there (it accelerates
into the pore), and is followed to x = 12 um. A light particle (0.5) is
the case where partitioned fluid-structure schemes meet the added-mass
instability; a heavy one (10) lags the flow and relaxes over many steps.
The cut-cell coupling solves the particle's momentum balance inside the
flow solve (doc/coupling.md), so neither should matter.

Checked, for each ratio:
* exit 0, every value finite, no wall contact;
* on the centre line within 1e-2 d;
* in the middle of the pore (10.5 < x < 11.5 um, where the fully developed
  slit flow makes the motion quasi-steady and the velocity independent of
  the density) the velocity is within 1% of the force-free velocity of the
  body-fitted disk at x = 10.5 um (3.998 m/s; measured -0.45% and -0.43%
  at worst for 0.5 and 10: the d/h = 4 mesh, doc/coupling.md);
* inertia shows: where the flow accelerates into the pore (x = 5 um) the
  light particle is more than 10% faster than the heavy one (measured
  3.181 against 2.588 m/s);
* the kinetic energy (fluid + particle) never grows faster than the inflow
  supplies it (hard_checks.check_energy)."""
import os
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *  # noqa: E402,F403
sys.path.insert(0, os.path.join(sys.argv[1], "hard"))
from hard_checks import check_energy, check_finite  # noqa: E402

project = sys.argv[2]
fig08 = os.path.join(project, "parameters", "paper", "fig08-single-particle.prm")

ref = "body_fitted"
run(scene(fig08, {"Simulation control/Run mode": "body-fitted particle",
                  "Body-fitted particle/Positions": "10.5e-6, 3e-6",
                  "Body-fitted particle/Motion": "free",
                  "Body-fitted particle/Particle-free reference": "false",
                  "Particles/Initial particles": None, "Fluid solver/Convection": "implicit",
                  "Output/Field format": "none"}, ref))
v_ref = read_csv(ref + "/body_fitted.csv")[-1]["vx"]

runs = {}
for rho in (500, 10000):
    out = f"density_{rho}"
    run(scene(fig08, {"Particles/Initial particles": "4e-6, 3e-6, 1.5, 0",
                      "Particles/Density": rho, "Time stepping/End time": 2.4e-6,
                      "Output/Field format": "none", "Output/Energy diagnostics": "true"}, out))
    what = f"rho_p/rho_f = {rho / 1000:g}"
    check_finite(out)
    ps = read_csv(out + "/particles.csv")
    runs[rho] = ps
    check_true(f"{what}: no wall contact",
               max(abs(p["f_contact_x"]) + abs(p["f_contact_y"]) for p in ps) == 0)
    dy = max(abs(p["y"] - 3e-6) for p in ps)
    check_true(f"{what}: on the centre line within 1e-2 d", dy < 1e-8, f"({dy:.3g} m)")
    check_true(f"{what}: reaches x = 11.5 um", ps[-1]["x"] > 11.5e-6, f"(x = {ps[-1]['x']:.4g})")
    middle = [p["vx"] for p in ps if 10.5e-6 < p["x"] < 11.5e-6]
    check_true(f"{what}: steps in the middle of the pore", len(middle) >= 2, f"({len(middle)})")
    worst = max(middle, key=lambda v: abs(v - v_ref)) if middle else float("nan")
    check(f"{what}: velocity in the middle of the pore (the step farthest from the "
          "body-fitted free disk's)", worst, v_ref, rel=0.01)
    check_energy(out, 1.0, 6e-6)



def velocity_at(ps, x):
    """The particle's velocity where its path crosses x (linear in x)."""
    for a, b in zip(ps, ps[1:]):
        if a["x"] <= x < b["x"]:
            return a["vx"] + (x - a["x"]) / (b["x"] - a["x"]) * (b["vx"] - a["vx"])
    return float("nan")


light, heavy = velocity_at(runs[500], 5e-6), velocity_at(runs[10000], 5e-6)
check_true("inertia shows: at x = 5 um (accelerating into the pore) the light particle is "
           "more than 10% faster than the heavy one", light > 1.1 * heavy,
           f"({light:.4g} against {heavy:.4g} m/s)")
finish()
