"""DFG benchmark 2D-1 (Schaefer & Turek 1996), steady, Re = 20: drag and lift
coefficients and the pressure difference against the high-precision
reference values (Nabh 1998 / FEATFLOW): C_D = 5.57953523384,
C_L = 0.010618948146, dp = 0.11752016697. Argument 2: `quick' (mesh level 2,
about 16k DOFs) or `long' (levels 3 and 4)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

CD, CL, DP = 5.57953523384, 0.010618948146, 0.11752016697
src = sys.argv[2] + "/parameters/dfg-2d-1.prm"
# Tolerances: about three times the error measured at each level (see
# doc/validation.md), so that a regression of the discretisation fails.
levels = {"quick": [(2, 4e-5, 4e-3, 3e-2)],
          "long": [(3, 4e-6, 5e-4, 6e-3), (4, 1e-6, 2e-4, 2e-3)]}[sys.argv[3]]
for level, tol_cd, tol_cl, tol_dp in levels:
    out = f"dfg_level{level}"
    run(scene(src, {"Mesh/Global refinements": level}, out))
    row = read_csv(out + "/time_series.csv")[-1]
    check(f"level {level}: drag coefficient", row["drag_coefficient"], CD, rel=tol_cd)
    check(f"level {level}: lift coefficient", row["lift_coefficient"], CL, rel=tol_cl)
    check(f"level {level}: pressure difference", row["dp_probe"], DP, rel=tol_dp)
finish()
