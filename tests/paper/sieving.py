"""Sieving, a hard case: a particle wider (d = 1 um) than the pore
(D = 0.8 um) is carried to the pore entrance at constant flux
(Q = U H = 1 m/s x 6 um). In 2D a disk resting on both inlet corners closes
the slit: the fluid region falls apart and the constant-flux problem has no
solution (the TMP needed to push Q through the closing gaps grows without
bound). What must hold:
* up to the closure the run stays finite and the particle never passes the
  rest position on the corners, x0 - sqrt(r^2 - (D/2)^2) = 5.2 um (no
  tunnelling), on the centre line;
* as the gaps close the particle becomes a piston: all of Q must leave
  through the pore, displaced by the particle, whose section in the corner
  plane is D, so its velocity tends to Q / D = 7.5 m/s (mass conservation;
  within 10 % at the last step before the closure);
* the TMP rises steeply while the pore closes (above 1.2 x its
  particle-free value at the last step);
* the run then stops with an error naming the cause (the particle seals the
  pore) and the entry (Pore width), instead of a solver failure or NaN;
* the last state against the stored reference output
  tests/paper/reference/sieving.ref (1e-5)."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

out = "sieving"
p = run(scene(sys.argv[2] + "/parameters/single-particle.prm", {
    "Geometry/Membrane/Pore width": 0.8e-6, "Mesh/Coarse cell size": 0.4e-6,
    "Mesh/Global refinements": 0, "Mesh/Corner refinement radius": 0.5e-6,
    "Time stepping/End time": 4e-6, "Output/Field format": "none",
    "Particles/Initial particles": "3e-6, 3e-6, 1.0, 0"}, out), expect_success=False)
ps = read_csv(out + "/particles.csv")
ts = read_csv(out + "/time_series.csv")
last = ps[-1]
check_true("stops with an error", p.returncode != 0, f"(exit code {p.returncode})")
check_true("the error names the cause and the entry",
           "seals the pore" in p.stderr and "Pore width" in p.stderr)
check_true("finite up to the closure",
           all(math.isfinite(v) for r in ps + ts for v in r.values()))
check_true("never past the rest position on the corners",
           max(q["x"] for q in ps) < 5.2e-6 * (1 + 1e-4),
           f"(max x = {max(q['x'] for q in ps):.7g} m)")
check("on the centre line: y", last["y"], 3e-6, rel=1e-3)
check("piston limit before the closure: vx -> Q / D", last["vx"], 6e-6 / 0.8e-6, rel=0.1)
ratio = ts[-1]["tmp_plane"] / ts[0]["tmp_plane"]
check_true("TMP rises while the pore closes", ratio > 1.2, f"({ratio:.4f} x the particle-free value)")
check_reference(sys.argv[2] + "/tests/paper/reference/sieving.ref", {
    "final_x": last["x"], "final_vx": last["vx"], "final_fh_x": last["fh_x"],
    "tmp_ratio": ratio}, rel=1e-5)
finish()
