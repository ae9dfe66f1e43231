"""Energy balance of the coupled scheme (cut-cell particle with Nitsche's
method, fluid/nitsche_surface.cc): a particle released at 1 m/s in fluid
at rest (tests/coupling/released_particle.prm), for density ratios 0.5, 1
and 10.

Physical energy E = (kinetic energy of the fluid, over the fluid part of
the mesh) + (particle kinetic energy); physical dissipation D = 2 rho nu
int_fluid eps(u) : eps(u).

Checked: E decreases at every step (a partitioned scheme with an
added-mass instability would pump energy in); it decays to under 10% of its
initial value in 100 steps; after the impulsive start (step 5 on) the
energy lost matches the dissipated energy int D dt within 1% (measured
0.9994 / 0.9993 / 0.998; the old direct forcing: 1.08 .. 1.35); and the
discrete mass equation holds to solver tolerance away from the particle
(max_i |(psi_i, div u)| / (psi_i, 1) below 1e-9 of U/L; near the particle
the equation also holds the Nitsche and ghost-penalty terms)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/tests/coupling/released_particle.prm"
for rho in [500, 1000, 10000]:
    name = f"released_{rho}"
    run(scene(base, {"Particles/Density": rho}, name))
    ts = read_csv(name + "/time_series.csv")
    E = [t["kinetic_energy"] + t["particle_kinetic_energy"] for t in ts]
    D = [t["dissipation"] for t in ts]
    dissipated = sum(0.5 * (D[i] + D[i + 1]) * (ts[i + 1]["time"] - ts[i]["time"])
                     for i in range(len(ts) - 1))
    growth = max((E[i + 1] - E[i]) / E[i] for i in range(len(E) - 1))
    what = f"rho_p/rho_f = {rho / 1000:g}"
    check_true(f"{what}: energy decreases at every step", growth < 0,
               f"(largest relative change per step {growth:.3g})")
    check_true(f"{what}: energy decays", E[-1] < 0.1 * E[0],
               f"(E(T)/E(0) = {E[-1] / E[0]:.3g})")
    # From step 5: the impulsive start (fluid at rest, particle at 1 m/s)
    # loses the energy of the added mass at once, in a vortex sheet no
    # finite dissipation integral resolves (M_a / (M + M_a) of it: 2/3,
    # 1/2, 1/11 for the three ratios).
    k = 5
    after = sum(0.5 * (D[i] + D[i + 1]) * (ts[i + 1]["time"] - ts[i]["time"])
                for i in range(k, len(ts) - 1))
    ratio = after / (E[k] - E[-1])
    check(f"{what}: dissipated / lost energy after step {k}", ratio, 1.0, rel=0.01)
    print(f"     {what}: over the whole run (impulsive start included) "
          f"{dissipated / (E[0] - E[-1]):.4f}")
    weak = max(t["weak_divergence_max"] for t in ts)
    check_true(f"{what}: discrete mass residual at solver tolerance (away from the particle)",
               weak < 1e-9 * 1e6, f"(max {weak:.3g} 1/s; U/L = 1e6 1/s)")
finish()
