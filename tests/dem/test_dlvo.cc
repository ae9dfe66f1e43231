// DLVO forces against the paper's eqs 21-23 (and benchmarks.md, "DLVO"):
//  * van der Waals A r / (12 H^2) sphere-sphere, A r / (6 H^2) sphere-plate;
//  * double layer 2 pi r kappa eps_r eps_0 zeta^2 e^{-kH} / (1 + e^{-kH})
//    sphere-sphere, twice that sphere-plate; kappa from eq 23;
//  * 2D: the sphere formulas per unit depth (divided by the depth b);
//  * Debye length for a 1:1 electrolyte at 25 C: 0.304 nm / sqrt(I [mol/L]);
//  * Fig. 3 statement: with the default electrolyte concentration the double
//    layer dominates beyond about 20 nm, van der Waals below;
//  * regularisation: finite and continuous at contact (H -> H_min, H <= 0);
//  * cutoff: continuous taper, zero beyond the cutoff;
//  * through the ParticleSystem: directions, per-model force budget.
#include <permeate/dem/force_models.h>
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>

using namespace permeate::dem;

int
main()
{
  dem_test::Checker check;
  const double      pi = 3.14159265358979323846;
  Parameters        p;
  const double      r = 0.5e-6, b = p.material.depth;
  const double      A = 1.4e-20, eps = 80 * 8.8541878128e-12, zeta = -0.040;
  // Eq 23 evaluated here independently: n = c N_A 1000 [1/m^3].
  const double n  = p.dlvo.electrolyte_concentration * 1000 * 6.02214076e23;
  const double e0 = 1.602176634e-19;
  const double kappa
    = std::sqrt(2 * n * e0 * e0 / (eps * 1.380649e-23 * 293.15));
  check.close("kappa (eq 23)", p.dlvo.debye_kappa(), kappa, 1e-12);
  std::printf("default electrolyte %.3g mol/L: Debye length %.4g nm\n",
              p.dlvo.electrolyte_concentration,
              1e9 / kappa);

  {
    DLVOParameters d;
    d.electrolyte_concentration = 1e-3;
    d.temperature               = 298.15;
    d.relative_permittivity     = 78.4;
    check.close("Debye length, 1 mM 1:1 at 25 C vs 0.304 nm / sqrt(I)",
                1.0 / d.debye_kappa(),
                0.304e-9 / std::sqrt(1e-3),
                0.01);
  }

  VanDerWaalsModel<2> vdw2(p);
  DoubleLayerModel<2> edl2(p);
  VanDerWaalsModel<3> vdw3(p);
  DoubleLayerModel<3> edl3(p);
  for (const double H : {0.5e-9, 2e-9, 10e-9, 20e-9, 50e-9, 200e-9})
  {
    const double x   = std::exp(-kappa * H);
    const double Fvp = A * r / (12 * H * H); // eq 21, pair
    const double Fvw = A * r / (6 * H * H);  // eq 21, membrane
    const double Fep
      = 2 * pi * r * kappa * eps * zeta * zeta * x / (1 + x); // eq 22, pair
    const double      Few = 2 * Fep;                          // eq 22, membrane
    const std::string at  = " at H = " + std::to_string(H * 1e9) + " nm";
    check.close("3D vdW pair" + at, vdw3.force(H, r / 2), Fvp, 1e-12);
    check.close("3D vdW membrane" + at, vdw3.force(H, r), Fvw, 1e-12);
    check.close("3D EDL pair" + at, edl3.force(H, r / 2), Fep, 1e-12);
    check.close("3D EDL membrane" + at, edl3.force(H, r), Few, 1e-12);
    check.close("2D vdW pair per unit depth" + at,
                vdw2.force(H, r / 2),
                Fvp / b,
                1e-12);
    check.close("2D EDL membrane per unit depth" + at,
                edl2.force(H, r),
                Few / b,
                1e-12);
  }

  // Fig. 3: crossover of the raw laws (eqs 21, 22), found by bisection.
  auto excess = [&](const double H)
  { return edl3.raw_force(H, r / 2) - vdw3.raw_force(H, r / 2); };
  double lo = 1e-9, hi = 100e-9;
  check.truth("van der Waals dominates at 1 nm", excess(lo) < 0);
  check.truth("double layer dominates at 100 nm", excess(hi) > 0);
  for (int i = 0; i < 100; ++i)
  {
    const double mid            = 0.5 * (lo + hi);
    (excess(mid) < 0 ? lo : hi) = mid;
  }
  std::printf("force crossover (pair): %.3f nm\n", lo * 1e9);
  check.near("crossover vdW = EDL [nm] (paper Fig. 3: about 20 nm)",
             lo * 1e9,
             20.0,
             5.0);
  for (const double H : {30e-9, 100e-9, 300e-9, 1000e-9})
    check.truth("double layer dominates at " + std::to_string(H * 1e9) + " nm",
                excess(H) > 0);
  for (const double H : {0.5e-9, 5e-9, 10e-9})
    check.truth("van der Waals dominates at " + std::to_string(H * 1e9) + " nm",
                excess(H) < 0);
  // The same crossover at the membrane (both laws double).
  {
    double lo_w = 1e-9, hi_w = 100e-9;
    for (int i = 0; i < 100; ++i)
    {
      const double mid = 0.5 * (lo_w + hi_w);
      (edl3.raw_force(mid, r) < vdw3.raw_force(mid, r) ? lo_w : hi_w) = mid;
    }
    check.close("membrane crossover = pair crossover", lo_w, lo, 1e-9);
  }

  // Regularisation: finite, continuous at H_min, constant below.
  const double Hm = p.dlvo.minimum_separation;
  for (const double H : {Hm * (1 - 1e-9), 0.0, -1e-9, -0.05e-6})
  {
    check.close("vdW regularised at H = " + std::to_string(H * 1e9)
                  + " nm equals its value at H_min",
                vdw3.force(H, r / 2),
                vdw3.force(Hm * (1 + 1e-9), r / 2),
                1e-8);
    check.close("EDL regularised at H = " + std::to_string(H * 1e9)
                  + " nm equals its value at H_min",
                edl3.force(H, r / 2),
                edl3.force(Hm * (1 + 1e-9), r / 2),
                1e-8);
  }
  check.truth("regularised vdW finite", std::isfinite(vdw3.force(0, r)));
  std::printf("vdW at contact (H_min = %.3g nm): %.4g N sphere-sphere, %.4g N "
              "sphere-membrane\n",
              Hm * 1e9,
              vdw3.force(0, r / 2),
              vdw3.force(0, r));

  // Cutoff: exact below the taper, continuous at both ends of it, 0 beyond.
  const double Hc = p.dlvo.cutoff, Ht = (1 - p.dlvo.taper_fraction) * Hc;
  check.close("vdW untapered below the taper",
              vdw3.force(0.99 * Ht, r),
              vdw3.raw_force(0.99 * Ht, r),
              1e-14);
  check.close("EDL continuous at taper start",
              edl3.force(Ht * (1 + 1e-9), r),
              edl3.force(Ht * (1 - 1e-9), r),
              1e-6);
  check.near("EDL continuous at cutoff (relative to contact value)",
             edl3.force(Hc * (1 - 1e-9), r) / edl3.force(0, r),
             0.0,
             1e-6);
  check.truth("zero beyond cutoff",
              vdw3.force(1.01 * Hc, r) == 0 && edl3.force(1.01 * Hc, r) == 0);

  // Through the system: two particles and a membrane face, 2D.
  {
    Parameters q;
    q.forces = {"van der Waals", "double layer"};
    MembraneGeometry<2> g; // paper geometry, membrane from x = 5.5 um
    ParticleSystem<2>   system(q, g);
    Particle<2>         a, c;
    a.radius       = r;
    c.radius       = r;
    const double H = 10e-9;
    a.position     = Vector<2>(2e-6, 3e-6);
    c.position     = Vector<2>(2e-6 + 2 * r + H, 3e-6);
    Particle<2> w  = a;
    w.position     = Vector<2>(5.5e-6 - r - H, 1e-6); // H from the face
    system.add_particle(a);
    system.add_particle(c);
    system.add_particle(w);
    system.evaluate_forces();
    const auto &P = system.particles();
    check.close("system: pair force on a (x), vdW + EDL per unit depth",
                P[0].dem_force(0),
                (vdw2.force(H, r / 2) - edl2.force(H, r / 2)),
                1e-9);
    check.close("system: opposite force on c",
                P[1].dem_force(0),
                -P[0].dem_force(0),
                1e-12);
    check.close("system: membrane face force (x)",
                P[2].dem_force(0),
                vdw2.force(H, r) - edl2.force(H, r),
                1e-9);
    check.close("budget: vdW part on a",
                system.model_forces(0)[0](0),
                vdw2.force(H, r / 2),
                1e-9);
    check.close("budget: EDL part on a",
                system.model_forces(1)[0](0),
                -edl2.force(H, r / 2),
                1e-9);
    check.truth("lateral walls carry no DLVO by default",
                std::abs(P[0].dem_force(1)) < 1e-30);
  }
  return check.result();
}
