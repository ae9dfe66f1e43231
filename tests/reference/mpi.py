"""The body-fitted particle on 1 and 2 MPI ranks (gmsh runs on rank 0, every
rank reads its mesh): the same results to 1e-8 relative (free disk in the
pore scene, level 0)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

over = {"Mesh/Global refinements": 0, "Body-fitted particle/Positions": "7.5e-6, 2.8e-6"}
res = {}
for ranks in (1, 2):
    out = f"mpi_{ranks}"
    run(scene(sys.argv[2] + "/parameters/body-fitted-particle.prm", over, out), ranks=ranks)
    res[ranks] = read_csv(out + "/body_fitted.csv")
for r1, r2 in zip(res[1], res[2]):
    what = "particle" if r1["x"] == r1["x"] else "particle-free"
    for k in ("vx", "vy", "dp_total", "tmp_plane", "tmp_corner", "flux"):
        if r1[k] == r1[k]:  # not NaN
            # vy is small (the disk is off-centre by 0.2 um): compare it on
            # the scale of vx.
            scale = abs(r1["vx"]) if k == "vy" else abs(r1[k])
            check(f"{what}: {k}", r2[k], r1[k], abs_tol=1e-8 * scale)
finish()
