"""Energy balance of the coupled scheme: a particle released at 1 m/s in
fluid at rest (tests/coupling/released_particle.prm), for density ratios
0.5, 1 and 10.

Physical energy E = (field kinetic energy) - (kinetic energy of the field
inside the particles, which the fictitious-domain field carries but the
physical system does not) + (particle kinetic energy); physical dissipation
D = 2 rho nu int_outside eps(u) : eps(u).

Checked: E decreases at every step (a partitioned scheme with an
added-mass instability would pump energy in); it decays to under 10% of its
initial value in 100 steps (4 viscous times r^2/nu of the particle);
the energy lost over the run matches the dissipated energy int D dt to the
stated bound (measured ratio int D dt / (E(0) - E(T)) 1.05 / 1.21 / 0.94 for
the three ratios: the forcing projection does some work on the fluid
outside the particle that the hydrodynamic force does not account for,
see doc/coupling.md); and the discrete mass equation holds to solver
tolerance (max_i |(psi_i, div u)| / (psi_i, 1) below 1e-9 of U/L). With the
cut-cell indicator (ratios 0.5 and 1) the energy decay and the mass residual
are checked the same way; its balance ratio is 2.0 / 1.6 and not bounded:
the sharp interface leaves the velocity kink inside cut cells, whose
gradient the outside part of the dissipation integral counts, so the
"physical" dissipation measure is not meaningful at the particle's surface
for a sharp indicator."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/tests/coupling/released_particle.prm"
for rho, indicator in [(500, "smoothed"), (1000, "smoothed"), (10000, "smoothed"),
                       (500, "cut cell"), (1000, "cut cell")]:
    name = f"released_{rho}_{indicator.replace(' ', '_')}"
    run(scene(base, {"Particles/Density": rho, "Particles/Coupling/Indicator": indicator}, name))
    ts = read_csv(name + "/time_series.csv")
    E = [t["kinetic_energy"] - t["internal_kinetic_energy"] + t["particle_kinetic_energy"]
         for t in ts]
    D = [t["dissipation"] - t["internal_dissipation"] for t in ts]
    dissipated = sum(0.5 * (D[i] + D[i + 1]) * (ts[i + 1]["time"] - ts[i]["time"])
                     for i in range(len(ts) - 1))
    growth = max((E[i + 1] - E[i]) / E[i] for i in range(len(E) - 1))
    what = f"{indicator}, rho_p/rho_f = {rho / 1000:g}"
    check_true(f"{what}: energy decreases at every step", growth < 0,
               f"(largest relative change per step {growth:.3g})")
    check_true(f"{what}: energy decays", E[-1] < 0.1 * E[0],
               f"(E(T)/E(0) = {E[-1] / E[0]:.3g})")
    ratio = dissipated / (E[0] - E[-1])
    if indicator == "smoothed":
        check_true(f"{what}: dissipated / lost energy in [0.85, 1.35]",
                   0.85 <= ratio <= 1.35, f"({ratio:.4f})")
    else:
        print(f"     {what}: dissipated / lost energy = {ratio:.4f} (not bounded, see above)")
    weak = max(t["weak_divergence_max"] for t in ts)
    check_true(f"{what}: discrete mass residual at solver tolerance",
               weak < 1e-9 * 1e6, f"(max {weak:.3g} 1/s; U/L = 1e6 1/s)")
finish()
