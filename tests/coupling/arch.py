"""An arch of two disks across a pore at constant pressure (issue 18:
"for W/d between 1.5 and 3, arches of two or three disks form and hold"),
the scene tests/coupling/arch.prm (W/d = 1.6, p_in = 1e5 Pa, 100 steps of
the paper's time step).

Checked (exact geometry of the seat; the DEM holds the contacts):
* the run reaches its end (exit 0);
* both disks are in the pore (particles.csv place 2, pore 1) and seated
  in the arch: each centre within 1 nm of (x0 - sqrt(r^2 - (W/2 - r)^2),
  3 -+ 0.5 um) = (5.1, 2.5 / 3.5) um (measured 0.33 nm at most: the DEM
  overlaps of the three contacts under the load; the bound is three times
  that, and a disk off its seat is off by more than the 0.5 um it
  travelled to it);
* the arch holds: over the last 50 steps no centre moves by more than
  4e-13 m (measured 8.6e-14 m), and both are at rest, |V| < 1e-6 m/s
  (measured 7.4e-8 m/s, a residual creep; the bound is that of
  tests/paper/sieving.py: a disk still sliding or rolling off the arch
  moves at more than 1e-3 m/s here); the capture postprocessor counts
  them at rest (2);
* known defect (expected failure, check_known_defect): the flux through
  the closed arch should vanish, as it does for one disk sealing a pore
  on both corners (tests/paper/sieving.py: 1.8e-14 of J0); it stays at
  7.9% of the open pore's flux J0. The corners are closed as the single
  disk's are (each disk overlaps its corner by 0.05 nm); the one contact
  the sieving disk does not have is disk against disk (overlap 0.04 nm),
  where the fluid must then pass. A likely cause: both sides of that
  contact lie in the same cut cells, whose continuous pressure cannot
  carry the jump p_in across it (at a corner the mesh vertex separates the
  sides). The leak is a discretisation error that falls with the cells:
  2.4% at 0.1 um cells (coarse size and corner radius halved, 81 193 DOFs;
  measured by hand 2026-12-23), 7.9% at 0.2 um, about h^1.7."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

x0, W, r = 5.5e-6, 1.6e-6, 0.5e-6
seat_x = x0 - math.sqrt(r * r - (W / 2 - r) ** 2)
run(scene(sys.argv[1] + "/coupling/arch.prm", {}, "arch"))
ts = read_csv("arch/time_series.csv")
ps = read_csv("arch/particles.csv")
check_true("the run reaches its end time", ts[-1]["time"] > 1.88e-6 - 1e-12,
           f"(t = {ts[-1]['time']:.4g} s)")
times = sorted({p["time"] for p in ps})
last = {p["id"]: p for p in ps if p["time"] == times[-1]}
half = {p["id"]: p for p in ps if p["time"] == times[len(times) // 2]}
for pid, y in [(1, 2.5e-6), (2, 3.5e-6)]:
    p = last[pid]
    check_true(f"disk {pid:g} in the pore (place 2, pore 1)", (p["place"], p["pore"]) == (2, 1))
    check(f"disk {pid:g} seated in the arch: x", p["x"], seat_x, abs_tol=1e-9)
    check(f"disk {pid:g} seated in the arch: y", p["y"], y, abs_tol=1e-9)
    moved = math.hypot(p["x"] - half[pid]["x"], p["y"] - half[pid]["y"])
    check_true(f"disk {pid:g}: the arch holds, moved < 4e-13 m over the last 50 steps",
               moved < 4e-13, f"({moved:.3g} m)")
    speed = math.hypot(p["vx"], p["vy"])
    check_true(f"disk {pid:g} at rest, |V| < 1e-6 m/s", speed < 1e-6, f"({speed:.3g} m/s)")
check("both counted at rest (capture)", ts[-1]["particles_at_rest"], 2, abs_tol=0)
leak = ts[-1]["flux"] / ts[0]["flux"]
check_known_defect("the closed arch carries no flux (< 1e-6 J0)", abs(leak) < 1e-6,
                   "the contact of the two disks leaks: 7.9% of J0 flows through it",
                   f"(flux / J0 = {leak:.3g})")
finish()
