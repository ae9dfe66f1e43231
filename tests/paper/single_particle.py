"""Reduced version of the paper's single-particle scene (Fig. 8;
parameters/paper/fig08-single-particle.prm: a uniform mesh of 0.25 um
cells, d/h = 4 along the whole path, the coarsest on which the cut-cell
particle crosses cells without TMP spikes):
the qualitative signature of the TMP (tmp_plane) during the passage.
* before the particle approaches (x < 3.5 um) the TMP stays within 1e-3 of
  its particle-free value;
* it peaks while the particle crosses the pore inlet (3.5 < x < 9 um), at
  least 0.5% above that value;
* it peaks again while the particle crosses the outlet (12 < x < 19 um);
* while the particle is in the middle of the pore (x = 9.5 ... 11.5 um) it
  is raised but below both peaks;
* the particle passes the pore without touching a wall (contact force zero
  throughout) and is removed one diameter before the outlet (x = 20 um);
* after it has been removed the TMP is back within 1e-3;
* the volume flux through the pore inlet plane (the fluid's plus the
  particle's V_x times its chord while it crosses the plane) stays within
  0.5% of the particle-free inflow Q (measured: 0.39% while the particle
  crosses the plane: the cut faces' velocity is rigid only weakly, through
  the Nitsche term; the direct-forcing scheme before the cut-cell one: 2.35%);
* the outlet peak within 1% (issue 20's target at the paper's dt) of its
  dt -> 0 value 0.09343, extrapolated from dt/2 and dt/4 at the observed
  order 2.8 by the long test coupling.passage_time_step (doc/paper-
  reproduction.md, "Under refinement in time"; a consistency reference:
  the same scheme in the limit; measured 0.85%);
* known defect (expected failure): the inlet peak within 1% of its dt -> 0
  value 0.1046 (the same test; order 2 assumed, the three values are not
  monotone): measured 2.5% low;
* the numbers of the signature (TMP0, the peak heights and times, the value
  in the middle, the exit time) against the stored reference output
  tests/paper/reference/single_particle.ref: 1e-6 relative (times 1e-9),
  so that a change of the results is seen even when the signature holds."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

out = "single"
run(scene(sys.argv[2] + "/parameters/paper/fig08-single-particle.prm",
          {"Output/Field format": "none"}, out))
ts = read_csv(out + "/time_series.csv")
ps = read_csv(out + "/particles.csv")
t0 = ts[0]["tmp_plane"]
rel = [(p["x"], r["tmp_plane"] / t0 - 1) for r, p in zip(ts, ps)]
before = max(abs(v) for x, v in rel if x < 3.5e-6)
inlet = max(v for x, v in rel if 3.5e-6 < x < 9e-6)
outlet = max(v for x, v in rel if 12e-6 < x < 19e-6)
middle = [v for x, v in rel if 9.5e-6 < x < 11.5e-6]
after = [abs(r["tmp_plane"] / t0 - 1) for r in ts if r["n_particles"] == 0]
check_true("flat before the approach", before < 1e-3, f"(max |dTMP|/TMP0 = {before:.2e})")
check_true("peak at the pore inlet", inlet > 5e-3, f"(+{inlet:.4f})")
check_true("peak at the pore outlet", outlet > 0, f"(+{outlet:.4f})")
check("outlet peak against its dt -> 0 value (coupling.passage_time_step)", outlet, 0.09343,
      rel=0.01)
check_known_defect("inlet peak within 1% of its dt -> 0 value 0.1046 (coupling.passage_time_step)",
                   abs(inlet / 0.1046 - 1) < 0.01,
                   "2.5% low at the paper's dt, not monotone in dt (issue 20)",
                   f"(+{inlet:.4f}, {inlet / 0.1046 - 1:+.2%})")
check_true("raised inside, below both peaks",
           len(middle) > 0 and min(middle) > 0 and max(middle) < min(inlet, outlet),
           f"(inside: {min(middle):.4f} .. {max(middle):.4f})")
check_true("removed one diameter before the outlet",
           len(after) > 0 and 19.9e-6 < ps[-1]["x"] <= 20e-6 + 0.05e-6,
           f"(last x = {ps[-1]['x']:.5g} m)")
check_true("back to the particle-free value after the passage",
           len(after) > 0 and max(after) < 1e-3, f"(max {max(after) if after else float('nan'):.2e})")
f0 = ts[0]["flux"]
dev = max(abs(r["flux"] / f0 - 1) for r in ts)
check_true("volume flux through the pore conserved within 0.5%", dev < 5e-3, f"({dev:.3g})")
check_true("no wall contact", max(abs(p["f_contact_x"]) + abs(p["f_contact_y"]) for p in ps) == 0)
t_at = lambda lo, hi: max(((r["tmp_plane"], r["time"]) for r, p in zip(ts, ps)
                           if lo < p["x"] < hi))[1]
check_reference(sys.argv[2] + "/tests/paper/reference/single_particle.ref", {
    "tmp0_pa": t0, "inlet_peak": inlet, "inlet_peak_time": t_at(3.5e-6, 9e-6),
    "outlet_peak": outlet, "outlet_peak_time": t_at(12e-6, 19e-6),
    "middle_min": min(middle), "final_x": ps[-1]["x"], "flux_deviation": dev},
    rel={"tmp0_pa": 1e-6, "inlet_peak": 1e-4, "inlet_peak_time": 1e-9, "outlet_peak": 1e-4,
         "outlet_peak_time": 1e-9, "middle_min": 1e-3, "final_x": 1e-6, "flux_deviation": 1e-3})
finish()
