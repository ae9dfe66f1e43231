"""Sieving, a hard case: a particle wider (d = 1 um) than the pore
(D = 0.8 um) is carried to the pore entrance at constant flux
(Q = U H = 1 m/s x 6 um). In 2D a disk resting on both inlet corners closes
the slit: the fluid region falls apart and the constant-flux problem has no
solution (the TMP needed to push Q through the closing gaps grows without
bound). What must hold:
* up to the closure the run stays finite and the particle never passes the
  rest position on the corners, x0 - sqrt(r^2 - (D/2)^2) = 5.2 um (no
  tunnelling), on the centre line;
* mass conservation through the pore inlet plane x0 = 5.5 um: the flux
  there (the fluid's plus the particle's V_x times its chord,
  FlowDiagnostics::plane_mean_pressure_and_flux) equals the inflow. The
  reference is the particle-free plane flux f0 of this mesh (0.42% below
  Q = U H: Taylor-Hood conserves mass weakly, and these cells are 0.4 um).
  It holds within 2% at every step while the gaps between the disk and the
  corners are at least 0.15 um, three corner cells (measured 1.8%).
  Known defect (an expected failure, `check_known_defect'): in the last two
  steps, while the particle crosses the plane and the gaps close (0.10 and
  0.009 um, 2 and 0.2 corner cells), the flux is 9.6% and 9.1% below f0.
  The particle is therefore not yet the piston it must become: V_x times
  its chord carries 0.895 Q at the last step, not all of it. (Until this
  check the test compared V_x with Q / D = 7.5 m/s within 10%, which the
  last step met at 7.8% although Q / D is not the limit at its position:
  its chord in the plane, 0.777 um, is below D, and Q / chord = 7.73 m/s.)
  The cause is mostly the pressure ghost penalty's term in the continuity
  rows, which is not zero under the steep pressure gradient in the gaps:
  with `Ghost penalty pressure' = 0.03 instead of the default 0.3 the
  largest defect of the closing steps is 2.5% (measured by hand,
  2026-12-20); issue 20's stabilisation work is where it is to be fixed;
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
x0, r, half_width, y_c = 5.5e-6, 0.5e-6, 0.4e-6, 3e-6
f0 = ts[0]["flux"]
gap = [math.hypot(x0 - q["x"], y_c + half_width - q["y"]) - r for q in ps]
open_rows = [abs(t["flux"] / f0 - 1) for t, g in zip(ts, gap) if g >= 0.15e-6]
closing = [abs(t["flux"] / f0 - 1) for t, g in zip(ts, gap) if g < 0.15e-6]
check_true("mass conservation through the pore inlet plane within 2% while the gaps >= 0.15 um",
           len(open_rows) > 10 and max(open_rows) < 0.02,
           f"(max |flux / f0 - 1| = {max(open_rows):.4f} over {len(open_rows)} steps)")
check_known_defect("mass conservation through the pore inlet plane within 2% while the gaps close",
                   len(closing) > 0 and max(closing) < 0.02,
                   "the flux through the plane falls 9-10% below the inflow in the last "
                   "two steps (gaps 2 and 0.2 corner cells)",
                   f"(max |flux / f0 - 1| = {max(closing):.4f} over {len(closing)} steps)")
chord = 2 * math.sqrt(max(r * r - (x0 - last["x"]) ** 2, 0.0))
print(f"     last step: gap {gap[-1] * 1e6:.4f} um, V_x {last['vx']:.4f} m/s, "
      f"V_x chord / Q = {last['vx'] * chord / 6e-6:.4f} (a piston: 1)")
ratio = ts[-1]["tmp_plane"] / ts[0]["tmp_plane"]
check_true("TMP rises while the pore closes", ratio > 1.2, f"({ratio:.4f} x the particle-free value)")
check_reference(sys.argv[2] + "/tests/paper/reference/sieving.ref", {
    "final_x": last["x"], "final_vx": last["vx"], "final_fh_x": last["fh_x"],
    "tmp_ratio": ratio}, rel=1e-5)
finish()
