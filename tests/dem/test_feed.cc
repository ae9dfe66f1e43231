// Feed at a volume (area) fraction: particles enter with centres at
// x = 1.0 um (paper) with the inflow velocity U = 1 m/s at the rate
// phi U Ly / (pi r^2), at random non-overlapping lateral positions, and
// leave at the outlet. For phi = 0.05, 0.10, 0.15 the area fraction in a
// window x in [3, 18] um, averaged over 150 us after a 20 us filling time,
// must equal phi within 3 %, as must the realised feed fraction reported.
// Plain channel 21 x 6 um, no force model (particles keep velocity U, as
// in a uniform flow). Also: no overlaps, reproducible with the seed.
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace permeate::dem;

namespace
{
  struct FeedRun
  {
    double        window_fraction;
    double        realised;
    double        min_gap;
    std::uint64_t fed, removed;
    double        first_y;
  };

  FeedRun
  run(const double phi, const std::uint64_t seed)
  {
    Parameters p;
    p.forces               = {};
    p.feed.enabled         = true;
    p.feed.volume_fraction = phi;
    p.feed.seed            = seed;
    MembraneGeometry<2> g;
    g.has_membrane = false;
    ParticleSystem<2> system(p, g);
    const double      dt = 1.88e-8, r = 0.5e-6;
    const double      x0 = 3e-6, x1 = 18e-6;
    double            area    = 0;
    long              samples = 0;
    double            min_gap = 1e9;
    const int         fill    = static_cast<int>(20e-6 / dt);
    const int         n       = fill + static_cast<int>(150e-6 / dt);
    for (int step = 0; step < n; ++step)
    {
      system.advance(dt);
      if (step < fill)
        continue;
      int inside = 0;
      for (const auto &q : system.particles())
        inside += q.position(0) >= x0 && q.position(0) < x1;
      area += inside * 3.14159265358979323846 * r * r;
      ++samples;
      if (step % 50 == 0)
      {
        const auto &P = system.particles();
        for (std::size_t a = 0; a < P.size(); ++a)
        {
          min_gap
            = std::min(min_gap, system.walls().min_distance(P[a].position) - r);
          for (std::size_t b = a + 1; b < P.size(); ++b)
            min_gap = std::min(min_gap,
                               (P[a].position - P[b].position).norm() - 2 * r);
        }
      }
    }
    const FeedStatistics s = system.feed_statistics();
    FeedRun              out;
    out.window_fraction = area / samples / ((x1 - x0) * g.lengths(1));
    out.realised        = s.realised_fraction;
    out.min_gap         = min_gap;
    out.fed             = s.n_fed;
    out.removed         = s.n_removed_outlet;
    out.first_y
      = system.particles().empty() ? 0 : system.particles()[0].position(1);
    std::printf("%s", system.summary().c_str());
    return out;
  }
} // namespace

int
main()
{
  dem_test::Checker check;
  for (const double phi : {0.05, 0.10, 0.15})
  {
    const FeedRun     f    = run(phi, 20130225);
    const std::string what = "phi = " + std::to_string(phi);
    std::printf("%s: window fraction %.5f, realised feed fraction %.5f, "
                "fed %llu, removed at outlet %llu, min gap %.3g m\n",
                what.c_str(),
                f.window_fraction,
                f.realised,
                static_cast<unsigned long long>(f.fed),
                static_cast<unsigned long long>(f.removed),
                f.min_gap);
    check.close(what + ": window area fraction", f.window_fraction, phi, 0.03);
    check.close(what + ": realised feed fraction", f.realised, phi, 0.03);
    check.truth(what + ": no overlaps", f.min_gap >= 0);
    check.truth(what + ": particles leave at the outlet", f.removed > 0);
  }
  // 3D: volume fraction in a 21 x 6 x 6 um channel (walls in y and z).
  {
    Parameters p;
    p.forces               = {};
    p.feed.enabled         = true;
    p.feed.volume_fraction = 0.10;
    MembraneGeometry<3> g;
    g.has_membrane = false;
    ParticleSystem<3> system(p, g);
    const double      dt = 1.88e-8, r = 0.5e-6, x0 = 3e-6, x1 = 18e-6;
    double            volume  = 0;
    long              samples = 0;
    const int         fill    = static_cast<int>(20e-6 / dt);
    for (int step = 0; step < fill + static_cast<int>(50e-6 / dt); ++step)
    {
      system.advance(dt);
      if (step < fill)
        continue;
      for (const auto &q : system.particles())
        if (q.position(0) >= x0 && q.position(0) < x1)
          volume += 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
      ++samples;
    }
    const double window
      = volume / samples / ((x1 - x0) * g.lengths(1) * g.lengths(2));
    std::printf("3D phi = 0.1: window fraction %.5f, realised %.5f, fed %llu\n",
                window,
                system.feed_statistics().realised_fraction,
                static_cast<unsigned long long>(
                  system.feed_statistics().n_fed));
    check.close("3D phi = 0.1: window volume fraction", window, 0.10, 0.03);
    check.close("3D phi = 0.1: realised feed fraction",
                system.feed_statistics().realised_fraction,
                0.10,
                0.03);
  }
  const FeedRun a = run(0.05, 1), b = run(0.05, 1), c = run(0.05, 2);
  check.truth("same seed, same feed", a.first_y == b.first_y && a.fed == b.fed);
  check.truth("other seed, other positions", a.first_y != c.first_y);
  return check.result();
}
