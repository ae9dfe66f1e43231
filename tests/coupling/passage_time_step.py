"""Time-step convergence of a moving particle: the single-particle passage
(parameters/paper/fig08-single-particle.prm on the uniform 0.25 um mesh of
paper.single_particle, d/h = 4) at the paper's dt = 1.88e-8 s, dt/2 and dt/4.
The TMP signature's numbers (the inlet and outlet peak of tmp_plane / TMP0 - 1,
its value in the middle of the pore, the time the particle reaches x = 15 um)
are extrapolated to dt -> 0 from dt/2 and dt/4 with the order observed from
the three runs, each recorded at every one of its steps (sampled at the
paper's dt only, the finer runs' peaks were cut and the outlet peak seemed
converged at dt: 2e-5, where it is 0.9 % off) (BDF2 and the second-order coupling: about 2). Checked (the TMP rises relative to the rise, not to TMP0), against the
issue's target of 2 % at the paper's dt:
* the arrival time and the outlet peak within 2 % (measured 3.9e-4 and
  8.5e-3);
* the inlet peak (measured 2.5 %) and the rise inside the pore (9.6 %,
  0.16 % of TMP0; it converges at order 2.1, so dt/2 gives 2.2 %) do NOT
  meet the 2 % target: expected failures at 2 % (check_known_defect), and
  separate regression bounds of 3 % and 12 % that hold today's numbers so
  that a regression is seen, labelled as such in the output. (With the earlier ghost penalty 0.1 the inlet peak was 25 % off:
  pressure jumps at vertex crossings, doc/coupling.md.)
* the observed order of the arrival time between 1 and 3;
* the particle stays on the centre line of the symmetric mesh: |y - 3 um|
  below 1e-2 d (measured 1.0e-9 / 1.2e-9 m at dt / dt/2). The lateral force
  is not at round-off: it alternates in sign from step to step with an
  amplitude of 1.1e-4 / 1.4e-4 N/m at dt / dt/2 (3% of the drag at the pore
  inlet; v_y 1.5e-3 m/s), a bounded oscillation of the lateral motion
  seeded by an asymmetric mesh and cut-cell classification ties
  (doc/paper-reproduction.md, "Under refinement in time"); printed for
  every dt."""
import math
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

dt0 = 1.88e-8
results = []
for k in [1, 2, 4]:
    out = f"dt_{k}"
    run(scene(sys.argv[2] + "/parameters/paper/fig08-single-particle.prm", {
        "Mesh/Coarse cell size": 0.25e-6, "Mesh/Global refinements": 0,
        "Mesh/Pore refinements": 0, "Time stepping/Time step": dt0 / k,
        "Output/Field format": "none"}, out))
    ts = read_csv(out + "/time_series.csv")
    ps = read_csv(out + "/particles.csv")
    check_true(f"dt/{k}: finite", all(math.isfinite(v) for r in ps + ts for v in r.values()))
    t0 = ts[0]["tmp_plane"]
    rel = [(p["x"], r["tmp_plane"] / t0 - 1) for r, p in zip(ts, ps)]
    crossing = next((p0["time"] + (15e-6 - p0["x"]) / (p1["x"] - p0["x"]) * (p1["time"] - p0["time"])
                     for p0, p1 in zip(ps, ps[1:]) if p0["x"] < 15e-6 <= p1["x"]), float("nan"))
    results.append({
        "inlet peak": max(v for x, v in rel if 3.5e-6 < x < 9e-6),
        "outlet peak": max(v for x, v in rel if 12e-6 < x < 19e-6),
        "middle": sum(v for x, v in rel if 9.5e-6 < x < 10.5e-6)
                  / max(1, sum(1 for x, v in rel if 9.5e-6 < x < 10.5e-6)),
        "arrival at x = 15 um": crossing})
    dy = max(abs(p["y"] - 3e-6) for p in ps)
    check_true(f"dt/{k}: on the centre line", dy < 1e-8,
               f"(max |y - 3 um| = {dy:.3g} m; max |F_y| = "
               f"{max(abs(p['fh_y']) for p in ps):.3g} N/m, max |v_y| = "
               f"{max(abs(p['vy']) for p in ps):.3g} m/s)")

for q in results[0]:
    a, b, c = (r[q] for r in results)
    order = math.log(abs((a - b) / (b - c)), 2) if (b - c) != 0 and (a - b) != 0 else float("nan")
    p = order if 0.5 < order < 4 else 2.0
    limit = c + (c - b) / (2**p - 1)
    print(f"     {q}: dt {a:.6g}, dt/2 {b:.6g}, dt/4 {c:.6g}; order {order:.2f}, "
          f"dt -> 0: {limit:.6g}")
    tol = {"inlet peak": 0.03, "middle": 0.12}.get(q, 0.02)
    if tol > 0.02:
        # The target is not met: an expected failure at the target, and
        # today's value held by a regression bound that says it is one.
        check_known_defect(f"{q} at the paper's dt within 2% of dt -> 0 (the target)",
                           abs(a / limit - 1) <= 0.02,
                           "the moving cut-cell scheme's time error (issue 20)",
                           f"({a / limit - 1:+.2%})")
        check(f"{q} at the paper's dt against dt -> 0: regression bound on today's "
              f"value, not the target", a, limit, rel=tol)
    else:
        check(f"{q} at the paper's dt against dt -> 0", a, limit, rel=tol)
    if q == "arrival at x = 15 um":
        check_true(f"{q}: observed order in [1, 3]", 1 <= order <= 3, f"({order:.2f})")
finish()
