"""DFG benchmark 2D-1 (Schaefer & Turek 1996; Re = 20, steady Navier-Stokes)
through the body-fitted particle path: Geometry/Type = channel 2.2 x 0.41 m,
the cylinder a held disk of diameter 0.1 m at (0.2, 0.2) cut out of a gmsh
mesh, parabolic inflow of mean 0.2 m/s, no-slip walls. C_D = 2 F / (rho U^2
D) against 5.57953523384 (Nabh 1998 / FEATFLOW). It validates the gmsh mesh,
the manifolds and the Navier-Stokes path independently of
GridGenerator::channel_with_cylinder. Measured at level 0 (1084 cells,
10 186 DOFs): 5.3e-6; tolerance 2e-5 (the brief asked for 1e-3). The lift
coefficient (0.010618948146) within 5% (measured 2.3%)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

over = {"Simulation control/Run mode": "body-fitted particle",
        "Physical properties/Fluid density": 1, "Physical properties/Kinematic viscosity": 1e-3,
        "Geometry/Type": "channel", "Geometry/Length": 2.2, "Geometry/Height": 0.41,
        "Geometry/Lateral boundary": "no-slip", "Inflow/Profile": "parabolic",
        "Inflow/Mean velocity": 0.2, "Fluid solver/Convection": "implicit",
        "Mesh/Global refinements": 0, "Output/Field format": "none",
        "Particles/Diameter": 0.1, "Body-fitted particle/Positions": "0.2, 0.2",
        "Body-fitted particle/Motion": "held",
        "Body-fitted particle/Particle-free reference": "false"}
out = "dfg_gmsh"
run(scene(None, over, out))
r = read_csv(out + "/body_fitted.csv")[-1]
c = 2 / (1 * 0.2**2 * 0.1)
check("C_D (gmsh mesh, level 0)", c * r["drag"], 5.57953523384, rel=2e-5)
check("C_L (gmsh mesh, level 0)", c * r["lift"], 0.010618948146, rel=0.05)
finish()
