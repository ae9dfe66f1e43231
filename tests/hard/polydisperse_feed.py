"""Hard case: a polydisperse feed clogging a membrane of two pores at
constant pressure (issue 18), the scene tests/hard/polydisperse_feed.prm:
a log-normal feed (number mean 1 um, spread 0.25: 0.47 to 2.0 um) at
phi = 0.15 onto two pores of 1.2 um (one particle in five is wider), the
pressure drop 6e4 Pa held, 1000 steps of the paper's time step.

Checked:
* exit 0 after 1000 steps (a closed pore does not stop a constant-pressure
  run), every value of particles.csv finite, every value of
  time_series.csv finite except tmp_plane_k (and tmp_plane), which are nan
  by definition while a particle covers pore k's inlet plane (no fluid
  there; doc/fluid.md, "Diagnostics");
* the feed worked: the realised fraction (run summary) lies between
  phi - V_max / (U H T) and phi: a particle is fed once its whole volume
  is owed, so the feed lags by less than one particle, at most the largest
  (V_max = pi (1.03 um)^2 against U H T = 1 m/s x 6 um x 18.8 us: 0.029);
  measured 0.1415 (20 fed);
  the diameters in particles.csv lie in the distribution's range and
  include particles narrower and wider than the pores;
* overlaps below the contact model's bound for the largest particle
  (hard_checks.overlap_bound), gaps at the step ends to the membrane
  blocks around both pores, and the bound below 1% of the smallest radius;
* the per-pore fluxes add up to the total (printed to 12 digits: 1e-9);
* the kinetic energy never grows faster than the pressure drop and the
  inflow supply it (hard_checks.check_energy at constant pressure).
The time series' flux, where the particles are and the pores' open
fractions (postprocessor `capture') are printed; the clogging itself is
not asserted (when a pore closes depends on the feed's seed)."""
import math
import os
import re
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *  # noqa: E402,F403
sys.path.insert(0, os.path.join(sys.argv[1], "hard"))
from hard_checks import Pore, check_energy, check_overlaps  # noqa: E402

L, H, D, sigma = 10e-6, 6e-6, 1.2e-6, 0.25
out = "polydisperse_feed"
run(scene(sys.argv[1] + "/hard/polydisperse_feed.prm",
          {"Output/Energy diagnostics": "true",
           "Output/Postprocessors": "capture"}, out))
ts = read_csv(out + "/time_series.csv")
bad = {k for r in ts for k, v in r.items() if not math.isfinite(v)}
check_true("time_series.csv finite except the covered pores' tmp_plane",
           bad <= {"tmp_plane", "tmp_plane_1", "tmp_plane_2"},
           f"(non-finite in: {sorted(bad) or 'none'})")
check_true("particles.csv finite",
           all(math.isfinite(v) for r in read_csv(out + "/particles.csv") for v in r.values()))
check_true("1000 steps", len(ts) == 1001, f"({len(ts) - 1})")
summary = open(out + "/run_summary.txt").read()
m = re.search(r"feed: (\d+) fed, (\d+) left through the outlet, realised fraction (\S+)", summary)
fed, removed, fraction = (int(m.group(1)), int(m.group(2)), float(m.group(3))) if m else (0, 0, 0)
lag = math.pi * (math.exp(math.log(1e-6) - sigma**2 / 2 + 3 * sigma) / 2)**2 / (1.0 * H * 1.88e-5)
check_true("realised feed fraction in [phi - V_max / (U H T), phi]",
           0.15 - lag <= fraction <= 0.15 * (1 + 1e-9),
           f"({fraction:.4g} in [{0.15 - lag:.4g}, 0.15])")
ps = read_csv(out + "/particles.csv")
sizes = sorted({p["d"] for p in ps})
mu = math.log(1e-6) - sigma**2 / 2
lo, hi = math.exp(mu - 3 * sigma), math.exp(mu + 3 * sigma)
check_true("fed diameters within the distribution's range",
           sizes and sizes[0] >= lo * (1 - 1e-9) and sizes[-1] <= hi * (1 + 1e-9),
           f"({len(sizes)} sizes, {sizes[0] * 1e6:.3f} .. {sizes[-1] * 1e6:.3f} um; range "
           f"{lo * 1e6:.3f} .. {hi * 1e6:.3f} um)")
check_true("particles narrower and wider than the pores fed", sizes[0] < D < sizes[-1])
pore = Pore(length=L, height=H, position=5e-6, thickness=2e-6,
            pores=[(1.5e-6 - D / 2, 1.5e-6 + D / 2), (4.5e-6 - D / 2, 4.5e-6 + D / 2)])
check_overlaps(out, pore, 0.5e-6, 1050)
worst = max(abs(r["flux_1"] + r["flux_2"] - r["flux"]) / max(abs(r["flux"]), 1e-300) for r in ts)
check_true("flux_1 + flux_2 = flux", worst < 1e-9, f"(largest relative difference {worst:.3g})")
for r in ts[::200] + [ts[-1]]:
    print(f"     t = {r['time'] * 1e6:6.3f} us: flux {r['flux']:.4g} m^2/s (pore 1 {r['flux_1']:.3g}, "
          f"pore 2 {r['flux_2']:.3g}), particles {r['n_particles']:g}: in pore 1 / 2 "
          f"{r['particles_in_pore_1']:g} / {r['particles_in_pore_2']:g}, at the face "
          f"{r['particles_at_face']:g}, at rest {r['particles_at_rest']:g}; open fractions "
          f"{r['open_fraction_1']:.3f} / {r['open_fraction_2']:.3f}")
print(f"     {fed} fed, {removed} left through the outlet")
check_energy(out, 1.0, H, pressure_driven=True)
finish()
