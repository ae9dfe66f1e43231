"""The constant-flux TMP against the open area (issue 18: "with N pores of
which k are blocked, the constant-flux TMP against the open area compared
with the body-fitted reference"): the scene tests/coupling/sealed_pore.prm
changed to a periodic membrane of N = 4 pores of D = 0.8 um at pitch 3 um
(H = 12 um, pores at 1.5, 4.5, 7.5, 10.5 um), Re = 1, constant flux
U H = 1.2e-5 m^2/s, 21 steps; k = 0 .. 3 of the pores (the lowest) each
closed by a disk of d = 1 um that starts 5 nm in front of its seat on the
pore's corners.

Checked:
* every run reaches its end (exit 0; the last open pore keeps a solution);
* each closed pore carries less than 1e-9 of the inflow, and its disk
  rests on the corners: x within 2 p D / K_n of the seat at 5.2 um, with
  p = dp_total and K_n = 2.887e9 N/m^2 the contact stiffness per unit
  depth (doc/dem.md): the hydrostatic load p D presses the disk on two
  corners whose normals have an x-component of 0.6, so each contact
  carries p D / 1.2 and the centre moves by p D / (0.72 K_n) = 1.39 p D /
  K_n, to which van der Waals adds a little (measured 0.43, 0.63, 1.28 nm
  against bounds 0.55, 0.82, 1.64 nm for k = 1, 2, 3);
* validation, the closed pores by a different method: the membrane of the
  N - k open pores only (the closed ones absent from the body-fitted mesh,
  no particle) needs the same dp_total. Within 1% for k = 1 (measured
  0.50%). Known defect (expected failures) for k = 2 and 3: 1.5% and 3.6%
  low; the regression bounds 2% and 5% hold today's values. The cause is
  the mass defect of the cut cells under the closing disks' pressure
  (1.5 and 3 MPa): the flux through the pore inlet planes falls 1.4% and
  3.2% below the reference's, mostly through the pressure ghost penalty's
  term in the continuity rows (with `Ghost penalty pressure' = 0.03
  instead of 0.3 the k = 3 error is 1.3%; measured by hand 2026-12-23),
  the defect tests/paper/sieving.py shows for one pore.
The ratio dp_total(k) / dp_total(0) is printed beside N / (N - k), the law
of pores in parallel whose resistance is all in the pore."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[1] + "/coupling/sealed_pore.prm"
N, P, c0, D, seat_x, start_x = 4, 3e-6, 1.5e-6, 0.8e-6, 5.2e-6, 5.192e-6
inflow = 1.0 * 12e-6
common = {"Geometry/Lateral boundary": "periodic", "Geometry/Membrane/Pore width": D,
          "Geometry/Membrane/Pore pitch": P}
bounds = {1: (0.01, None), 2: (0.01, 0.02), 3: (0.01, 0.05)}
dp0 = None
for k in range(N):
    disks = "; ".join(f"{start_x!r}, {c0 + i * P!r}, 0, 0" for i in range(k))
    run(scene(base, {**common, "Geometry/Membrane/Number of pores": N,
                     "Geometry/Membrane/Pore centre": c0, "Particles/Initial particles": disks},
              f"closed_{k}"))
    ts = read_csv(f"closed_{k}/time_series.csv")
    row = ts[-1]
    check_true(f"k = {k}: the run reaches its end", row["time"] > 3.948e-7 - 1e-12)
    if k == 0:
        dp0 = row["dp_total"]
        continue
    closed = max(abs(row[f"flux_{i + 1}"]) for i in range(k))
    check_true(f"k = {k}: the closed pores carry < 1e-9 of the inflow", closed < 1e-9 * inflow,
               f"(largest {closed / inflow:.3g})")
    ps = read_csv(f"closed_{k}/particles.csv")
    xs = [p["x"] for p in ps if p["time"] == row["time"]]
    sink = 2 * row["dp_total"] * D / 2.887e9
    check_true(f"k = {k}: the disks rest on the corners (x within 2 p D / K_n of 5.2 um)",
               len(xs) == k and all(abs(x - seat_x) < sink for x in xs),
               f"(largest distance {max(abs(x - seat_x) for x in xs):.3g} m, "
               f"bound {sink:.3g} m)")
    reference = {**common, "Geometry/Membrane/Number of pores": N - k,
                 "Geometry/Membrane/Pore centre": c0 + k * P, "Particles/Initial particles": ""}
    if N - k == 1:
        reference["Geometry/Membrane/Pore pitch"] = 0
    run(scene(base, reference, f"absent_{k}"))
    ref = read_csv(f"absent_{k}/time_series.csv")[-1]
    error = row["dp_total"] / ref["dp_total"] - 1
    print(f"     k = {k}: dp_total {row['dp_total']:.7g} Pa, the mesh without the closed pores "
          f"{ref['dp_total']:.7g} Pa ({error:+.4f}); plane flux {row['flux']:.6g} against "
          f"{ref['flux']:.6g} m^2/s ({row['flux'] / ref['flux'] - 1:+.4f}); "
          f"dp_total / dp_total(0) = {row['dp_total'] / dp0:.4f} (N / (N - k) = {N / (N - k):.4f})")
    target, regression = bounds[k]
    name = f"k = {k}: validation, dp_total = that of the mesh without the closed pores (1%)"
    if regression is None:
        check(name, row["dp_total"], ref["dp_total"], rel=target)
    else:
        check_known_defect(name, abs(error) <= target,
                           "the cut cells lose mass under the closing disks' pressure "
                           "(the pressure ghost penalty)", f"({error:+.4f})")
        check(f"k = {k}: regression bound on today's value ({regression:g}, not the target)",
              row["dp_total"], ref["dp_total"], rel=regression)
finish()
