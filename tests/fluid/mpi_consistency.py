"""The same pore scene on 1 and 2 MPI ranks gives the same time series (to
1e-8 relative: only the order of floating-point sums differs)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/parameters/pore-flow.prm"
over = {"Mesh/Global refinements": 0, "Time stepping/End time": 1.88e-7,
        "Output/Field format": "none"}
results = {}
for ranks in [1, 2]:
    out = f"mpi_{ranks}"
    run(scene(base, over, out), ranks=ranks)
    results[ranks] = read_csv(out + "/time_series.csv")
check_true("same number of rows", len(results[1]) == len(results[2]))
for r1, r2 in zip(results[1], results[2]):
    for k in r1:
        if k != "time":
            check(f"t = {r1['time']:.3g} s: {k}", r2[k], r1[k], rel=1e-8)
finish()
