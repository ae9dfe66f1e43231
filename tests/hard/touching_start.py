"""Hard case: particles touching walls and each other at the start, in the
pore scene (fig08-single-particle.prm: D = 2 um, d = 1 um, Re = 1, d/h = 4,
the paper's time step, contact, van der Waals and double layer), 50 steps.
Nine particles, every one touching something (distance exactly r or 2r;
the input check accepts a touch within 1e-9 d):
  1 (5, 1) um on the membrane's upstream face (below the pore),
  2 (4, 1) on particle 1,
  3 (3, 0.5) on the lateral wall y = 0,  4 (3, 1.5) on particle 3,
  5 on the lower pore-inlet corner (5.5, 2), along its bisector,
  6 (8, 2.5) on the lower pore wall, 7 (9, 3.5) on the upper pore wall,
  8 (2, 4) and 9 (2, 5) on each other.
They start at rest in the steady flow and are then free.

Before: the run blew up in 4 steps (particles 6 and 7 at 12, -80, 510
m/s, then a velocity of 7e4 m/s): a particle in contact moved, for the flow
solve, with the whole velocity the DEM gave it (explicit coupling), and
the fluid's resistance to the two particles squeezed in the pore exceeds
twice their mass per step. Now the contacts only constrain the normal
velocity (ParticleCoupling::add_wall_contacts / add_pair_contacts,
RigidUnknowns::add_contact_constraints); sliding and spin are solved
with the fluid.

Checked:
* accepted and exit 0, every value finite;
* overlaps below the contact model's bound (hard_checks.overlap_bound:
  sqrt(2) v_max sqrt(m/K_n) + 2 F_max/K_n, about 6e-3 r here): the DEM's
  largest overlap over every sub-step (measured 1.9e-4 r) and the gaps at
  the ends of the steps;
* no particle faster than 5 m/s, above the largest fluid speed of the
  particle-free pore flow (1.5 Q/D = 4.5 m/s; measured 3.46);
* particle 1 stays at the membrane face (held by the flow and van der
  Waals: |x - 5 um| < 0.01 d), particle 6 slides downstream along the pore
  wall it touches (x grows, |y - 2.5 um| < 0.01 d);
* the kinetic energy (fluid + particles) never grows faster than the inflow
  supplies it (hard_checks.check_energy).
A second scene, a bridge: particles (8, 2.5) and (8, 3.5) um touch each
other and one pore wall each, closing the pore but for the unresolved gap
between them. The constant flux then has one solution, the pair sliding
as a piston: checked that after 10 steps it moves at Q/D = 3 m/s within 1%
(measured within 0.6%), stays together (gap below 1 nm), finite, overlaps
and energy bounded as above. (The sealing stop only knows one disk on both
pore walls; a bridge wedged on the corners, which cannot slide, is not
detected: see doc/reliability.md, "Hard cases".)"""
import math
import os
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *  # noqa: E402,F403
sys.path.insert(0, os.path.join(sys.argv[1], "hard"))
from hard_checks import Pore, check_energy, check_finite, check_overlaps  # noqa: E402

project = sys.argv[2]
fig08 = os.path.join(project, "parameters", "paper", "fig08-single-particle.prm")
c = 0.5e-6 / math.sqrt(2)
particles = [(5e-6, 1e-6), (4e-6, 1e-6), (3e-6, 0.5e-6), (3e-6, 1.5e-6),
             (5.5e-6 - c, 2e-6 + c), (8e-6, 2.5e-6), (9e-6, 3.5e-6), (2e-6, 4e-6), (2e-6, 5e-6)]
pore = Pore()
for i, (x, y) in enumerate(particles):
    others = [math.hypot(x - a, y - b) - 1e-6 for j, (a, b) in enumerate(particles) if j != i]
    touching = min([abs(pore.wall_gap(x, y, 0.5e-6))] + [abs(g) for g in others])
    assert touching < 1e-15 and pore.wall_gap(x, y, 0.5e-6) > -1e-15 and min(others) > -1e-15

out = "touching"
run(scene(fig08, {"Particles/Initial particles": "; ".join(f"{x!r}, {y!r}" for x, y in particles),
                  "Time stepping/End time": 50 * 1.88e-8, "Output/Field format": "none",
                  "Output/Energy diagnostics": "true"}, out))
check_finite(out)
check_overlaps(out, pore, 0.5e-6, 1050)
ps = read_csv(out + "/particles.csv")
v_max = max(math.hypot(p["vx"], p["vy"]) for p in ps)
check_true("no particle faster than 5 m/s", v_max < 5, f"(max speed {v_max:.4g} m/s)")
p1 = [p for p in ps if p["id"] == 1]
p6 = [p for p in ps if p["id"] == 6]
dx1 = max(abs(p["x"] - 5e-6) for p in p1)
check_true("particle 1 stays at the membrane face", dx1 < 1e-8, f"(max |x - 5 um| = {dx1:.3g} m)")
dy6 = max(abs(p["y"] - 2.5e-6) for p in p6)
check_true("particle 6 slides along the pore wall", p6[-1]["x"] > p6[0]["x"] + 0.5e-6 and dy6 < 1e-8,
           f"(x {p6[0]['x']:.4g} -> {p6[-1]['x']:.4g} m, max |y - 2.5 um| = {dy6:.3g} m)")
check_energy(out, 1.0, 6e-6)

# A bridge: two particles in the pore, touching each other and one pore
# wall each. No fluid can pass (the gap between them is unresolved, a few
# 1e-11 m); the constant flux then has exactly one solution, the pair
# sliding through the pore as a piston at Q / D = 3 m/s.
out = "bridge"
run(scene(fig08, {"Particles/Initial particles": "8e-6, 2.5e-6; 8e-6, 3.5e-6",
                  "Time stepping/End time": 50 * 1.88e-8, "Output/Field format": "none",
                  "Output/Energy diagnostics": "true"}, out))
check_finite(out)
check_overlaps(out, pore, 0.5e-6, 1050)
ps = read_csv(out + "/particles.csv")
late = [p["vx"] for p in ps if p["time"] > 10 * 1.88e-8]
worst = max(late, key=lambda v: abs(v - 3.0))
check("bridge: the pair moves as a piston at Q / D (the step farthest from it, after 10 steps)",
      worst, 3.0, rel=0.01)
gap = max(abs(a["y"] - b["y"]) - 1e-6 for a, b in zip(ps[0::2], ps[1::2]))
check_true("bridge: the two stay together", abs(gap) < 1e-9, f"(largest gap {gap:.3g} m)")
check_energy(out, 1.0, 6e-6)
finish()
