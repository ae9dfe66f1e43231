"""The analysis of scripts/clogging_statistics.py (doc/filtration.md,
"Clogging statistics") on small runs written here. No permeate run.

* The Wilson 95% interval against values computed by hand from its
  formula (z = 1.96): 0 of 3 -> [0, 0.5615], 3 of 3 -> [0.4385, 1], 1 of 3
  -> [0.0615, 0.7923], 2 of 3 -> [0.2077, 0.9385] (4 decimals; the
  intervals quoted in doc/filtration.md).
* A clogged run: the flux falls below 0.25 J0 at t = 5 and stays there,
  a disk sits in the pore; passages (place 3 by id, a disk counted once
  however many rows it has) 2 before the clog and 1 after: clogged,
  N* = 2, 3 passages, clog time 5.
* An open run: the same with the flux back above 0.25 J0 in the last 10%
  of the rows: not clogged.
* A run whose flux is low but with no disk in the pore or at the face (the
  criterion's second half): not clogged.
* --merge: the rows of an earlier CSV (written as the script writes it)
  join those of the runs, typed as analyse() types them and sorted by W/d
  and seed; a case the runs redo replaces the earlier row.
* The pressure for a pore width: U H mu (32/(pi W^2) + 12 T/W^3), at
  W = 1.25 um the value of tests/coupling/clog.prm (112841.918814 Pa)."""
import csv
import math
import os
import sys

sys.path.insert(0, sys.argv[1])
sys.path.insert(0, os.path.join(sys.argv[2], "scripts"))
from permeate_test import check, check_true, finish  # noqa: E402
import clogging_statistics as cs  # noqa: E402

for k, n, lo, hi in [(0, 3, 0.0, 0.5615), (3, 3, 0.4385, 1.0), (1, 3, 0.0615, 0.7923),
                     (2, 3, 0.2077, 0.9385)]:
    a, b = cs.wilson(k / n, n)
    check_true(f"Wilson interval of {k} of {n}: [{lo}, {hi}]",
               abs(a - lo) < 5e-5 and abs(b - hi) < 5e-5, f"([{a:.5f}, {b:.5f}])")

check("pressure for W = 1.25 um (tests/coupling/clog.prm)", cs.pressure_for(1.25e-6),
      112841.918814, rel=1e-11)  # the .prm's 12 digits round at 5e-12; measured 2.3e-12


def write_run(name, fluxes, in_pore, places):
    """time_series.csv with the capture columns and particles.csv with a
    place per (time, id)."""
    os.makedirs(name, exist_ok=True)
    with open(os.path.join(name, "time_series.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", "flux", "particles_at_face", "particles_in_pore_1",
                    "particles_at_rest"])
        for t, (q, p) in enumerate(zip(fluxes, in_pore)):
            w.writerow([t, q, 0, p, 0])
    with open(os.path.join(name, "particles.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", "id", "d", "x", "y", "place"])
        for t, row in enumerate(places):
            for pid, place in row.items():
                w.writerow([t, pid, 1e-6, 0, 0, place])


T = 20
clog_flux = [1.0] * 5 + [0.05] * (T - 5)
in_pore = [0] * 5 + [1] * (T - 5)
# ids 1 and 2 pass before t = 5 (seen passed for several rows), 3 after.
places = []
for t in range(T):
    row = {1: 3 if t >= 2 else 0, 2: 3 if t >= 4 else 2, 3: 3 if t >= 12 else 0}
    places.append(row)
write_run("clogged", clog_flux, in_pore, places)
r = cs.analyse("clogged", 1.25, 1)
check_true("clogged run: clogged, N* = 2, 3 passages, clog time 5",
           (r["clogged"], r["N_star"], r["passages"], float(r["clog_time"])) == (1, 2, 3, 5.0),
           f"({r['clogged']}, {r['N_star']}, {r['passages']}, {r['clog_time']})")

write_run("reopened", clog_flux[:-2] + [0.5, 0.5], in_pore, places)
r = cs.analyse("reopened", 1.25, 1)
check_true("flux back above 0.25 J0 in the last 10%: not clogged", r["clogged"] == 0)

write_run("nothing_in_pore", clog_flux, [0] * T, places)
r = cs.analyse("nothing_in_pore", 1.25, 1)
check_true("no disk in the pore or at the face: not clogged", r["clogged"] == 0)
# --merge: an earlier CSV of two rows, one of them (W/d 1.25, seed 1) redone.
earlier = cs.analyse("reopened", 1.25, 1)
with open("earlier.csv", "w", newline="") as f:
    w = csv.DictWriter(f, list(earlier.keys()))
    w.writeheader()
    w.writerow(earlier)
    w.writerow(dict(earlier, **{"W/d": 1.5, "seed": 2}))
rows = cs.merged([cs.analyse("clogged", 1.25, 1)], "earlier.csv")
check_true("--merge: the redone case replaces the earlier row, the other joins, "
           "sorted, typed",
           [(r["W/d"], r["seed"], r["clogged"], r["N_star"]) for r in rows]
           == [(1.25, 1, 1, 2), (1.5, 2, 0, "")],
           str([(r["W/d"], r["seed"], r["clogged"], r["N_star"]) for r in rows]))
finish()
