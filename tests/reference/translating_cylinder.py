"""Body-fitted particle: a cylinder of radius a translating at U midway
between two no-slip walls 2l apart, fluid at rest far away, Stokes
(tests/reference/translating_cylinder.prm), against Faxen's series
(benchmarks.md) F/(mu U) = 4 pi / [ln(1/k) - 0.9157 + 1.7244 k^2 - 1.7302 k^4
+ 2.4056 k^6 - 4.5913 k^8], k = a/l, on the coarsest gmsh mesh (level 0).

Tolerances: the level-0 discretisation error is at most 1.5e-5 relative
(measured against the extrapolated value of levels 0-2, doc/validation.md);
the series itself is uncertain by its four-digit coefficients (0.00005 in a
denominator of 1.38 / 0.76 / 0.43 for k = 0.1 / 0.2 / 0.3: 4e-5 / 7e-5 /
1.2e-4) and, at k = 0.3, by its truncation (about 1e-4). Hence 1e-4 for
k = 0.1 and 0.2, 3e-4 for k = 0.3. Also: the resistance matrix is symmetric
(reciprocal theorem; exact for the discrete Stokes problem, so to round-off),
the lift and torque vanish by symmetry up to the mesh's asymmetry, and the
convergence-study run mode works on the body-fitted mesh (drag converges).
Argument 2: `quick' (the above) or `long': levels 0-2 for k = 0.1 ... 0.5,
the observed order of F/(mu U) above 3 (Q2/Q1 force in the volume form
converges like h^4) and, for k <= 0.3, the level-2 value against Faxen with
the same tolerances; k = 0.4 and 0.5 are printed (no published value in
benchmarks.md: the series is several percent off there)."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

src = sys.argv[1] + "/reference/translating_cylinder.prm"


def faxen(k):
    return 4 * math.pi / (math.log(1 / k) - 0.9157 + 1.7244 * k**2
                          - 1.7302 * k**4 + 2.4056 * k**6 - 4.5913 * k**8)


if sys.argv[3] == "long":
    for k in (0.1, 0.2, 0.3, 0.4, 0.5):
        v = []
        for level in (0, 1, 2):
            out = f"faxen_k{k}_level{level}"
            run(scene(src, {"Particles/Diameter": 2 * k, "Mesh/Global refinements": level}, out))
            v.append(-read_csv(out + "/body_fitted.csv")[-1]["drag"])
        order = math.log2(abs(v[1] - v[0]) / abs(v[2] - v[1]))
        print(f"k = {k}: F/(mu U) = {v}, order {order:.2f}, Faxen {faxen(k):.9g}")
        check_true(f"k = {k}: observed order > 3", order > 3, f"({order:.2f})")
        if k <= 0.3:
            check(f"k = {k}, level 2: F/(mu U) against Faxen", v[-1], faxen(k),
                  rel=1e-4 if k < 0.3 else 3e-4)
    finish()

for k, tol in [(0.1, 1e-4), (0.2, 1e-4), (0.3, 3e-4)]:
    out = f"faxen_k{k}"
    run(scene(src, {"Particles/Diameter": 2 * k}, out))
    r = read_csv(out + "/body_fitted.csv")[-1]
    check(f"k = {k}: F/(mu U) against Faxen", -r["drag"], faxen(k), rel=tol)
    check(f"k = {k}: F/(mu U) = -R_xx / mu", -r["r_xx"], -r["drag"], rel=1e-10)
    check_true(f"k = {k}: resistance matrix symmetric", r["r_asymmetry"] < 1e-10,
               f"(max |R - R^T| / max |R| = {r['r_asymmetry']:.2e})")
    check_true(f"k = {k}: lift ~ 0 by symmetry", abs(r["lift"]) < 2e-5 * abs(r["drag"]),
               f"(lift / drag = {r['lift'] / r['drag']:.2e})")
    check_true(f"k = {k}: torque ~ 0 by symmetry",
               abs(r["torque"]) < 2e-5 * abs(r["drag"]) * k,
               f"(torque / (drag a) = {r['torque'] / (r['drag'] * k):.2e})")

# The convergence-study run mode on one body-fitted position.
out = "faxen_study"
run(scene(src, {"Particles/Diameter": 0.6, "Simulation control/Run mode": "convergence study",
                "Convergence study/First level": 0, "Convergence study/Last level": 1}, out))
rows = read_csv(out + "/convergence.csv")
check_true("convergence study: two levels with DOFs and wall time",
           len(rows) == 2 and rows[1]["dofs"] > 3.5 * rows[0]["dofs"] and rows[1]["wall_time"] > 0)
check_true("convergence study: drag changes by < 2e-5 between levels 0 and 1",
           rows[0]["drag_error"] < 2e-5, f"({rows[0]['drag_error']:.2e})")
check(f"convergence study: level 1 drag against Faxen (k = 0.3)", -rows[1]["drag"],
      faxen(0.3), rel=3e-4)
finish()
