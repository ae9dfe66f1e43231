"""Reduced version of the paper's single-particle scene (Fig. 8;
parameters/paper/fig08-single-particle.prm on the coarse mesh, level 0):
the qualitative signature of the TMP (tmp_plane) during the passage.
* before the particle approaches (x < 3.5 um) the TMP stays within 1e-3 of
  its particle-free value;
* it peaks while the particle crosses the pore inlet (3.5 < x < 9 um), at
  least 0.5% above that value;
* it peaks again while the particle crosses the outlet (12 < x < 19 um);
* while the particle is in the middle of the pore (x = 9.5 ... 11.5 um) it
  is raised but below both peaks;
* after the particle has left (x > 20 um) it is back within 1e-3;
* the particle passes the pore (x > 20 um at the end) without touching a
  wall (contact force zero throughout);
* the flow rate through the pore stays within 3% of its particle-free value
  (measured: 2.35% on this coarse mesh, -1.0% .. +1.6% on the default mesh,
  while the particle crosses the inlet plane; doc/coupling.md)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

out = "single"
run(scene(sys.argv[2] + "/parameters/paper/fig08-single-particle.prm",
          {"Mesh/Global refinements": 0, "Output/Field format": "none"}, out))
ts = read_csv(out + "/time_series.csv")
ps = read_csv(out + "/particles.csv")
t0 = ts[0]["tmp_plane"]
rel = [(p["x"], r["tmp_plane"] / t0 - 1) for r, p in zip(ts, ps)]
before = max(abs(v) for x, v in rel if x < 3.5e-6)
inlet = max(v for x, v in rel if 3.5e-6 < x < 9e-6)
outlet = max(v for x, v in rel if 12e-6 < x < 19e-6)
middle = [v for x, v in rel if 9.5e-6 < x < 11.5e-6]
after = [abs(v) for x, v in rel if x > 20e-6]
check_true("flat before the approach", before < 1e-3, f"(max |dTMP|/TMP0 = {before:.2e})")
check_true("peak at the pore inlet", inlet > 5e-3, f"(+{inlet:.4f})")
check_true("peak at the pore outlet", outlet > 0, f"(+{outlet:.4f})")
check_true("raised inside, below both peaks",
           len(middle) > 0 and min(middle) > 0 and max(middle) < min(inlet, outlet),
           f"(inside: {min(middle):.4f} .. {max(middle):.4f})")
check_true("back to the particle-free value after the passage",
           len(after) > 0 and max(after) < 1e-3, f"(max {max(after) if after else float('nan'):.2e})")
f0 = ts[0]["flux"]
dev = max(abs(r["flux"] / f0 - 1) for r in ts)
check_true("flow rate through the pore conserved within 3%", dev < 0.03, f"({dev:.3g})")
check_true("no wall contact", max(abs(p["f_contact_x"]) + abs(p["f_contact_y"]) for p in ps) == 0)
finish()
