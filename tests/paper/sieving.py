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
  tests/paper/reference/sieving.ref (1e-5).
The same scene at constant pressure (Inflow/Driving = pressure, p_in = the
constant-flux run's particle-free dp_total, 1.508e6 Pa), to 4 us:
* the run goes on to the end (exit 0): the sealed pore is a solution at
  constant pressure;
* the particle comes to rest on the corners (x within 1 nm of 5.2 um, the
  DEM overlap; measured 0.54 nm) and stays: |V| < 1e-6 m/s at the end
  (measured 2e-12; the bound is 1e-6 of the approach velocity, a particle
  still moving does so at > 1e-3 m/s here);
* the flux falls to zero: |J| / J0 < 1e-9 at the end (measured 1.8e-14,
  rounding; a seal that leaked through a gap of one corner cell would
  carry more than 1e-3 of J0);
* validation (exact: hydrostatics): with the fluid at rest the pressure is
  p_in upstream of the disk and 0 downstream, so the hydrodynamic force on
  the sealing disk is p_in times the chord between its contact points, D:
  fh_x = p_in D within 1% (measured 0.27%; the contact points sit 0.5 nm
  inside the pore, the corner cells are 0.05 um), balanced by contact and
  van der Waals to 1e-6 of it;
* tmp_plane is nan while the disk covers the whole inlet plane (no fluid
  on it: its mean is undefined), tmp_corner and dp_total stay finite."""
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
# The same scene at constant pressure.
p_in = ts[0]["dp_total"]
out = "sieving_pressure"
p = run(scene(sys.argv[2] + "/parameters/single-particle.prm", {
    "Geometry/Membrane/Pore width": 0.8e-6, "Mesh/Coarse cell size": 0.4e-6,
    "Mesh/Global refinements": 0, "Mesh/Corner refinement radius": 0.5e-6,
    "Time stepping/End time": 4e-6, "Output/Field format": "none",
    "Particles/Initial particles": "3e-6, 3e-6, 1.0, 0",
    "Inflow/Driving": "pressure", "Inflow/Pressure drop": f"{p_in:.12g}"}, out))
ps = read_csv(out + "/particles.csv")
ts = read_csv(out + "/time_series.csv")
last = ps[-1]
check_true("constant pressure: the run reaches its end time", ts[-1]["time"] > 4e-6 - 1e-12,
           f"(t = {ts[-1]['time']:.4g} s)")
check("constant pressure: at rest on the corners, x", last["x"], 5.2e-6, abs_tol=1e-9)
check_true("constant pressure: at rest, |V| < 1e-6 m/s", math.hypot(last["vx"], last["vy"]) < 1e-6,
           f"({math.hypot(last['vx'], last['vy']):.3g} m/s)")
j = abs(ts[-1]["flux"] / ts[0]["flux"])
check_true("constant pressure: the flux falls to zero, |J| / J0 < 1e-9", j < 1e-9, f"({j:.3g})")
check("constant pressure: hydrostatic force on the sealing disk, fh_x = p_in D", last["fh_x"],
      p_in * 0.8e-6, rel=0.01)
balance = last["fh_x"] + last["f_contact_x"] + last["f_van_der_Waals_x"] + last["f_double_layer_x"]
check_true("constant pressure: forces balance at rest (1e-6 of fh_x)",
           abs(balance) < 1e-6 * abs(last["fh_x"]), f"(sum {balance:.3g} N/m)")
check_true("constant pressure: tmp_corner and dp_total finite throughout",
           all(math.isfinite(r["tmp_corner"]) and math.isfinite(r["dp_total"]) for r in ts))
covered = [r for r, q in zip(ts, ps) if 2 * math.sqrt(max(0.25e-12 - (5.5e-6 - q["x"]) ** 2, 0))
           >= 0.8e-6 * (1 + 1e-9)]
check_true("constant pressure: tmp_plane nan exactly while the disk covers the inlet plane",
           all(math.isnan(r["tmp_plane"]) == (r in covered) for r in ts),
           f"({len(covered)} covered rows of {len(ts)})")
finish()
