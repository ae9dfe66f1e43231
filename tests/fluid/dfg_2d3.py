"""DFG benchmark 2D-3 (unsteady, from rest, U_max(t) = 1.5 sin(pi t / 8)),
parameters/dfg-2d-3.prm (mesh level 2, BDF2, dt = 0.005): maxima of the
drag and lift coefficients and dp(8) against John 2004 (IJNMF 44:777):
C_D,max = 2.950921575 at t = 3.93625, C_L,max = 0.47795 at t = 5.693125,
dp(8) = -0.1116. Measured on this mesh: C_D,max 1.5e-4 high, C_L,max 4.5%
high (the lift needs a finer mesh and step), dp(8) 1.6% low; tolerances are
about twice that."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

run(scene(sys.argv[2] + "/parameters/dfg-2d-3.prm", {"Output/Field format": "none"}, "dfg_2d3"))
rows = read_csv("dfg_2d3/time_series.csv")
cd = max(rows, key=lambda r: r["drag_coefficient"])
cl = max(rows, key=lambda r: r["lift_coefficient"])
check("C_D,max", cd["drag_coefficient"], 2.950921575, rel=4e-4)
check("t(C_D,max)", cd["time"], 3.93625, abs_tol=0.02)
check("C_L,max", cl["lift_coefficient"], 0.47795, rel=0.09)
check("t(C_L,max)", cl["time"], 5.693125, abs_tol=0.1)
check("dp(8)", rows[-1]["dp_probe"], -0.1116, rel=0.03)
finish()
