"""The postprocessor `capture' (source/postprocess/capture.cc) and the
columns `place' and `pore' of particles.csv (Domain::place_of), against the
particle's own track and exact geometry.

* The passage of tests/postprocess/particles_in_pore.prm (the default pore,
  x0 = 5.5 um .. x1 = 15.5 um, y0 = 2 um .. y1 = 4 um, d = 1 um) with
  `Output/Postprocessors = capture': at every row the counts
  particles_suspended / at_face / in_pore_1 / passed equal the place
  computed here from the centre and diameter in particles.csv by the rules
  of Domain::place_of, and so do the particle's `place' and `pore'
  columns; the particle is suspended, then in the pore, then passed, in
  that order; particles_at_rest is 0 (it moves at about 1-3 m/s, the rest
  speed is 1e-3 m/s); open_fraction_1 equals 1 - c / D, c the chord the
  disk cuts from the inlet plane within the pore (exact circle geometry),
  to 1e-8 at every row (measured 7.1e-10: the track's centres are printed
  with 10 digits, and the chord's sensitivity to them grows without bound
  as the disk's edge reaches the plane, so the bound is set above the
  printing's effect rather than at five times today's value).
* One pore of two closed (tests/coupling/sealed_pore.prm, the disk seated
  on pore 1's corners): at the end the particle is in pore 1 (place 2,
  pore 1; particles_in_pore_1 = 1, _2 = 0), at rest (1), open_fraction_1
  = 0 and open_fraction_2 = 1 to 1e-12.
* A particle 1 nm in front of the membrane face between the two pores
  (x = x0 - r - 1 nm, y = 6 um): at the face (place 1, particles_at_face
  = 1) at the first rows.
* Refusal: named in a channel scene, the run stops naming
  Output/Postprocessors."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

x0, x1 = 5.5e-6, 15.5e-6


def place(x, y, r, pores):
    """Domain::place_of in SI: (place, pore)."""
    px = min(max(x, x0), x1)
    for k, (lo, hi) in enumerate(pores):
        py = min(max(y, lo), hi)
        if (x - px) ** 2 + (y - py) ** 2 < r * r:
            return 2, k + 1
    if x > x1:
        return 3, 0
    if x < x0:
        gap = x0 - x
        for lo, hi in pores:
            if lo < y < hi:
                gap = min(math.hypot(x0 - x, y - lo), math.hypot(x0 - x, y - hi))
        if gap - r <= 0.01 * r:
            return 1, 0
    return 0, 0


def open_fraction(x, y, r, lo, hi):
    dx = x0 - x
    if abs(dx) >= r:
        return 1.0
    s = math.sqrt(r * r - dx * dx)
    return 1 - max(0.0, min(hi, y + s) - max(lo, y - s)) / (hi - lo)


names = {0: "particles_suspended", 1: "particles_at_face", 3: "particles_passed"}
pore = [(2e-6, 4e-6)]
run(scene(sys.argv[1] + "/postprocess/particles_in_pore.prm",
          {"Output/Postprocessors": "capture"}, "passage"))
series = read_csv("passage/time_series.csv")
track = {row["time"]: row for row in read_csv("passage/particles.csv")}
mismatches, compared, visited, worst, at_rest = 0, 0, [], 0.0, 0.0
for row in series:
    p = track.get(row["time"])
    if p is None:
        continue
    compared += 1
    where, k = place(p["x"], p["y"], p["d"] / 2, pore)
    if not visited or visited[-1] != where:
        visited.append(where)
    counts = {name: row[name] for name in list(names.values()) + ["particles_in_pore_1"]}
    want = {name: 0.0 for name in counts}
    want[names[where] if where != 2 else "particles_in_pore_1"] = 1.0
    if counts != want or (p["place"], p["pore"]) != (where, k):
        mismatches += 1
        print(f"  t = {row['time']:g}: {counts}, place {p['place']:g} pore {p['pore']:g}; "
              f"expected place {where} pore {k}")
    worst = max(worst, abs(row["open_fraction_1"] - open_fraction(p["x"], p["y"], p["d"] / 2,
                                                                  *pore[0])))
    at_rest = max(at_rest, row["particles_at_rest"])
check_true("passage: rows compared with the track", compared >= 100, f"({compared} rows)")
check_true("passage: the counts and the place columns equal the track's place at every row",
           mismatches == 0, f"({mismatches} mismatches)")
check_true("passage: suspended, then in the pore, then passed", visited == [0, 2, 3],
           f"(places visited: {visited})")
check_true("passage: never at rest", at_rest == 0)
check_true("passage: open_fraction_1 = 1 - chord / D at every row (1e-8)", worst < 1e-8,
           f"(largest difference {worst:.3g})")

sealed = sys.argv[1] + "/coupling/sealed_pore.prm"
pores = [(2.6e-6, 3.4e-6), (8e-6, 10e-6)]
run(scene(sealed, {"Output/Postprocessors": "capture"}, "sealed"))
last = read_csv("sealed/time_series.csv")[-1]
p = read_csv("sealed/particles.csv")[-1]
check_true("sealed: the particle is in pore 1 (place 2, pore 1)",
           (p["place"], p["pore"]) == (2, 1) == place(p["x"], p["y"], p["d"] / 2, pores),
           f"(place {p['place']:g}, pore {p['pore']:g})")
check_true("sealed: particles_in_pore_1 = 1, particles_in_pore_2 = 0, at rest 1",
           (last["particles_in_pore_1"], last["particles_in_pore_2"],
            last["particles_at_rest"]) == (1, 0, 1))
check("sealed: open_fraction_1 = 0", last["open_fraction_1"], 0.0, abs_tol=1e-12)
check("sealed: open_fraction_2 = 1", last["open_fraction_2"], 1.0, abs_tol=1e-12)

run(scene(sealed, {"Output/Postprocessors": "capture",
                   "Particles/Initial particles": "4.999e-6, 6e-6, 0, 0",
                   "Time stepping/End time": 3 * 1.88e-8}, "at_face"))
first = read_csv("at_face/time_series.csv")[0]
p = read_csv("at_face/particles.csv")[0]
check_true("at the face: place 1 and particles_at_face = 1 at the first row",
           p["place"] == 1 and first["particles_at_face"] == 1,
           f"(place {p['place']:g}, particles_at_face {first['particles_at_face']:g})")

p = run(scene(sys.argv[1] + "/postprocess/particles_in_pore.prm",
              {"Output/Postprocessors": "capture", "Geometry/Type": "channel"},
              "refused_channel"), expect_success=False)
check_true("refused in a channel, naming Output/Postprocessors",
           p.returncode != 0 and "Output/Postprocessors" in p.stdout + p.stderr,
           f"(exit {p.returncode})")
finish()
