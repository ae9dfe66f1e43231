"""A free disk in plane Poiseuille flow (channel 20 um x 4 um, U = 1 m/s,
Re = 1 based on d = 1 um), started at y = 1 um with the local fluid
velocity. The scene: tests/coupling/free_particle.prm (H, U and the start
velocity u_c below are its values); each run sets the density.

Validation (independent reference: the same problem on a mesh fitted to the
disk, tests/coupling/free_particle-body-fitted.prm, itself converged to
< 1e-5 in V_x and omega under refinement):
* the force- and torque-free neutrally buoyant disk in Stokes flow (steady
  run, the immersed scene with convection off): V_x within 5e-4 (measured
  1.0e-4) and the spin within 5e-3 (measured 1.4e-3) of the body-fitted
  values. The naive estimates u(y) and -du/dy / 2 are 7.5% and 8.0% above
  them (the wall 0.5 um from the disk's surface and the curvature of the
  profile across it); they are printed, not checked.
* the unsteady run at Re = 1 (ratio 1) after 2 us against the same Stokes
  reference: V_x within 1% (measured 0.19%), spin within 1.5% (measured
  0.30%). The bound is 5x the measured difference, which is physical, not
  an error: the reference is Stokes (particle Reynolds number
  du/dy d^2 / nu = 0.75 here) and the run starts from the fluid velocity.
Stability, for density ratios 0.5, 1.0, 1.05, 2 and 10:
* finite values, velocity bounded by 1.5 x the largest fluid velocity, the
  disk moving downstream with the flow;
* divergence-free velocity: the weak divergence (the residual of the
  discrete continuity equation, weak_divergence_max of the energy
  postprocessor, away from the body's cells) below 1e-7 1/s at every step,
  1e-13 of the scale U/d = 1e6 1/s (measured 2.9e-9 1/s: the direct solve's
  rounding; the bound is 35x it so that another BLAS's rounding passes, and
  any scheme that lost mass - an iterative tolerance, a wrong constraint -
  fails by orders of magnitude);
* the volume flux through the outlet equal to the inflow U H within 1e-5
  (measured 5.7e-7; the boundary interpolation of the parabolic profile)."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

H, U = 4e-6, 1.0
u_c = 6 * U * 1e-6 * (H - 1e-6) / H**2
shear = 6 * U * (H - 2e-6) / H**2
base = sys.argv[1] + "/coupling/free_particle.prm"

run(scene(sys.argv[1] + "/coupling/free_particle-body-fitted.prm", {}, "body_fitted"))
ref = read_csv("body_fitted/body_fitted.csv")[1]
run(scene(base, {"Simulation control/Run mode": "steady", "Fluid solver/Convection": "off"},
          "stokes"))
stokes = read_csv("stokes/particles.csv")[-1]
check("Stokes: V_x against the body-fitted reference", stokes["vx"], ref["vx"], rel=5e-4)
check("Stokes: spin against the body-fitted reference", stokes["omega"], ref["omega"], rel=5e-3)
print(f"     body-fitted: V_x / u(y) = {ref['vx'] / u_c:.5f}, "
      f"spin / (-shear/2) = {ref['omega'] / (-shear / 2):.5f}")

for ratio in [0.5, 1.0, 1.05, 2.0, 10.0]:
    out = f"free_{ratio}"
    run(scene(base, {"Particles/Density": 1000 * ratio,
                     "Output/Energy diagnostics": "true",
                     "Output/Time series interval": 1}, out))
    rows = read_csv(out + "/particles.csv")
    series = read_csv(out + "/time_series.csv")
    last = rows[-1]
    finite = all(math.isfinite(v) for r in rows + series for v in r.values())
    check_true(f"ratio {ratio}: finite", finite)
    vmax = max(math.hypot(r["vx"], r["vy"]) for r in rows)
    check_true(f"ratio {ratio}: velocity bounded", vmax < 1.5 * U * 1.5, f"(max |V| = {vmax:.4g} m/s)")
    check_true(f"ratio {ratio}: moves downstream", last["x"] > 5e-6, f"(x = {last['x']:.4g} m)")
    weak = max(r["weak_divergence_max"] for r in series)
    check_true(f"ratio {ratio}: weak divergence < 1e-7 1/s at every step", weak < 1e-7,
               f"(max {weak:.3g} 1/s over {len(series)} rows)")
    flux = max(abs(r["flux"] / (U * H) - 1) for r in series)
    check_true(f"ratio {ratio}: outlet flux = U H within 1e-5", flux < 1e-5, f"({flux:.3g})")
    if ratio == 1.0:
        check("neutrally buoyant, Re = 1, 2 us: V_x against the Stokes reference",
              last["vx"], ref["vx"], rel=0.01)
        check("neutrally buoyant, Re = 1, 2 us: spin against the Stokes reference",
              last["omega"], ref["omega"], rel=0.015)
finish()
