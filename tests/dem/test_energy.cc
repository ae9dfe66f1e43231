// Energy conservation without dashpot and friction: 150 disks (2D) in a
// closed box, random velocities of 1 m/s, many collisions. The total energy
// (kinetic + contact springs) must stay within a bound that shrinks with the
// sub-step: sub-steps t_c/20, /40, /80, /160.
//
// Young's modulus is lowered to 3.83 MPa for this test only, so that a run
// with thousands of collisions takes a fraction of a second; energy
// conservation is a property of the scheme and of t_c / h, not of E.
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using namespace permeate::dem;

namespace
{
  struct Run
  {
    double max_drift;
    double final_drift;
    double collisions;
    double substep;
  };

  Run
  run(const double fraction)
  {
    Parameters p;
    p.material.youngs_modulus          = 3.83e6;
    p.contact.damping_ratio            = 0.0;
    p.contact.friction_coefficient     = 0.0;
    p.integrator.contact_time_fraction = fraction;
    MembraneGeometry<2> g;
    g.has_membrane = false;
    g.end_walls    = true;
    g.lengths      = Vector<2>(20e-6, 20e-6);
    ParticleSystem<2>      system(p, g);
    std::mt19937_64        rng(7);
    auto                   u      = [&]() { return (rng() >> 11) * 0x1.0p-53; };
    const double           r      = 0.5e-6;
    int                    placed = 0;
    std::vector<Vector<2>> centres;
    while (placed < 150)
    {
      const Vector<2> x(r + 1e-8 + (20e-6 - 2 * r - 2e-8) * u(),
                        r + 1e-8 + (20e-6 - 2 * r - 2e-8) * u());
      bool            free = true;
      for (const auto &c : centres)
        free = free && (c - x).norm() > 2 * r + 1e-8;
      if (!free)
        continue;
      centres.push_back(x);
      Particle<2> q;
      q.radius              = r;
      q.position            = x;
      const double angle    = 2 * 3.14159265358979323846 * u();
      q.velocity            = Vector<2>(std::cos(angle), std::sin(angle));
      q.angular_velocity(0) = 1e5 * (u() - 0.5);
      system.add_particle(q);
      ++placed;
    }
    const double E0    = system.kinetic_energy();
    double       drift = 0.0, last = 0.0;
    for (int step = 0; step < 200; ++step)
    {
      system.advance(1e-7);
      const double E = system.kinetic_energy() + system.potential_energy();
      last           = std::abs(E - E0) / E0;
      drift          = std::max(drift, last);
    }
    return {drift,
            last,
            static_cast<double>(system.contact_statistics().contact_onsets),
            system.substep_info().contact_substep};
  }
} // namespace

int
main()
{
  dem_test::Checker check;
  const double      fractions[] = {0.05, 0.025, 0.0125, 0.00625};
  Run               runs[4];
  for (int k = 0; k < 4; ++k)
  {
    runs[k] = run(fractions[k]);
    std::printf("h = t_c/%g = %.3g s: %g contacts over 2e-5 s, max "
                "|dE|/E0 = %.3e, final %.3e\n",
                1 / fractions[k],
                runs[k].substep,
                runs[k].collisions,
                runs[k].max_drift,
                runs[k].final_drift);
  }
  check.truth("more than 2000 contacts", runs[0].collisions > 2000);
  const double bounds[] = {2e-3, 5e-4, 2.5e-4, 1e-4};
  for (int k = 0; k < 4; ++k)
    check.less("max relative energy error, h = t_c/"
                 + std::to_string(static_cast<int>(1 / fractions[k])),
               runs[k].max_drift,
               bounds[k]);
  // The dynamics is chaotic (each run follows its own trajectory), so the
  // decrease is checked over the whole range: h / 8 must gain >= 10x
  // (second order would give 64x; measured about 28x).
  check.truth("error decreases monotonically with h",
              runs[1].max_drift < runs[0].max_drift
                && runs[2].max_drift < runs[1].max_drift
                && runs[3].max_drift < runs[2].max_drift);
  check.less("error(h/8) / error(h)",
             runs[3].max_drift / runs[0].max_drift,
             0.1);
  return check.result();
}
