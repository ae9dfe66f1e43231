"""Sieving, a hard case: a particle wider (d = 1 um) than the pore
(D = 0.8 um) is carried to the pore and must stop at its entrance, resting
on the two inlet corners: centre at x = x0 - sqrt(r^2 - (D/2)^2) = 5.2 um,
y = 3 um, without tunnelling, NaN or solver failure. Its hydrodynamic force
is balanced by contact and van der Waals forces, its velocity decays, and
the TMP rises while it partly blocks the pore. Its rest position, forces and
TMP ratio against the stored reference output
tests/paper/reference/sieving.ref (1e-5)."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

out = "sieving"
run(scene(sys.argv[2] + "/parameters/single-particle.prm", {
    "Geometry/Membrane/Pore width": 0.8e-6, "Mesh/Coarse cell size": 0.4e-6,
    "Mesh/Global refinements": 0, "Mesh/Corner refinement radius": 0.5e-6,
    "Time stepping/End time": 4e-6, "Output/Field format": "none",
    "Particles/Initial particles": "3e-6, 3e-6, 1.0, 0"}, out))
ps = read_csv(out + "/particles.csv")
ts = read_csv(out + "/time_series.csv")
last = ps[-1]
check_true("finite", all(math.isfinite(v) for r in ps + ts for v in r.values()))
check("rests at the entrance: x", last["x"], 5.2e-6, rel=2e-3)
check("on the centre line: y", last["y"], 3e-6, rel=1e-3)
check_true("never inside the pore", max(p["x"] for p in ps) < 5.21e-6,
           f"(max x = {max(p['x'] for p in ps):.6g} m)")
check_true("stopped", math.hypot(last["vx"], last["vy"]) < 1e-6,
           f"(|V| = {math.hypot(last['vx'], last['vy']):.3g} m/s)")
balance = last["fh_x"] + last["f_contact_x"] + last["f_van_der_Waals_x"] + last["f_double_layer_x"]
check_true("forces balance", abs(balance) < 1e-3 * abs(last["fh_x"]),
           f"(hydrodynamic {last['fh_x']:.4g}, sum {balance:.3g} N/m)")
check_true("TMP rises while the pore is blocked", ts[-1]["tmp_plane"] > 1.05 * ts[0]["tmp_plane"],
           f"({ts[-1]['tmp_plane'] / ts[0]['tmp_plane']:.4f} x the particle-free value)")
check_reference(sys.argv[2] + "/tests/paper/reference/sieving.ref", {
    "final_x": last["x"], "final_fh_x": last["fh_x"], "final_contact_x": last["f_contact_x"],
    "tmp_ratio": ts[-1]["tmp_plane"] / ts[0]["tmp_plane"]}, rel=1e-5)
finish()
