"""The moving refinement band (Mesh/Particle refinement region = moving
band): a particle approaching the pore (parameters/single-particle.prm on
the coarse mesh, 60 steps, 1.1 um of travel) with one band level.

Checked: the mesh is adapted as the particle moves; the trajectory, force
and TMP agree with a static fine region that covers the whole path at the
same level (the particle sees the same resolution) to the tolerances
below (the meshes differ away from the particle: measured TMP difference
1.4e-3 with the cut-cell indicator, 7e-4 with the smoothed one); re-meshing does not kick the TMP (its largest step-to-step change
stays within 1.5 times that of the static run); 1 and 2 MPI ranks give the
same result, with the particle crossing partition boundaries that move
with every adaptation."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/parameters/single-particle.prm"
common = {"Mesh/Global refinements": 0, "Time stepping/End time": 1.128e-6,
          "Output/Field format": "none", "Output/Time series interval": 1,
          "Particles/Initial particles": "3.5e-6, 3.2e-6, 1.0, 0",
          "Mesh/Particle refinements": 1}
band = {**common, "Mesh/Particle refinement region": "moving band",
        "Mesh/Particle refinement margin": 0.3e-6}
static = {**common, "Mesh/Particle refinement margin": 1.6e-6}

res = {}
for name, over, ranks in [("band_1", band, 1), ("band_2", band, 2), ("static", static, 1)]:
    run(scene(base, over, name), ranks=ranks)
    res[name] = (read_csv(name + "/particles.csv"), read_csv(name + "/time_series.csv"),
                 open(name + "/run_summary.txt").read())

summary = res["band_1"][2]
adapted = int(summary.split("adapted ")[1].split(" times")[0])
check_true("the band was adapted at least 4 times", adapted >= 4, f"({adapted})")
cells = lambda s: int(s.split("mesh and solver:")[1].split(" cells")[0].split(",")[-1])
check_true("the band mesh is smaller than the static path region",
           cells(res["band_1"][2]) < cells(res["static"][2]),
           f"({cells(res['band_1'][2])} vs {cells(res['static'][2])} cells)")

pb, ps = res["band_1"][0][-1], res["static"][0][-1]
check("particle x, band vs static", pb["x"], ps["x"], rel=1e-3)
# The force along the whole path (at the end it passes through zero, so a
# relative difference there says nothing): within 3% of its largest value
# (measured 2.4%, where the particle enters the pore: the static region
# also refines the pore corners near the path, the band does not).
fb, fs = res["band_1"][0], res["static"][0]
scale = max(abs(r["fh_x"]) for r in fs)
worst = max(abs(a["fh_x"] - b["fh_x"]) for a, b in zip(fb, fs))
check_true("hydrodynamic force x along the path, band vs static", worst <= 0.03 * scale,
           f"(largest difference {worst:.3g} N/m = {worst / scale:.2%} of max |F_x| {scale:.3g} N/m)")
tb, tst = res["band_1"][1], res["static"][1]
check("tmp_plane at the end, band vs static", tb[-1]["tmp_plane"], tst[-1]["tmp_plane"], rel=2e-3)
jump = lambda ts: max(abs(a["tmp_plane"] - b["tmp_plane"]) for a, b in zip(ts[1:], ts[:-1]))
check_true("no TMP kick at re-meshing", jump(tb) <= 1.5 * jump(tst),
           f"(largest step change {jump(tb):.4g} Pa vs {jump(tst):.4g} Pa static)")

p1, p2 = res["band_1"][0][-1], res["band_2"][0][-1]
# Positions and the streamwise velocity to 1e-6; the lateral velocity and
# the forces (small inside the pore: 3.6e-4 N/m against 4e-3 at the inlet)
# to 1e-5 of their scales, max |V| and max |F_x| along the path (measured
# 1e-7 and 3e-6: the partition changes the order of the sums, and the
# step-to-step lateral oscillation of doc/coupling.md carries the
# difference).
for k in ["x", "y", "vx"]:
    check(f"particle {k}, 2 ranks vs 1", p2[k], p1[k], rel=1e-6)
check("particle vy, 2 ranks vs 1", p2["vy"], p1["vy"], abs_tol=1e-5 * abs(p1["vx"]))
for k in ["fh_x", "fh_y"]:
    check(f"particle {k}, 2 ranks vs 1", p2[k], p1[k], abs_tol=1e-5 * scale)
check("tmp_plane, 2 ranks vs 1", res["band_2"][1][-1]["tmp_plane"], tb[-1]["tmp_plane"], rel=1e-6)
finish()
