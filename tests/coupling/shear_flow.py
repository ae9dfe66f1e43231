"""A free, neutrally buoyant disk in simple shear flow (plane Couette:
Inflow/Profile = shear, walls at -U and +U, channel 20 um x 10 um, U = 1 m/s,
shear rate 2U/H = 2e5 1/s, d/H = 0.1, particle Reynolds number
shear d^2 / nu = 0.2), started at rest with the fluid.

Checked: the velocity field without a particle is the exact linear profile
(Taylor-Hood represents it exactly); a disk on the centre line rotates at
half the shear rate, omega = -shear/2 (within 3%), and stays where the flow
is at rest (|V| < 1% of U); a disk at y = 6.5 um translates with the local
fluid velocity u = 0.3 m/s (within 3%) and rotates at -shear/2 (3%)."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

H, U = 10e-6, 1.0
shear = 2 * U / H
base = {"Simulation control/Run mode": "unsteady",
        "Geometry/Type": "channel", "Geometry/Length": 20e-6, "Geometry/Height": H,
        "Geometry/Lateral boundary": "no-slip",
        "Mesh/Coarse cell size": 0.5e-6, "Mesh/Global refinements": 0,
        "Mesh/Particle refinements": 2, "Mesh/Particle refinement margin": 1.5e-6,
        "Inflow/Profile": "shear", "Inflow/Mean velocity": U,
        "Fluid solver/Convection": "explicit",
        "Time stepping/Time step": 1e-8, "Time stepping/End time": 2e-6,
        "Output/Field format": "none", "Output/Time series interval": 50,
        "Particles/Density": 1000, "Particles/DEM/Forces": ""}

run(scene(None, {**base, "Particles/Initial particles": "", "Time stepping/End time": 1e-7,
                 "Output/Energy diagnostics": "true"}, "couette"))
flow = read_csv("couette/time_series.csv")[-1]
L, rho, nu = 20e-6, 1000, 1e-6
check("particle-free: flux through the outlet (exactly 0)", flow["flux"], 0.0, abs_tol=1e-12 * U * H)
check("particle-free: kinetic energy = rho L H U^2 / 6", flow["kinetic_energy"],
      rho * L * H * U**2 / 6, rel=1e-9)
check("particle-free: dissipation = rho nu shear^2 L H", flow["dissipation"],
      rho * nu * shear**2 * L * H, rel=1e-9)

for name, y in [("centre", H / 2), ("off_centre", 6.5e-6)]:
    u_local = U * (2 * y / H - 1)
    run(scene(None, {**base, "Particles/Initial particles": f"8e-6, {y}, {u_local}, 0"}, name))
    last = read_csv(name + "/particles.csv")[-1]
    check_true(f"{name}: finite", all(math.isfinite(v) for v in last.values()))
    check(f"{name}: spin / (-shear/2)", last["omega"] / (-shear / 2), 1.0, rel=0.03)
    if name == "centre":
        check_true("centre: stays at rest", math.hypot(last["vx"], last["vy"]) < 0.01 * U,
                   f"(|V| = {math.hypot(last['vx'], last['vy']):.3g} m/s)")
    else:
        u_now = U * (2 * last["y"] / H - 1)
        check(f"{name}: vx / u(y)", last["vx"] / u_now, 1.0, rel=0.03)
finish()
