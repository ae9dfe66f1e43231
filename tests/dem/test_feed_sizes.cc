// The feed's size distributions (Particles/Feed/Size distribution, issue
// 18: a polydisperse feed), checked against the exact laws they sample.
//
// Log-normal (FeedParameters::diameter_of): ln d ~ N(mu, sigma^2) with
// mu = ln d_m - sigma^2 / 2, truncated at |ln d - mu| <= 3 sigma. For the
// truncated normal (Johnson, Kotz & Balakrishnan 1994, Continuous
// Univariate Distributions I, sec. 10.1) the mean of ln d is mu, its
// standard deviation sigma sqrt(1 - 6 phi(3) / (2 Phi(3) - 1)), and the
// number mean of d is d_m [Phi(3 - sigma) - Phi(-3 - sigma)] /
// [Phi(3) - Phi(-3)] (phi, Phi: the standard normal density and
// distribution). 20 000 draws (sigma = 0.3, d_m = 1 um) must give each
// within 4 standard errors of the sample (a fixed seed: the test is
// deterministic; 4 standard errors are exceeded with probability 6e-5 for
// a seed drawn at random), and every draw inside the truncation range.
// List: diameters 0.8 and 1.2 um with number fractions 0.25 and 0.75: the
// fraction drawn of each within 4 standard errors.
// The feed itself (ParticleSystem, plain channel 21 x 6 um, no forces, as
// tests/dem/test_feed.cc, 170 us): with the log-normal sizes at phi = 0.1
// the realised feed fraction is phi within 2% (measured 8e-4; what is owed
// but not yet fed at the end is less than one particle, at most the
// largest, 2.2 times the mean area, of about 130 fed: 1.7%), the n-th fed
// particle has the n-th drawn size, and nothing overlaps.
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

using namespace permeate::dem;

namespace
{
  double
  Phi(const double x)
  {
    return 0.5 * std::erfc(-x / std::sqrt(2.0));
  }

  double
  phi_density(const double x)
  {
    return std::exp(-x * x / 2) / std::sqrt(2 * 3.14159265358979323846);
  }

  void
  check_log_normal(dem_test::Checker &check)
  {
    FeedParameters f;
    f.size_distribution    = SizeDistribution::log_normal;
    f.diameter_spread      = 0.3;
    const double       d_m = 1e-6, s = f.diameter_spread;
    const double       mu     = std::log(d_m) - s * s / 2;
    const unsigned int N      = 20000;
    double             sum_ln = 0, sum_ln2 = 0, sum_d = 0;
    bool               inside = true;
    const auto         range  = f.diameter_range(d_m);
    for (unsigned int n = 0; n < N; ++n)
    {
      const double d = f.diameter_of(n, d_m);
      inside         = inside && d >= range.first && d <= range.second;
      sum_ln += std::log(d);
      sum_ln2 += std::log(d) * std::log(d);
      sum_d += d;
    }
    const double mean_ln      = sum_ln / N;
    const double sd_ln        = std::sqrt(sum_ln2 / N - mean_ln * mean_ln);
    const double mean_d       = sum_d / N;
    const double z            = 2 * Phi(3) - 1;
    const double sd_exact     = s * std::sqrt(1 - 6 * phi_density(3) / z);
    const double mean_d_exact = d_m * (Phi(3 - s) - Phi(-3 - s)) / z;
    const double se_d = d_m * std::sqrt(std::exp(s * s) - 1) / std::sqrt(N);
    std::printf("log-normal, sigma = %.2f, %u draws: mean ln d - mu = %.3g "
                "(4 SE %.3g), sd ln d %.5f (exact %.5f), mean d %.6g m "
                "(exact %.6g m)\n",
                s,
                N,
                mean_ln - mu,
                4 * s / std::sqrt(N),
                sd_ln,
                sd_exact,
                mean_d,
                mean_d_exact);
    check.truth("log-normal: every diameter in the truncation range", inside);
    check.near("log-normal: mean of ln d = mu (4 standard errors)",
               mean_ln,
               mu,
               4 * s / std::sqrt(N));
    check.near("log-normal: sd of ln d, the truncated normal's "
               "(4 standard errors)",
               sd_ln,
               sd_exact,
               4 * s / std::sqrt(2.0 * N));
    check.near("log-normal: number mean of d (4 standard errors)",
               mean_d,
               mean_d_exact,
               4 * se_d);
    check.truth("log-normal: the same n gives the same size",
                f.diameter_of(17, d_m) == f.diameter_of(17, d_m));
  }

  void
  check_list(dem_test::Checker &check)
  {
    FeedParameters f;
    f.size_distribution = SizeDistribution::list;
    f.diameters         = {0.8e-6, 1.2e-6};
    f.number_fractions  = {0.25, 0.75};
    f.validate();
    const unsigned int         N = 20000;
    std::map<double, unsigned> count;
    for (unsigned int n = 0; n < N; ++n)
      ++count[f.diameter_of(n, 1e-6)];
    const double fraction = static_cast<double>(count[0.8e-6]) / N;
    std::printf("list: %u draws, fraction of 0.8 um %.5f, of 1.2 um %.5f, "
                "other sizes %zu\n",
                N,
                fraction,
                static_cast<double>(count[1.2e-6]) / N,
                count.size() - 2);
    check.truth("list: only the listed sizes", count.size() == 2);
    check.near("list: number fraction of 0.8 um (4 standard errors)",
               fraction,
               0.25,
               4 * std::sqrt(0.25 * 0.75 / N));
  }

  void
  check_feed(dem_test::Checker &check)
  {
    Parameters p;
    p.forces                 = {};
    p.feed.enabled           = true;
    p.feed.volume_fraction   = 0.10;
    p.feed.size_distribution = SizeDistribution::log_normal;
    p.feed.diameter_spread   = 0.3;
    MembraneGeometry<2> g;
    g.has_membrane = false;
    ParticleSystem<2>            system(p, g);
    const double                 dt      = 1.88e-8;
    double                       min_gap = 1e9;
    bool                         sizes   = true;
    std::map<ParticleId, double> radius_of;
    for (int step = 0; step < static_cast<int>(170e-6 / dt); ++step)
    {
      system.advance(dt);
      const auto &P = system.particles();
      for (const auto &q : P)
        radius_of.emplace(q.id, q.radius);
      if (step % 50 == 0)
        for (std::size_t a = 0; a < P.size(); ++a)
        {
          min_gap = std::min(min_gap,
                             system.walls().min_distance(P[a].position)
                               - P[a].radius);
          for (std::size_t b = a + 1; b < P.size(); ++b)
            min_gap = std::min(min_gap,
                               (P[a].position - P[b].position).norm()
                                 - P[a].radius - P[b].radius);
        }
    }
    // Ids are given in the order of feeding, from 1.
    std::uint64_t n = 0;
    for (const auto &[id, r] : radius_of)
      sizes = sizes && 2 * r == p.feed.diameter_of(n++, 1e-6);
    const FeedStatistics s = system.feed_statistics();
    std::printf("log-normal feed, phi = 0.1: realised fraction %.5f, fed "
                "%llu, min gap %.3g m\n",
                s.realised_fraction,
                static_cast<unsigned long long>(s.n_fed),
                min_gap);
    check.close("log-normal feed: realised feed fraction",
                s.realised_fraction,
                0.10,
                0.02);
    check.truth("log-normal feed: the n-th fed particle has the n-th size",
                sizes && n == s.n_fed);
    check.truth("log-normal feed: no overlaps", min_gap >= 0);
  }
} // namespace

int
main()
{
  dem_test::Checker check;
  check_log_normal(check);
  check_list(check);
  check_feed(check);
  return check.result();
}
