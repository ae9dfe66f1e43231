// Stiff contacts at the paper's scales: E = 3.83 GPa, d = 1 um, fluid step
// 1.88e-8 s (about 16 contact durations). 10 particles in front of the
// membrane and 6 in its pore (2 um), driven by a drag-like hydrodynamic
// force towards and through the pore, jam against the face and in the pore;
// one of them first hits the face at 10 m/s. Checked over
// 300 fluid steps: stable (finite, bounded kinetic energy), no tunnelling
// (no centre ever inside the solid or closer than 2 r (1 - 1%) to another),
// overlap bounded by 1% of the radius.
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>
#include <random>

using namespace permeate::dem;

int
main()
{
  dem_test::Checker check;
  Parameters        p;
  p.forces = {"contact", "van der Waals", "double layer"};
  MembraneGeometry<2> g; // 21 x 6 um, membrane 5.5-15.5 um, pore 2-4 um
  ParticleSystem<2>   system(p, g);
  std::mt19937_64     rng(3);
  auto                u = [&]() { return (rng() >> 11) * 0x1.0p-53; };
  const double        r = 0.5e-6, U = 1.0;
  // The fast particle: 10 m/s against the face below the pore, 20 nm away.
  {
    Particle<2> q;
    q.radius   = r;
    q.position = Vector<2>(5.5e-6 - r - 0.02e-6, 1.0e-6);
    q.velocity = Vector<2>(10.0, 0.0);
    system.add_particle(q);
  }
  while (system.particles().size() < 11)
  {
    const Vector<2> x(r + 3.0e-6 * u(), r + 0.01e-6 + (5e-6 - 0.02e-6) * u());
    bool            free = true;
    for (const auto &q : system.particles())
      free = free && (q.position - x).norm() > 2 * r + 0.01e-6;
    if (!free)
      continue;
    Particle<2> q;
    q.radius   = r;
    q.position = x;
    q.velocity = Vector<2>(U, 0.2 * (u() - 0.5));
    system.add_particle(q);
  }
  for (int k = 0; k < 6; ++k)
  {
    Particle<2> q;
    q.radius   = r;
    q.position = Vector<2>((6.5 + 1.5 * k) * 1e-6, 3e-6 + 0.3e-6 * (u() - 0.5));
    q.velocity = Vector<2>(U, 0);
    system.add_particle(q);
  }
  // Drag-like hydrodynamic force m (U - v) / tau, tau = rho_p d^2 / (18 mu)
  // (Stokes relaxation time), held over each fluid step as the coupling
  // will hold it.
  const double  tau    = 1050.0 * 1e-12 / (18 * 1e-3);
  const double  dt     = 1.88e-8;
  const double  KE0    = system.kinetic_energy();
  bool          finite = true, tunnelled = false;
  double        min_pair = 1e9, min_wall = 1e9, max_ke = 0;
  double        max_fast_overlap = 0;
  std::uint64_t substeps         = 0;
  for (int step = 0; step < 300; ++step)
  {
    for (std::size_t k = 0; k < system.particles().size(); ++k)
    {
      const Particle<2> &q  = system.particles()[k];
      auto              &p  = system.mutable_particles()[k];
      p.hydrodynamic_force  = q.mass * (Vector<2>(U, 0) - q.velocity) / tau;
      p.hydrodynamic_torque = AngularVector<2>::Zero();
    }
    system.advance(dt);
    substeps += system.substep_info().n_substeps;
    if (step < 10)
      max_fast_overlap
        = std::max(max_fast_overlap,
                   system.contact_statistics().max_overlap_fraction);
    const auto &P = system.particles();
    for (std::size_t a = 0; a < P.size(); ++a)
    {
      finite = finite && P[a].position.allFinite() && P[a].velocity.allFinite();
      const double w = system.walls().min_distance(P[a].position);
      tunnelled      = tunnelled || w < 0;
      min_wall       = std::min(min_wall, w / r);
      for (std::size_t b = a + 1; b < P.size(); ++b)
        min_pair = std::min(
          min_pair,
          system.periodicity().difference(P[a].position, P[b].position).norm()
            / (2 * r));
    }
    max_ke = std::max(max_ke, system.kinetic_energy());
  }
  const SubstepInfo &info = system.substep_info();
  std::printf("%s\n", system.summary().c_str());
  std::printf("mean sub-steps per fluid step: %.1f\n", substeps / 300.0);
  std::printf(
    "particles in or past the pore at the end: %d of %zu\n",
    [&]()
    {
      int n = 0;
      for (const auto &q : system.particles())
        n += q.position(0) > 5.5e-6;
      return n;
    }(),
    system.particles().size());
  check.truth("state finite", finite);
  check.truth("no particle centre inside the solid", !tunnelled);
  check.less("max overlap / r over the run",
             system.contact_statistics().max_overlap_fraction,
             0.01);
  check.less("max overlap / r of the 10 m/s impact", max_fast_overlap, 0.02);
  check.less("1 - min centre distance / 2r", 1 - min_pair, 0.01);
  check.less("1 - min wall distance / r", 1 - min_wall, 0.01);
  check.less("max kinetic energy / initial", max_ke / KE0, 1.0 + 1e-9);
  check.truth("contact duration below the fluid step",
              info.contact_duration < dt / 10);
  check.truth("sub-cycled: more than 100 sub-steps per fluid step",
              substeps / 300.0 > 100);

  // 100 m/s head-on at a fixed particle, no drag: one fluid step would carry
  // it almost two diameters; it must bounce, not pass through. The fixed
  // particle stays put and reports the contact force.
  {
    Parameters          q;
    MembraneGeometry<2> channel;
    channel.has_membrane = false;
    ParticleSystem<2> pair(q, channel);
    Particle<2>       fixed, fast;
    fixed.radius = fast.radius = r;
    fixed.position             = Vector<2>(3e-6, 3e-6);
    fixed.motion               = MotionType::fixed;
    fast.position              = Vector<2>(3e-6 - 2 * r - 0.05e-6, 3e-6);
    fast.velocity              = Vector<2>(100.0, 0);
    pair.add_particle(fixed);
    pair.add_particle(fast);
    double max_fixed_force = 0;
    for (int step = 0; step < 3; ++step)
    {
      // Split into shorter calls only to watch the fixed particle's force.
      for (int k = 0; k < 20; ++k)
      {
        pair.advance(dt / 20);
        max_fixed_force
          = std::max(max_fixed_force, pair.particles()[0].dem_force.norm());
      }
    }
    const auto &P = pair.particles();
    std::printf("100 m/s impact: max overlap %.4f r, rebound velocity %.3f "
                "m/s, max force on the fixed particle %.3g N/m\n",
                pair.contact_statistics().max_overlap_fraction,
                P[1].velocity(0),
                max_fixed_force);
    check.truth(
      "100 m/s impact: stopped on the near side (zeta = 1), not tunnelled",
      P[1].position(0) < P[0].position(0) && P[1].velocity(0) < 0);
    check.less("100 m/s impact: max overlap / r",
               pair.contact_statistics().max_overlap_fraction,
               0.1);
    check.truth("fixed particle held", P[0].position == Vector<2>(3e-6, 3e-6));
    check.truth("fixed particle reports the contact force",
                max_fixed_force > 0);
  }
  // Displacement limit: with the coarsest contact sub-step allowed
  // (t_c / 2) a 100 m/s particle would move 0.12 r per sub-step; the limit
  // (0.05 r) must shorten the sub-steps, and the particle must stop at the
  // membrane face, not pass into it.
  {
    Parameters q;
    q.integrator.contact_time_fraction = 0.5;
    ParticleSystem<2> one(q, g);
    Particle<2>       fast;
    fast.radius   = r;
    fast.position = Vector<2>(3e-6, 1e-6);
    fast.velocity = Vector<2>(100.0, 0);
    one.add_particle(fast);
    std::uint64_t limited = 0;
    bool          inside  = false;
    for (int step = 0; step < 5; ++step)
    {
      one.advance(dt);
      limited += one.substep_info().n_displacement_limited;
      inside
        = inside || one.walls().min_distance(one.particles()[0].position) < 0;
    }
    std::printf("100 m/s at the face, h_c = t_c/2: %llu displacement-limited "
                "sub-steps, max overlap %.4f r, final x %.4g um\n",
                static_cast<unsigned long long>(limited),
                one.contact_statistics().max_overlap_fraction,
                one.particles()[0].position(0) * 1e6);
    check.truth("displacement limit shortened sub-steps", limited > 0);
    check.truth("stopped at the membrane face, centre never in the solid",
                !inside && one.particles()[0].position(0) < 5.5e-6 - 0.9 * r);
    check.less("max overlap / r",
               one.contact_statistics().max_overlap_fraction,
               0.1);
  }
  return check.result();
}
