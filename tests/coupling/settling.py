"""A free disk (d = 100 um) settling under gravity across a channel of
width 10 d (no-slip walls, a weak axial flow U = 1e-3 m/s), from the centre,
for density ratios 1.05, 1.5 and 10 (the `gravity' force model: weight minus
buoyancy; ratio 10 with g/180, see below). Checks: stable (finite, no growth) at every ratio, including the
nearly neutrally buoyant 1.05; the lateral velocity approaches a plateau
(its change over the last fifth of the run below 0.15 of that over the first
fifth; measured 0.03-0.10 — a 2D disk approaches its terminal velocity
slowly, so the plateau is not fully reached in these runs); and the
settling velocity at the end converges under mesh refinement (levels 1 and 2
agree within 5%; measured 1.7-3.1%). Velocities are printed for
doc/coupling.md."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

d, H = 1e-4, 1e-3
results = {}
# Ratio 10 with g / 180: the same net weight as ratio 1.05 (a terminal
# velocity reached well before the walls), but ten times the inertia.
for ratio, end, dt, g in [(1.05, 0.05, 5e-4, 9.81), (1.5, 0.02, 2e-4, 9.81),
                          (10.0, 0.08, 5e-4, 9.81 / 180)]:
    for level in [1, 2]:
        out = f"settle_{ratio}_{level}"
        run(scene(None, {
            "Simulation control/Run mode": "unsteady",
            "Geometry/Type": "channel", "Geometry/Length": 2e-3, "Geometry/Height": H,
            "Geometry/Lateral boundary": "no-slip",
            "Mesh/Coarse cell size": d / 2, "Mesh/Global refinements": level,
            "Inflow/Profile": "parabolic", "Inflow/Mean velocity": 1e-3,
            "Fluid solver/Convection": "implicit",
            "Time stepping/Time step": dt, "Time stepping/End time": end,
            "Output/Field format": "none",
            "Particles/Initial particles": f"1e-3, {H / 2}, 0, 0", "Particles/Diameter": d,
            "Particles/Density": 1000 * ratio, "Particles/DEM/Forces": "gravity",
            "Particles/DEM/Depth": d, "Particles/DEM/Gravity": f"0, {-g}"}, out))
        rows = read_csv(out + "/particles.csv")
        check_true(f"ratio {ratio}, level {level}: finite",
                   all(math.isfinite(v) for r in rows for v in r.values()))
        vy = [r["vy"] for r in rows]
        n = len(vy)
        first, last = vy[n // 5] - vy[0], vy[-1] - vy[4 * n // 5]
        check_true(f"ratio {ratio}, level {level}: approaches a plateau",
                   abs(last) < 0.15 * abs(first),
                   f"(change over the first fifth {first:.3g}, over the last {last:.3g} m/s)")
        check_true(f"ratio {ratio}, level {level}: settles, no growth",
                   vy[-1] < 0 and max(abs(v) for v in vy) <= 1.02 * abs(vy[-1]))
        results[(ratio, level)] = vy[-1]
    check(f"ratio {ratio}: terminal velocity level 2 vs level 1", results[(ratio, 2)],
          results[(ratio, 1)], rel=0.05)
for k, v in sorted(results.items()):
    print(f"settling velocity at the end, density ratio {k[0]}, mesh level {k[1]}: {v:.5g} m/s, "
          f"Re = {abs(v) * d / 1e-6:.3g}")
finish()
