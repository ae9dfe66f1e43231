// Linear spring-dashpot restitution and contact duration (benchmarks.md,
// "DEM"): for damping ratio zeta the coefficient of restitution is
// e = exp(-pi zeta / sqrt(1 - zeta^2)) and the contact lasts
// t_c = pi / (sqrt(K / m*) sqrt(1 - zeta^2)). Checked for zeta = 0.05, 0.2,
// 0.5, for a pair of equal particles (normal impact, Chung & Ooi 2011 test 1
// and 3) and for a particle on a wall (test 2), in 2D and 3D.
//
// The dashpot force jumps at the start and end of a contact, so velocity
// Verlet makes an O(h) error that depends on where in a sub-step the contact
// begins. Each case is therefore run for 8 onset phases, and the largest
// error is checked: at the default sub-step (t_c/20), at t_c/100 and at
// t_c/400, against bounds that shrink with the sub-step.
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>

using namespace permeate::dem;

namespace
{
  struct Impact
  {
    double restitution;
    double duration;
    double max_overlap;
  };

  template <int dim>
  Impact
  impact(const double zeta,
         const bool   wall,
         const double fraction,
         const double phase,
         const bool   paper_pair_damping = false)
  {
    Parameters p;
    p.contact.paper_pair_damping       = paper_pair_damping;
    p.contact.damping_ratio            = zeta;
    p.contact.friction_coefficient     = 0.0;
    p.integrator.contact_time_fraction = fraction;
    MembraneGeometry<dim> g;
    g.has_membrane = false;
    g.lateral      = LateralBoundary::slip_wall;
    g.lengths.setConstant(20e-6);
    ParticleSystem<dim> system(p, g);
    const double        r = 0.5e-6, v = 1.0;
    Particle<dim>       a;
    a.radius = r;
    a.position.setConstant(10e-6);
    system.add_particle(a);
    if (!wall)
    {
      a.position(0) += 5e-6;
      system.add_particle(a);
    }
    // The sub-step follows from the particles present.
    const double h = system.update_substep_info().contact_substep;
    // Initial gap: contact begins at fraction `phase` of the third sub-step.
    const double gap0 = (2.0 + phase) * h * v;
    auto        &P    = system.mutable_particles();
    if (wall)
    {
      P[0].position(1) = r + gap0;
      P[0].velocity(1) = -v;
    }
    else
    {
      P[0].position(0) = 10e-6 - r - 0.5 * gap0;
      P[0].velocity(0) = v;
      P[1].position(0) = 10e-6 + r + 0.5 * gap0;
      P[1].velocity(0) = -v;
    }
    auto gap = [&]()
    {
      if (wall)
        return P[0].position(1) - r;
      return (P[1].position - P[0].position).norm() - 2 * r;
    };
    double t = 0, t_start = -1, t_end = -1, g_old = gap();
    for (int s = 0; s < 100000 && t_end < 0; ++s)
    {
      system.substeps(h, 1);
      t += h;
      const double g_new = gap();
      // Linear interpolation of the instants the gap changes sign.
      if (g_old >= 0 && g_new < 0)
        t_start = t - h * g_new / (g_new - g_old);
      if (g_old < 0 && g_new >= 0 && t_start >= 0)
        t_end = t - h * g_new / (g_new - g_old);
      g_old = g_new;
    }
    Impact result;
    if (wall)
      result.restitution = P[0].velocity(1) / v;
    else
      result.restitution = (P[1].velocity(0) - P[0].velocity(0)) / (2 * v);
    result.duration    = t_end - t_start;
    result.max_overlap = system.contact_statistics().max_overlap_fraction;
    return result;
  }
} // namespace

template <int dim>
Impact
worst_case(const double zeta,
           const bool   wall,
           const double fraction,
           const double e_exact,
           const double t_exact)
{
  Impact worst{0, 0, 0};
  for (int k = 0; k < 8; ++k)
  {
    const Impact i = impact<dim>(zeta, wall, fraction, k / 8.0);
    worst.restitution
      = std::max(worst.restitution, std::abs(i.restitution - e_exact));
    worst.duration
      = std::max(worst.duration, std::abs(i.duration - t_exact) / t_exact);
    worst.max_overlap = std::max(worst.max_overlap, i.max_overlap);
  }
  return worst;
}

int
main()
{
  dem_test::Checker check;
  const double      pi = 3.14159265358979323846;
  const double      E = 3.83e9, nu = 0.34, rho = 1050.0, r = 0.5e-6;
  const double      b             = 1e-6; // depth (2D)
  const double      zetas[]       = {0.05, 0.2, 0.5};
  const double      e_published[] = {0.854468, 0.526621, 0.163034};

  for (int z = 0; z < 3; ++z)
  {
    const double zeta    = zetas[z];
    const double e_exact = std::exp(-pi * zeta / std::sqrt(1 - zeta * zeta));
    char         zeta_text[32];
    std::snprintf(zeta_text, sizeof(zeta_text), "zeta=%.2f", zeta);
    check.close(std::string("formula e(") + zeta_text + ") vs benchmarks.md",
                e_exact,
                e_published[z],
                1e-5);
    for (const bool wall : {false, true})
      for (const int dim : {2, 3})
      {
        // 2D per unit depth: K = 2 b E / (3 (1 - nu^2)) / b [N/m^2],
        // m = rho pi r^2 [kg/m]. 3D: K = 2 b E / (3 (1 - nu^2)) [N/m],
        // m = rho 4/3 pi r^3. m* = m/2 for a pair, m at a wall.
        const double K = 2 * b * E / (3 * (1 - nu * nu)) / (dim == 2 ? b : 1);
        const double m
          = dim == 2 ? rho * pi * r * r : rho * 4.0 / 3.0 * pi * r * r * r;
        const double ms = wall ? m : 0.5 * m;
        const double tc = pi / (std::sqrt(K / ms) * std::sqrt(1 - zeta * zeta));
        const std::string what
          = std::to_string(dim) + "D " + (wall ? "wall " : "pair ") + zeta_text;
        const Impact coarse = dim == 2
                                ? worst_case<2>(zeta, wall, 0.05, e_exact, tc)
                                : worst_case<3>(zeta, wall, 0.05, e_exact, tc);
        const Impact fine   = dim == 2
                                ? worst_case<2>(zeta, wall, 0.01, e_exact, tc)
                                : worst_case<3>(zeta, wall, 0.01, e_exact, tc);
        const Impact finest
          = dim == 2 ? worst_case<2>(zeta, wall, 0.0025, e_exact, tc)
                     : worst_case<3>(zeta, wall, 0.0025, e_exact, tc);
        std::printf("%s: e_exact %.6f, t_c %.4e s; worst |e - e_exact| "
                    "%.4f, %.4f, %.4f (h = t_c0/20, /100, /400); worst "
                    "relative t_c error %.4f, %.4f, %.4f; max overlap "
                    "%.2e r\n",
                    what.c_str(),
                    e_exact,
                    tc,
                    coarse.restitution,
                    fine.restitution,
                    finest.restitution,
                    coarse.duration,
                    fine.duration,
                    finest.duration,
                    coarse.max_overlap);
        check.less("restitution error, h = t_c0/20, " + what,
                   coarse.restitution,
                   0.035);
        check.less("restitution error, h = t_c0/100, " + what,
                   fine.restitution,
                   0.006);
        check.less("contact duration relative error, h = t_c0/20, " + what,
                   coarse.duration,
                   0.05);
        check.less("contact duration relative error, h = t_c0/100, " + what,
                   fine.duration,
                   0.01);
        check.less("restitution error, h = t_c0/400, " + what,
                   finest.restitution,
                   0.0025);
        // The restitution error oscillates with the sub-step (resonance
        // of t_c / h); the duration error decreases monotonically.
        check.truth("duration error shrinks, h = t_c0/20 > /100 > /400, "
                      + what,
                    finest.duration < fine.duration
                      && fine.duration < coarse.duration);
      }
  }
  // Eq 18 with the particle mass (paper_pair_damping): a pair with
  // zeta / sqrt(2) behaves as zeta with the effective mass; walls are
  // unchanged.
  for (const double zeta : {0.2, 0.5})
  {
    const double e_exact = std::exp(-pi * zeta / std::sqrt(1 - zeta * zeta));
    const double e_pair
      = impact<2>(zeta / std::sqrt(2.0), false, 0.01, 0.5, true).restitution;
    const double e_wall = impact<2>(zeta, true, 0.01, 0.5, true).restitution;
    check.near("paper pair damping, pair with zeta/sqrt(2) = "
                 + std::to_string(zeta / std::sqrt(2.0)),
               e_pair,
               e_exact,
               0.006);
    check.near("paper pair damping, wall with zeta = " + std::to_string(zeta),
               e_wall,
               e_exact,
               0.006);
  }
  return check.result();
}
