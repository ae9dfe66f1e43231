"""The single-particle scene (parameters/paper/fig08-single-particle.prm) at
Delta t / 8 = 2.35e-9 s (3 404 steps) with the indicator given as the
argument: the particle travels on the centre line of a symmetric mesh, so
the lateral hydrodynamic force must stay at round-off level. Checked: the
largest |F_y| in the wake of the pore exit (x = 16.5 ... 19.5 um) below
1e-5 N/m (0.4% of the drag there).

Measured: cut cell 6.1e-7 N/m (passes); smoothed 5.6e-4 N/m, growing
tenfold per halving of the time step (a cell-crossing oscillation that the
force reaction's 1/dt amplifies; doc/paper-reproduction.md) - registered as
an expected failure (WILL_FAIL) until that is fixed."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

indicator = sys.argv[3]
out = "small_dt_" + indicator.replace(" ", "_")
run(scene(sys.argv[2] + "/parameters/paper/fig08-single-particle.prm",
          {"Time stepping/Time step": 2.35e-9, "Output/Time series interval": 4,
           "Output/Field format": "none", "Particles/Coupling/Indicator": indicator}, out))
ps = read_csv(out + "/particles.csv")
check_true("finite", all(math.isfinite(v) for p in ps for v in p.values()))
wake = [abs(p["fh_y"]) for p in ps if 16.5e-6 <= p["x"] <= 19.5e-6]
check_true("the particle reaches the wake region", len(wake) > 0)
check_true(f"{indicator}: lateral force in the wake at round-off level",
           max(wake) < 1e-5, f"(max |F_y| = {max(wake):.3g} N/m)")
finish()
