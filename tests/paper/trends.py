"""Reduced versions of the paper's volume-fraction (Fig. 12) and pore-size
(Fig. 15) scenes, 10 us instead of 20: the orderings the paper reports.
* Fig. 12 (D = 5 um): the mean and the lowest TMP over the second half grow
  with the feed fraction (phi = 0.05 < 0.15);
* Fig. 15 (phi = 0.05): the largest TMP / TMP0 is higher for the narrower
  pore (D = 2 um > 5 um), while the mean TMP / TMP0 over the second half stays
  within 0.02 of each other.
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
check_true("Fig. 12: lowest TMP grows with phi", hi[1] > lo[1], f"({lo[1]:.4f} < {hi[1]:.4f})")
narrow = study("fig15-pore-size.prm", {"Geometry/Membrane/Pore width": 2e-6}, "D2")
wide = lo  # the same scene as D = 5 um at phi = 0.05
check_true("Fig. 15: higher peaks in the narrower pore", narrow[0] > wide[0],
           f"({wide[0]:.4f} < {narrow[0]:.4f})")
check_true("Fig. 15: similar mean values", abs(narrow[2] - wide[2]) < 0.02,
           f"({narrow[2]:.4f} vs {wide[2]:.4f})")
values = {}
for name, r in [("phi005", lo), ("phi015", hi), ("D2", narrow)]:
    for k, v in zip(["peak", "lowest", "mean"], r):
        values[f"{name}_{k}"] = v
check_reference(sys.argv[2] + "/tests/paper/reference/trends.ref", values, rel=1e-4)
finish()
