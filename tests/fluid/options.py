"""Scene options that change the set-up but not the answer:
* periodic lateral sides with the pore centred: by symmetry the flow equals
  the slip-sides flow (v = 0 and du/dy = 0 on y = 0, H), so dp_total,
  tmp_plane, tmp_corner and the flux must agree to 1e-6 (the solutions differ
  by the Newton and solver tolerances; the point value is the most sensitive);
* adaptive refinement (2 Kelly cycles from level 0) must move dp_total
  toward the level-3 value of the uniform study (105226.3 Pa,
  doc/validation.md) compared with level 0 (105136.8 Pa);
* HDF5/XDMF field output writes the XDMF description and one HDF5 file per
  output time;
* the progress line appears when asked for."""
import os
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/parameters/pore-flow.prm"
steady = {"Simulation control/Run mode": "steady", "Fluid solver/Convection": "implicit",
          "Mesh/Global refinements": 0}
res = {}
for lateral in ["slip", "periodic"]:
    run(scene(base, dict(steady, **{"Geometry/Lateral boundary": lateral,
                                    "Output/Field format": "none"}), lateral))
    res[lateral] = read_csv(lateral + "/time_series.csv")[-1]
for q in ["dp_total", "tmp_plane", "tmp_corner", "flux"]:
    check(f"periodic = slip (symmetric pore): {q}", res["periodic"][q], res["slip"][q], rel=1e-6)

run(scene(base, dict(steady, **{"Mesh/Adaptive refinement/Cycles": 2,
                                "Output/Field format": "none"}), "adaptive"))
a = read_csv("adaptive/time_series.csv")[-1]["dp_total"]
fine, coarse = 105226.3, res["slip"]["dp_total"]
check_true("adaptive refinement approaches the fine value",
           abs(a - fine) < 0.5 * abs(coarse - fine),
           f"(level 0: {coarse:.1f}, adaptive: {a:.1f}, level 3: {fine:.1f} Pa)")

p = run(scene(base, {"Mesh/Global refinements": 0, "Output/Field format": "hdf5",
                     "Time stepping/End time": 5.64e-8, "Output/Field interval": 1}, "hdf5"))
files = sorted(os.listdir("hdf5"))
check_true("XDMF written", "solution.xdmf" in files, str(files))
check_true("one HDF5 file per output time", sum(f.endswith(".h5") for f in files) == 4,
           str(files))
p = run(scene(base, {"Mesh/Global refinements": 0, "Output/Field format": "none",
                     "Time stepping/End time": 5.64e-8,
                     "Simulation control/Progress": "on"}, "progress"))
check_true("progress line shown", "step 3/3" in p.stdout and "ETA" in p.stdout)

# ParaView fields are in SI: coordinates in metres, velocity in m/s, pressure
# in Pa (the solver's mesh is non-dimensional).
run(scene(base, {"Mesh/Global refinements": 0, "Output/Field format": "vtu",
                 "Time stepping/End time": 5.64e-8}, "vtu"))
points, fields = read_pvtu("vtu/solution_0001.pvtu")
check("field output: largest x [m]", float(points[:, 0].max()), 21e-6, rel=1e-6)
speed = float(abs(fields["velocity"][:, 0]).max())
check_true("field output: velocity in m/s", 3 < speed < 6, f"(max |u_x| = {speed:.4g} m/s)")
check("field output: pressure in Pa", float(fields["pressure"].max()),
      read_csv("vtu/time_series.csv")[-1]["dp_total"], rel=0.5)
finish()
