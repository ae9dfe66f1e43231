// DEM cost per particle per sub-step in a dense packing, 1e2 to 1e5
// particles (2D disks, d = 1 um, the paper's material). The packing is
// hexagonal with a 0.1 % overlap between neighbours and random velocities of
// 0.1 m/s, so every particle has six active contacts; lateral boundaries are
// periodic and the ends are walls. The timed loop is ParticleSystem::substeps
// (force evaluation, integration, neighbour-list rebuilds when needed).
//
// Usage: benchmark_dem [max_particles]   (default 100000)
#include <permeate/dem/particle_system.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

using namespace permeate::dem;

namespace
{
  struct Result
  {
    std::size_t n;
    double      seconds_per_substep;      // CPU time of this thread
    double      wall_seconds_per_substep; // wall-clock time
    std::size_t pairs;
    double      rebuilds;
  };

  Result
  run(const std::size_t n_target, const std::vector<std::string> &forces)
  {
    const double d   = 1e-6;
    const double a   = 0.999 * d; // lattice spacing: 0.1 % overlap
    const double row = a * std::sqrt(3.0) / 2;
    std::size_t  ny  = 2
                     * std::max<std::size_t>(
                       1, static_cast<std::size_t>(std::sqrt(n_target / 2.0)));
    std::size_t nx = std::max<std::size_t>(2, n_target / ny);
    Parameters  p;
    p.forces = forces;
    MembraneGeometry<2> g;
    g.has_membrane = false;
    g.lateral      = LateralBoundary::periodic;
    g.end_walls    = true;
    g.lengths      = Vector<2>((nx + 0.5) * a + 0.5 * d, ny * row);
    ParticleSystem<2> system(p, g);
    std::mt19937_64   rng(1);
    auto              u = [&]() { return (rng() >> 11) * 0x1.0p-53; };
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
      {
        Particle<2> q;
        q.radius = 0.5 * d;
        q.position
          = Vector<2>(0.5 * d + (i + 0.5 * (j % 2)) * a, (j + 0.5) * row);
        const double phi = 6.283185307179586 * u();
        q.velocity       = 0.1 * Vector<2>(std::cos(phi), std::sin(phi));
        system.add_particle(q);
      }
    const std::size_t n = system.particles().size();
    const double      h = system.update_substep_info().contact_substep;
    system.substeps(h, 5); // warm-up: lists, buffers
    const std::uint64_t rebuilds0 = system.contact_statistics().rebuilds;
    const std::uint64_t k
      = std::max<std::uint64_t>(20, static_cast<std::uint64_t>(4e6 / n));
    // CPU time of this thread (insensitive to other processes sharing the
    // core) and wall-clock time.
    auto cpu_now = []()
    {
      timespec t;
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
      return t.tv_sec + 1e-9 * t.tv_nsec;
    };
    const double cpu_start = cpu_now();
    const auto   start     = std::chrono::steady_clock::now();
    system.substeps(h, k);
    const auto   stop = std::chrono::steady_clock::now();
    const double cpu  = (cpu_now() - cpu_start) / k;
    const double wall = std::chrono::duration<double>(stop - start).count() / k;
    return {n,
            cpu,
            wall,
            system.contact_statistics().listed_pairs,
            static_cast<double>(system.contact_statistics().rebuilds
                                - rebuilds0)
              / k};
  }
} // namespace

int
main(int argc, char **argv)
{
  const std::size_t max_n
    = argc > 1 ? static_cast<std::size_t>(std::atof(argv[1])) : 100000;
  const std::vector<std::vector<std::string>> model_sets
    = {{"contact"}, {"contact", "van der Waals", "double layer"}};
  std::printf("DEM benchmark: dense hexagonal packing (6 contacts per "
              "particle), 2D, one core; per-particle cost from CPU time\n");
  for (const auto &forces : model_sets)
  {
    std::string names;
    for (const auto &f : forces)
      names += (names.empty() ? "" : ", ") + f;
    std::printf("\nforces: %s\n", names.c_str());
    std::printf("%10s %14s %14s %18s %12s %14s\n",
                "particles",
                "CPU ms/step",
                "wall ms/step",
                "ns/particle/step",
                "listed pairs",
                "rebuilds/step");
    for (std::size_t n = 100; n <= max_n; n *= 10)
    {
      const Result r = run(n, forces);
      std::printf("%10zu %14.4f %14.4f %18.1f %12zu %14.4f\n",
                  r.n,
                  1e3 * r.seconds_per_substep,
                  1e3 * r.wall_seconds_per_substep,
                  1e9 * r.seconds_per_substep / r.n,
                  r.pairs,
                  r.rebuilds);
      if (forces.size() == 1 && n == 10000)
        std::printf("           target: 1e4 particles < 5 ms (CPU) per "
                    "sub-step: %s\n",
                    r.seconds_per_substep < 5e-3 ? "met" : "NOT met");
    }
  }
  return 0;
}
