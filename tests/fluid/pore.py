"""The paper's pore problem (21 um x 6 um channel, 10 um membrane, slit pore
D = 2 um, Re = 1, uniform inflow, slip sides), steady, under refinement:
dp_total and tmp_corner must converge (successive differences shrinking by a
factor of at least 2). tmp_plane converges more slowly: its plane reaches the
re-entrant corners, where p ~ r^-0.4555, so its error falls like h^0.54 at
best (differences shrinking by 2^-0.54 = 0.69 per level); it is checked for a
factor below 0.8. The flux through the pore must equal the inflow
U H, and dp_total must lie within 2% of the additive slit estimate
dp = mu Q [32 / (pi D^2) + 12 L / D^3] (Hasimoto 1958 + Poiseuille; the
estimate ignores the finite channel height)."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

mu, U, H, D, Lm = 1e-3, 1.0, 6e-6, 2e-6, 10e-6
Q = U * H
estimate = mu * Q * (32 / (math.pi * D**2) + 12 * Lm / D**3)
out = "pore_convergence"
run(scene(sys.argv[2] + "/parameters/pore-flow.prm", {
    "Simulation control/Run mode": "convergence study",
    "Convergence study/First level": 0, "Convergence study/Last level": 2}, out))
rows = read_csv(out + "/convergence.csv")
for q, factor in [("dp_total", 0.5), ("tmp_corner", 0.5), ("tmp_plane", 0.8)]:
    v = [r[q] for r in rows]
    d1, d2 = abs(v[1] - v[0]), abs(v[2] - v[1])
    check_true(f"{q} converges", d2 < factor * d1,
               f"(values {v[0]:.6g}, {v[1]:.6g}, {v[2]:.6g}; differences {d1:.3g}, {d2:.3g})")
check("dp_total against the additive slit estimate", rows[-1]["dp_total"], estimate, rel=0.02)
check("flux through the pore", rows[-1]["flux"], Q, rel=1e-3)
finish()
