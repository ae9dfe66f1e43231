"""Every convection treatment and both linear solvers solve the same
discrete problem: a time-stepping run started from the steady flow with
steady boundary data must stay at the steady state (to 1e-7 relative), and
the iterative solver must reproduce the direct solver's steady DFG drag."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/parameters/default.prm"
run(scene(base, {"Mesh/Global refinements": 0, "Simulation control/Run mode": "steady",
                 "Fluid solver/Convection": "implicit",
                 "Output/Field format": "none"}, "steady"))
ref = read_csv("steady/time_series.csv")[-1]
for conv in ["implicit", "semi-implicit", "explicit", "off"]:
    for solver in ["direct", "iterative"]:
        out = f"unsteady_{conv}_{solver}"
        run(scene(base, {"Mesh/Global refinements": 0, "Fluid solver/Convection": conv,
                         "Fluid solver/Linear solver": solver,
                         "Time stepping/End time": 9.4e-8, "Output/Field format": "none"}, out))
        row = read_csv(out + "/time_series.csv")[-1]
        # Stokes has a different steady state; compare it with the first row.
        r0 = ref if conv != "off" else read_csv(out + "/time_series.csv")[1]
        for q in ["tmp_corner", "tmp_plane", "dp_total", "flux"]:
            check(f"{conv}, {solver}: {q}", row[q], r0[q], rel=1e-7)

dfg = sys.argv[2] + "/parameters/dfg-2d-1.prm"
cd = {}
for solver in ["direct", "iterative"]:
    run(scene(dfg, {"Mesh/Global refinements": 1, "Fluid solver/Linear solver": solver,
                    "Output/Field format": "none"}, "dfg_" + solver))
    cd[solver] = read_csv(f"dfg_{solver}/time_series.csv")[-1]["drag_coefficient"]
check("DFG 2D-1 drag: iterative = direct", cd["iterative"], cd["direct"], rel=1e-8)
finish()
