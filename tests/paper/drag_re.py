"""Reduced version of the paper's Fig. 5 scene (parameters/paper/fig05-drag.prm,
a particle held in a 15 d x 15 d domain, uniform inflow, slip sides) at
Re = 1 and 20, on a shorter run (12 us): the drag coefficient against the
full run's values (doc/paper-reproduction.md, cut-cell indicator: 12.9402
at Re = 1, 2.2242 at Re = 20) within 2% (measured: 0.03% and 1.1%: the short
run is not quite steady at Re = 20), and against the unbounded references
(Lamb/Oseen 12.554 at Re = 1, Dennis & Chang 2.045 at Re = 20) within the
confinement and indicator effects measured there (+3% and +10%; tolerance
8% and 16%);
and against the stored reference output tests/paper/reference/drag_re.ref
(1e-6)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

values = {}
for re, full, ref, tol in [(1, 12.9402, 12.5538, 0.08), (20, 2.2242, 2.045, 0.16)]:
    out = f"Re{re}"
    run(scene(sys.argv[2] + "/parameters/paper/fig05-drag.prm",
              {"Physical properties/Kinematic viscosity": 1e-6 / re,
               "Time stepping/End time": 1.2e-5}, out))
    p = read_csv(out + "/particles.csv")[-1]
    cd = 2 * p["fh_x"] / (1000 * 1.0**2 * 1e-6)
    check(f"Re = {re}: C_D against the full run", cd, full, rel=0.02)
    check(f"Re = {re}: C_D against the unbounded reference", cd, ref, rel=tol)
    values[f"cd_re{re}"] = cd
check_reference(sys.argv[2] + "/tests/paper/reference/drag_re.ref", values, rel=1e-6)
finish()
