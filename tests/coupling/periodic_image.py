"""A held particle on a periodic side: with Geometry/Lateral boundary =
periodic, the part of a particle beyond y = H is forced, and integrated,
through its image at y - H (and likewise below y = 0).

The Fig. 5 box (15 d x 15 d, periodic sides, a uniform 64 x 64 mesh, 20
steps from rest) is invariant under a shift by H/2 = 32 cells: a particle
centred on the periodic side y = 0 must feel the same force as one at mid
height, to round-off. Without the images it would be half a particle."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/parameters/paper/fig05-drag.prm"
common = {"Geometry/Lateral boundary": "periodic", "Mesh/Particle refinements": 0,
          "Mesh/Global refinements": 2, "Fluid solver/Convection": "explicit",
          "Time stepping/End time": 2e-6, "Time stepping/Initial condition": "rest",
          "Output/Time series interval": 1}
res = {}
for name, y in [("middle", 7.5e-6), ("side", 0.0), ("side_top", 15e-6)]:
    run(scene(base, {**common, "Particles/Initial particles": f"7.5e-6, {y}"}, name))
    res[name] = read_csv(name + "/particles.csv")[-1]
check_true("the force is a drag", res["middle"]["fh_x"] > 0, f"({res['middle']['fh_x']:.4g} N/m)")
for name in ["side", "side_top"]:
    check(f"drag, particle centred on the periodic side ({name})", res[name]["fh_x"],
          res["middle"]["fh_x"], rel=1e-6)
    check(f"lift ({name})", res[name]["fh_y"], res["middle"]["fh_y"],
          abs_tol=1e-6 * abs(res["middle"]["fh_x"]))
finish()
