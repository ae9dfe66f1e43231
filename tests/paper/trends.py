"""Reduced versions of the paper's volume-fraction (Fig. 12) and pore-size
(Fig. 15) scenes, 10 us instead of 20 (long label: about 12 minutes), on the
d/h = 4 meshes of parameters/paper/: the orderings the paper reports.
Checked (they hold with the cut-cell coupling):
* Fig. 12 (D = 5 um): the mean TMP over the second half grows with the feed
  fraction (phi = 0.05 < 0.15; measured 1.0152 < 1.0537);
* Fig. 15 (phi = 0.05): the largest TMP / TMP0 is higher for the narrower
  pore (D = 2 um > 5 um; measured 1.129 > 1.048).
Reported, not checked, because they do not hold in these reduced runs
(doc/paper-reproduction.md): the paper's "the lowest TMP grows with phi"
(measured 1.0023 at phi = 0.05, 0.9820 at 0.15: at phi = 0.15 the TMP dips
below its particle-free value while particles cross the inlet plane) and
"similar mean values for both pore sizes" (within 0.02: measured 1.0406 and
1.0152, 0.025 apart).
Each run must stay finite; the feed must have brought particles in. The
peak, lowest and mean TMP / TMP0 of each run are compared with the stored
reference output tests/paper/reference/trends.ref to 1e-4 (the feed is
seeded: the runs are deterministic)."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

src = sys.argv[2] + "/parameters/paper/"
def study(prm, over, name):
    run(scene(src + prm, dict({"Time stepping/End time": 1e-5, "Output/Field format": "none"},
                              **over), name))
    ts = read_csv(name + "/time_series.csv")
    check_true(f"{name}: finite", all(math.isfinite(v) for r in ts for v in r.values()))
    check_true(f"{name}: particles fed", max(r["n_particles"] for r in ts) > 0)
    t0 = ts[0]["tmp_plane"]
    half = [r["tmp_plane"] / t0 for r in ts if r["time"] > 5e-6]
    return max(r["tmp_plane"] / t0 for r in ts), min(half), sum(half) / len(half)

lo = study("fig12-volume-fraction.prm", {"Particles/Feed/Volume fraction": 0.05}, "phi005")
hi = study("fig12-volume-fraction.prm", {"Particles/Feed/Volume fraction": 0.15}, "phi015")
check_true("Fig. 12: mean TMP grows with phi", hi[2] > lo[2], f"({lo[2]:.4f} < {hi[2]:.4f})")
print(f"     Fig. 12: lowest TMP with phi = 0.05 / 0.15: {lo[1]:.4f} / {hi[1]:.4f} (paper: grows;"
      f" {'reproduced' if hi[1] > lo[1] else 'NOT reproduced'})")
narrow = study("fig15-pore-size.prm", {"Geometry/Membrane/Pore width": 2e-6}, "D2")
wide = lo  # the same scene as D = 5 um at phi = 0.05
check_true("Fig. 15: higher peaks in the narrower pore", narrow[0] > wide[0],
           f"({wide[0]:.4f} < {narrow[0]:.4f})")
print(f"     Fig. 15: mean TMP / TMP0 for D = 2 / 5 um: {narrow[2]:.4f} / {wide[2]:.4f} (paper:"
      f" similar; {'within' if abs(narrow[2] - wide[2]) < 0.02 else 'NOT within'} 0.02)")
values = {}
for name, r in [("phi005", lo), ("phi015", hi), ("D2", narrow)]:
    for k, v in zip(["peak", "lowest", "mean"], r):
        values[f"{name}_{k}"] = v
check_reference(sys.argv[2] + "/tests/paper/reference/trends.ref", values, rel=1e-4)
finish()
