"""A membrane of several pores (issue 18: `Geometry/Membrane/Number of
pores', `Pore width' one per pore, `Pore pitch'); each pore's TMP and flux
in the time series (tmp_plane_k, flux_k).

Validation (an independent estimate): tests/fluid/several_pores.prm, two
pores of widths D1 = 2 um and D2 = 3 um in parallel (pitch 6 um, channel
21 um x 12 um, membrane T = 10 um, slip sides), steady Stokes at constant
pressure p_in = 1e5 Pa. Each pore carries Q_k = p_in / R_k with the
additive slit resistance R_k = mu [32 / (pi D_k^2) + 12 T / D_k^3]
(Hasimoto 1958 for the entrance and exit of a slit in a thin wall, plus
plane Poiseuille flow in the slit; doc/references.md). The estimate is an
approximation: for one pore on this mesh (D = 2 um in a 6 um cell, D = 3
um in a 9 um cell, slip sides: a periodic array of identical pores) the
Stokes flux is 0.96% and 1.44% above it (printed below), and it ignores
how unequal neighbours draw on each other (with the pitch raised from 6 to
24 um the two pores come 1.0% and 1.0% closer to it: 1.48% -> 0.51%,
2.14% -> 1.15%; measured by hand 2026-12-23). Checked to 3% (measured
1.48% and 2.14%): the bound is the estimate's own error, not the solver's;
a flux given to the wrong pore (a factor 3.2) or a pore of the other
width (a factor 2.5) fails it by far.

Consistency (exact law of the discrete problem, not validation): a
periodic array of N = 3 identical pores (D = 2 um, pitch 6 um, H = 18 um)
is three copies of the periodic single pore (H = 6 um) on the same cells
(6684 = 3 x 2228), so each pore's flux and TMP equal the single pore's to
rounding: checked to 1e-9, the resolution of the 10 printed digits
(measured 0). The corner refinement radius is 0.9 um here, not the
default 1 um: at 1 um some cells lie at exactly the radius from a corner
and rounding decides whether they are refined, differently in the two
domains (2462 cells against 7350 = 3 x 2450; the tie is the one branch
symmetric-cut-cells resolves with a tolerance).

Refusals: a widths list of the wrong length, overlapping pores, pores that
do not fit the height, each naming the entry."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

mu, p_in, T = 1e-3, 1e5, 10e-6
base = sys.argv[1] + "/fluid/several_pores.prm"


def resistance(D):
    return mu * (32 / (math.pi * D**2) + 12 * T / D**3)


run(scene(base, {}, "two_pores"))
row = read_csv("two_pores/time_series.csv")[-1]
for k, D in [(1, 2e-6), (2, 3e-6)]:
    check(f"two pores at constant pressure: flux_{k} (D = {D * 1e6:g} um) = p_in / R(D)",
          row[f"flux_{k}"], p_in / resistance(D), rel=0.03)
# Printed with 10 digits: the sum of two printed values is within 1e-9.
check("two pores: flux = flux_1 + flux_2", row["flux"], row["flux_1"] + row["flux_2"], rel=1e-9)
split = row["flux_2"] / row["flux_1"]
print(f"     flux_2 / flux_1 = {split:.5f} (additive estimate "
      f"{resistance(2e-6) / resistance(3e-6):.5f}, Poiseuille alone (3/2)^3 = 3.375)")

for D, H in [(2e-6, 6e-6), (3e-6, 9e-6)]:
    out = f"isolated_{D * 1e6:g}"
    run(scene(base, {"Geometry/Height": H, "Geometry/Membrane/Number of pores": 1,
                     "Geometry/Membrane/Pore width": D, "Geometry/Membrane/Pore centre": H / 2},
              out))
    f = read_csv(out + "/time_series.csv")[-1]["flux"]
    print(f"     the estimate for one pore, D = {D * 1e6:g} um in a {H * 1e6:g} um cell: "
          f"flux / (p_in / R) - 1 = {f * resistance(D) / p_in - 1:.4f}")

# One cell of a periodic membrane against three.
cell = {"Inflow/Driving": "flux", "Geometry/Lateral boundary": "periodic",
        "Geometry/Membrane/Pore width": "2e-6", "Mesh/Corner refinement radius": 0.9e-6}
run(scene(base, {**cell, "Geometry/Height": 6e-6, "Geometry/Membrane/Number of pores": 1},
          "periodic_one"))
one = read_csv("periodic_one/time_series.csv")[-1]
run(scene(base, {**cell, "Geometry/Height": 18e-6, "Geometry/Membrane/Number of pores": 3},
          "periodic_three"))
three = read_csv("periodic_three/time_series.csv")[-1]
for k in [1, 2, 3]:
    check(f"periodic, three pores: flux_{k} = the single cell's flux", three[f"flux_{k}"],
          one["flux"], rel=1e-9)
    check(f"periodic, three pores: tmp_plane_{k} = the single cell's tmp_plane",
          three[f"tmp_plane_{k}"], one["tmp_plane"], rel=1e-9)
check("periodic, three pores: dp_total = the single cell's", three["dp_total"], one["dp_total"],
      rel=1e-9)

for name, over, entry in [
        ("three widths for two pores", {"Geometry/Membrane/Pore width": "2e-6, 2e-6, 2e-6"},
         "Pore width"),
        ("overlapping pores", {"Geometry/Membrane/Pore pitch": 2e-6}, "Pore pitch"),
        ("pores beyond the height", {"Geometry/Membrane/Pore pitch": 8e-6}, "Pore pitch"),
        ("no pitch", {"Geometry/Membrane/Pore pitch": 0}, "Pore pitch")]:
    p = run(scene(base, over, "refuse_" + name.replace(" ", "_")), expect_success=False)
    check_true(f"refused: {name}, naming {entry}", p.returncode == 2 and entry in p.stderr,
               f"(exit {p.returncode})")
finish()
