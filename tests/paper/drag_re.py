"""Reduced version of the paper's Fig. 5 scene (parameters/paper/fig05-drag.prm,
a particle held in a 15 d x 15 d domain, uniform inflow, slip sides) at
Re = 1 and 20, on a shorter run (12 us), validated against the same steady
problem solved on a body-fitted mesh (run mode `body-fitted particle', gmsh,
32 surface cells per diameter; measured C_D 14.29925 / 2.246925 there, and
14.29932 / 2.246913 with every cell halved):
* the immersed C_D within 0.5 % of the body-fitted one (measured: 2.6e-4 at
  Re = 1, 1.4e-3 at Re = 20; d/h = 8.5 at the particle);
* against the unbounded references (Lamb/Oseen 12.554 at Re = 1, Dennis &
  Chang 2.045 at Re = 20) the confined values are higher by the 15 d domain's
  confinement, which the body-fitted solution measures (+13.9 % and +9.9 %;
  printed, not checked: it is the first check divided by a constant);
* against the stored reference output tests/paper/reference/drag_re.ref
  (1e-6)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

values = {}
for re, unbounded in [(1, 12.5538), (20, 2.045)]:
    nu = {"Physical properties/Kinematic viscosity": 1e-6 / re}
    out = f"Re{re}"
    run(scene(sys.argv[2] + "/parameters/paper/fig05-drag.prm",
              dict(nu, **{"Time stepping/End time": 1.2e-5}), out))
    cd = 2 * read_csv(out + "/particles.csv")[-1]["fh_x"] / (1000 * 1.0**2 * 1e-6)
    bf = f"bf_Re{re}"
    run(scene(sys.argv[2] + "/parameters/paper/fig05-drag.prm", dict(nu, **{
        "Simulation control/Run mode": "body-fitted particle",
        "Body-fitted particle/Positions": "7.5e-6, 7.5e-6",
        "Body-fitted particle/Motion": "held",
        "Body-fitted particle/Surface cells per diameter": 32,
        "Mesh/Particle refinements": 0, "Particles/Initial particles": ""}), bf))
    cd_bf = 2 * read_csv(bf + "/body_fitted.csv")[-1]["drag"] / (1000 * 1.0**2 * 1e-6)
    check(f"Re = {re}: C_D against the body-fitted solution", cd, cd_bf, rel=5e-3)
    print(f"     Re = {re}: confinement C_D / C_D(unbounded) = {cd_bf / unbounded:.4f}")
    values[f"cd_re{re}"] = cd
check_reference(sys.argv[2] + "/tests/paper/reference/drag_re.ref", values, rel=1e-6)
finish()
