"""A particle approaching the pore (parameters/single-particle.prm, coarse
mesh, 30 steps) gives the same trajectory, forces and TMP with 1 and 2 MPI
ranks (to 1e-7 relative): the particles are replicated on every rank and
only the order of the sums over cells differs."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/parameters/single-particle.prm"
over = {"Mesh/Global refinements": 0, "Time stepping/End time": 5.64e-7,
        "Output/Field format": "none", "Particles/Initial particles": "4e-6, 3.2e-6, 1.0, 0"}
res = {}
for ranks in [1, 2]:
    out = f"mpi_particle_{ranks}"
    run(scene(base, over, out), ranks=ranks)
    res[ranks] = (read_csv(out + "/particles.csv")[-1], read_csv(out + "/time_series.csv")[-1])
for k in ["x", "y", "vx", "vy", "omega", "fh_x", "fh_y"]:
    check(f"particle {k}", res[2][0][k], res[1][0][k], rel=1e-7)
for k in ["tmp_corner", "tmp_plane", "dp_total"]:
    check(k, res[2][1][k], res[1][1][k], rel=1e-7)
finish()
