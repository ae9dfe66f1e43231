"""Body-fitted particle, symmetry and the free mode: a force- and torque-free
disk (k = a/l = 0.3) on the centre line of the channel's plane Poiseuille
flow (parabolic inflow, no-slip walls, Stokes) and in the pore scene
(parameters/body-fitted-particle.prm, level 0, free disk at the pore centre).
Checks: net force and torque vanish (the linear combination of the base and
unit problems is exact), lateral velocity and spin vanish by symmetry up to
the asymmetry of the unstructured mesh (relative 1e-5), the resistance
matrix is symmetric to round-off, and the disk moves downstream slower than
the centre-line fluid. The lag V/u_c is printed (no independent reference in
benchmarks.md, so not asserted)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

src = sys.argv[1] + "/reference/translating_cylinder.prm"
out = "poiseuille_free"
run(scene(src, {"Particles/Diameter": 0.6, "Inflow/Profile": "parabolic",
                "Inflow/Mean velocity": 1, "Body-fitted particle/Motion": "free",
                "Body-fitted particle/Particle-free reference": "true"}, out))
ref, r = read_csv(out + "/body_fitted.csv")
u_c = 1.5  # centre-line velocity of the parabolic profile with mean 1
print(f"free disk k = 0.3 on the centre line of plane Poiseuille flow: V / u_c = "
      f"{r['vx'] / u_c:.8f}, spin a/u_c = {r['omega'] * 0.3 / u_c:.2e}")
check_true("Poiseuille: 0 < V < u_c", 0 < r["vx"] < u_c, f"(V = {r['vx']:.8g})")
check_true("Poiseuille: lateral velocity ~ 0", abs(r["vy"]) < 1e-5 * r["vx"],
           f"(vy / vx = {r['vy'] / r['vx']:.2e})")
check_true("Poiseuille: spin ~ 0", abs(r["omega"] * 0.3) < 1e-5 * r["vx"],
           f"(omega a / vx = {r['omega'] * 0.3 / r['vx']:.2e})")
check_true("Poiseuille: force-free", r["force_residual"] < 1e-9, f"({r['force_residual']:.2e} N/m)")
check_true("Poiseuille: resistance matrix symmetric", r["r_asymmetry"] < 1e-10,
           f"({r['r_asymmetry']:.2e})")
check_true("Poiseuille: the free disk raises the pressure drop", r["dp_total_rise"] > 0,
           f"({r['dp_total_rise']:.6g} Pa over {ref['dp_total']:.6g} Pa)")

out = "pore_free"
run(scene(sys.argv[2] + "/parameters/body-fitted-particle.prm",
          {"Mesh/Global refinements": 0, "Body-fitted particle/Positions": "10.5e-6, 3e-6"}, out))
ref, r = read_csv(out + "/body_fitted.csv")
check_true("pore: lateral velocity ~ 0", abs(r["vy"]) < 1e-5 * r["vx"],
           f"(vy / vx = {r['vy'] / r['vx']:.2e})")
check_true("pore: spin ~ 0", abs(r["omega"] * 0.5e-6) < 1e-5 * r["vx"],
           f"(omega a / vx = {r['omega'] * 0.5e-6 / r['vx']:.2e})")
check_true("pore: force-free", r["force_residual"] < 1e-12 * 0.4,
           f"({r['force_residual']:.2e} N/m; the held disk feels 0.4 N/m)")
check_true("pore: resistance matrix symmetric", r["r_asymmetry"] < 1e-10,
           f"({r['r_asymmetry']:.2e})")
finish()
