// Same result whatever the order particles are stored in: three systems
// with the same 24 particles (same ids) added in id order, in reverse order,
// and in a shuffled order that is reshuffled between fluid steps, with all
// force models, a drag-like hydrodynamic force, the membrane, and the feed,
// must agree bit for bit after 150 fluid steps (interactions are summed in
// id order; the contact history is keyed by the pair of ids).
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

using namespace permeate::dem;

namespace
{
  std::vector<Particle<2>>
  initial_particles()
  {
    std::mt19937_64          rng(11);
    auto                     u = [&]() { return (rng() >> 11) * 0x1.0p-53; };
    std::vector<Particle<2>> list;
    const double             r = 0.5e-6;
    while (list.size() < 24)
    {
      Particle<2> q;
      q.id       = list.size() + 1;
      q.radius   = r * (0.8 + 0.4 * u());
      q.position = Vector<2>(1.6e-6 + 3.8e-6 * u(), 0.6e-6 + 4.8e-6 * u());
      if (list.size() >= 12) // half of them in the pore
        q.position = Vector<2>(6e-6 + 9e-6 * u(), 2.1e-6 + 1.8e-6 * u());
      bool free = true;
      for (const auto &o : list)
        free = free
               && (o.position - q.position).norm()
                    > o.radius + q.radius - 0.002e-6; // a few overlap
      if (!free)
        continue;
      q.velocity            = Vector<2>(1.0 + 0.5 * u(), 0.4 * (u() - 0.5));
      q.angular_velocity(0) = 1e6 * (u() - 0.5);
      list.push_back(q);
    }
    return list;
  }

  std::map<ParticleId, Particle<2>>
  run(const int order)
  {
    Parameters p;
    p.forces       = {"contact", "van der Waals", "double layer", "gravity"};
    p.feed.enabled = true;
    p.feed.volume_fraction = 0.15;
    MembraneGeometry<2> g;
    g.pores = {{1.5e-6, 4.5e-6}};
    ParticleSystem<2>        system(p, g);
    std::vector<Particle<2>> list = initial_particles();
    std::mt19937_64          shuffle_rng(order);
    if (order == 1)
      std::reverse(list.begin(), list.end());
    if (order == 2)
      std::shuffle(list.begin(), list.end(), shuffle_rng);
    for (const auto &q : list)
      system.add_particle(q);
    const double tau = 1050.0 * 1e-12 / (18 * 1e-3);
    for (int step = 0; step < 150; ++step)
    {
      if (order == 2 && step % 10 == 5)
        std::shuffle(system.mutable_particles().begin(),
                     system.mutable_particles().end(),
                     shuffle_rng);
      for (std::size_t k = 0; k < system.particles().size(); ++k)
      {
        const Particle<2> &q = system.particles()[k];
        AngularVector<2>   torque;
        torque(0)             = -1e-3 * q.inertia * q.angular_velocity(0) / tau;
        auto &p               = system.mutable_particles()[k];
        p.hydrodynamic_force  = q.mass * (Vector<2>(1.0, 0) - q.velocity) / tau;
        p.hydrodynamic_torque = torque;
      }
      system.advance(1.88e-8);
    }
    std::map<ParticleId, Particle<2>> by_id;
    for (const auto &q : system.particles())
      by_id[q.id] = q;
    std::printf("order %d: %zu particles, %llu fed, max overlap %.4f r\n",
                order,
                by_id.size(),
                static_cast<unsigned long long>(system.feed_statistics().n_fed),
                system.contact_statistics().max_overlap_fraction);
    return by_id;
  }
} // namespace

int
main()
{
  dem_test::Checker check;
  const auto        a = run(0), b = run(1), c = run(2);
  for (const auto *other : {&b, &c})
  {
    bool   same_ids = other->size() == a.size();
    double max_diff = 0;
    for (const auto &[id, q] : a)
    {
      const auto it = other->find(id);
      if (it == other->end())
      {
        same_ids = false;
        continue;
      }
      max_diff = std::max(
        {max_diff,
         (q.position - it->second.position).norm(),
         (q.velocity - it->second.velocity).norm(),
         std::abs(q.angular_velocity(0) - it->second.angular_velocity(0))});
    }
    const std::string what = other == &b ? "reverse order" : "shuffled order";
    check.truth(what + ": same particle ids", same_ids);
    std::printf("%s: max difference of position, velocity, spin: %.3g\n",
                what.c_str(),
                max_diff);
    check.truth(what + ": bitwise identical state", max_diff == 0.0);
  }
  return check.result();
}
