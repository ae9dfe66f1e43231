"""One pore of two sealed by a particle (issue 18): the scene
tests/coupling/sealed_pore.prm (pore 1 of D1 = 0.8 um at y = 3 um, pore 2
of D2 = 2 um at y = 9 um, channel 21 um x 12 um, Re = 1, a disk of d = 1 um
starting 5 nm in front of its seat on pore 1's inlet corners).

Constant flux (U H = 1.2e-5 m^2/s):
* the run goes on to its end (exit 0): only when every pore is closed has
  the constant-flux problem no solution (tests/paper/sieving.py, one pore);
* the particle comes to rest on pore 1's corners: x within 1 nm of
  x0 - sqrt(r^2 - (D1/2)^2) = 5.2 um (measured 0.1 nm; the bound is the
  scale of the DEM's contact overlaps, not five times today's value: a
  particle not seated is off by the 5 nm it started from or more), y on
  the centre line within 1e-9 m (measured 1.7e-12 m; the same scale: a
  disk that slid off the seat towards pore 2 moves by far more),
  |V| < 1e-6 m/s (measured 2e-12; the bound of tests/paper/sieving.py: a
  particle still moving does so at more than 1e-3 m/s here);
* pore 1 carries nothing: |flux_1| < 1e-9 of the inflow (measured 7e-15,
  rounding; a gap of one corner cell would leave more than 1e-4);
* the whole flux goes through pore 2: flux_2 equals the plane flux of the
  particle-free run on this mesh (both pores open: 1.196102e-5, of which
  pore 1 carries 6.9%) within 4e-4 (measured 8e-5);
* validation, the blocked pore by a different method: the same scene with
  pore 1 absent from the body-fitted mesh (one pore, D2 at y = 9 um, no
  particle) needs the same pressure drop for the same flux: dp_total within
  2e-3 (measured 5.5e-4; the two meshes differ around pore 1, whose corners
  are refined in one and absent in the other);
* pore 1's tmp_plane_1 is nan while the disk covers its inlet plane (no
  fluid there), and tmp_plane is then pore 2's.
Constant pressure (p_in = 2e5 Pa):
* the run goes on; |flux_1| < 1e-9 of flux_2 at the end (measured 4e-15);
* validation as above: flux_2 equals the flux of the scene without pore 1
  at the same p_in within 2e-3 (measured 7.6e-4)."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[1] + "/coupling/sealed_pore.prm"
end_time = 3.948e-7
no_pore_1 = {"Geometry/Membrane/Number of pores": 1, "Geometry/Membrane/Pore width": "2e-6",
             "Geometry/Membrane/Pore centre": 9e-6, "Geometry/Membrane/Pore pitch": 0,
             "Particles/Initial particles": ""}
pressure = {"Inflow/Driving": "pressure", "Inflow/Pressure drop": 2e5}

run(scene(base, {}, "sealed"))
ts = read_csv("sealed/time_series.csv")
last = read_csv("sealed/particles.csv")[-1]
check_true("constant flux, one pore of two sealed: the run reaches its end time",
           ts[-1]["time"] > end_time - 1e-12, f"(t = {ts[-1]['time']:.4g} s)")
check("at rest on pore 1's corners: x", last["x"], 5.2e-6, abs_tol=1e-9)
check("on pore 1's centre line: y", last["y"], 3e-6, abs_tol=1e-9)
speed = math.hypot(last["vx"], last["vy"])
check_true("at rest: |V| < 1e-6 m/s", speed < 1e-6, f"({speed:.3g} m/s)")
inflow = 1.0 * 12e-6
check_true("pore 1 carries nothing: |flux_1| < 1e-9 U H", abs(ts[-1]["flux_1"]) < 1e-9 * inflow,
           f"({abs(ts[-1]['flux_1']) / inflow:.3g} U H)")
run(scene(base, {"Particles/Initial particles": ""}, "open"))
f0 = read_csv("open/time_series.csv")[-1]
print(f"     particle-free, both pores open: pore 1 carries {f0['flux_1'] / f0['flux']:.4f} "
      f"of the flux {f0['flux']:.7g} m^2/s")
check("the whole flux through pore 2: flux_2 = the particle-free plane flux", ts[-1]["flux_2"],
      f0["flux"], rel=4e-4)
run(scene(base, no_pore_1, "no_pore_1"))
ref = read_csv("no_pore_1/time_series.csv")[-1]
check("validation: dp_total = that of the mesh without pore 1", ts[-1]["dp_total"],
      ref["dp_total"], rel=2e-3)
check_true("tmp_plane_1 is nan while pore 1 is covered, tmp_plane is pore 2's",
           math.isnan(ts[-1]["tmp_plane_1"]) and ts[-1]["tmp_plane"] == ts[-1]["tmp_plane_2"])

run(scene(base, pressure, "sealed_pressure"))
tp = read_csv("sealed_pressure/time_series.csv")
check_true("constant pressure: the run reaches its end time", tp[-1]["time"] > end_time - 1e-12,
           f"(t = {tp[-1]['time']:.4g} s)")
check_true("constant pressure: |flux_1| < 1e-9 flux_2",
           abs(tp[-1]["flux_1"]) < 1e-9 * tp[-1]["flux_2"],
           f"({abs(tp[-1]['flux_1']) / tp[-1]['flux_2']:.3g})")
run(scene(base, {**no_pore_1, **pressure}, "no_pore_1_pressure"))
ref_p = read_csv("no_pore_1_pressure/time_series.csv")[-1]
check("constant pressure, validation: flux_2 = the flux of the mesh without pore 1",
      tp[-1]["flux_2"], ref_p["flux"], rel=2e-3)
finish()
