// Energy conservation in 3D: 250 spheres in a closed
// 10 um box, no dashpot, no friction, random velocities of 1 m/s, E lowered
// to 3.83 MPa as in dem.energy. The relative energy error must stay below
// 2e-3 at h = t_c/20 and, as in dem.energy (chaotic trajectories, so the
// decrease is checked over the whole range), decrease monotonically over
// t_c/20, /40, /80, /160 and by at least 10x from t_c/20 to t_c/160.
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using namespace permeate::dem;

namespace
{
  double
  run(const double fraction, double &contacts)
  {
    Parameters p;
    p.material.youngs_modulus          = 3.83e6;
    p.contact.damping_ratio            = 0.0;
    p.contact.friction_coefficient     = 0.0;
    p.integrator.contact_time_fraction = fraction;
    MembraneGeometry<3> g;
    g.has_membrane = false;
    g.end_walls    = true;
    g.lengths      = Vector<3>(10e-6, 10e-6, 10e-6);
    ParticleSystem<3> system(p, g);
    std::mt19937_64   rng(5);
    auto              u = [&]() { return (rng() >> 11) * 0x1.0p-53; };
    const double      r = 0.5e-6;
    while (system.particles().size() < 250)
    {
      Vector<3> x;
      for (int k = 0; k < 3; ++k)
        x(k) = r + 1e-8 + (10e-6 - 2 * r - 2e-8) * u();
      bool free = true;
      for (const auto &q : system.particles())
        free = free && (q.position - x).norm() > 2 * r + 1e-8;
      if (!free)
        continue;
      Particle<3> q;
      q.radius   = r;
      q.position = x;
      Vector<3> v(u() - 0.5, u() - 0.5, u() - 0.5);
      q.velocity = v / v.norm();
      system.add_particle(q);
    }
    const double E0    = system.kinetic_energy();
    double       drift = 0.0;
    for (int step = 0; step < 200; ++step)
    {
      system.advance(1e-7);
      drift = std::max(drift,
                       std::abs(system.kinetic_energy()
                                + system.potential_energy() - E0)
                         / E0);
    }
    contacts = static_cast<double>(system.contact_statistics().contact_onsets);
    return drift;
  }
} // namespace

int
main()
{
  dem_test::Checker check;
  double            contacts[4];
  const double      fractions[] = {0.05, 0.025, 0.0125, 0.00625};
  double            drift[4];
  for (int k = 0; k < 4; ++k)
  {
    drift[k] = run(fractions[k], contacts[k]);
    std::printf("3D, h = t_c/%g: %g contacts, max |dE|/E0 = %.3e\n",
                1 / fractions[k],
                contacts[k],
                drift[k]);
  }
  check.truth("more than 1000 contacts", contacts[0] > 1000);
  check.less("max relative energy error, h = t_c/20", drift[0], 2e-3);
  check.truth("error decreases monotonically with h",
              drift[1] < drift[0] && drift[2] < drift[1]
                && drift[3] < drift[2]);
  check.less("error(h/8) / error(h)", drift[3] / drift[0], 0.1);
  return check.result();
}
