// The Hertz option of the contact model: an elastic (zeta = 0) normal impact
// of a sphere (3D) or a disk standing for a sphere of depth b (2D, per unit
// depth) on a wall at v = 1 m/s. Hertz theory (e.g. Johnson, Contact
// Mechanics, 1985, sec. 11.4) with E* = E / (2 (1 - nu^2)) (the same
// material on both sides, as for the linear law), R* = r, m* = m:
//   max overlap  delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
//   duration     t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5)
//   restitution  e = 1.
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace permeate::dem;

template <int dim>
void
hertz(dem_test::Checker &check)
{
  Parameters p;
  p.contact.law                      = ContactLaw::hertz;
  p.contact.damping_ratio            = 0.0;
  p.contact.friction_coefficient     = 0.0;
  p.integrator.contact_time_fraction = 0.01;
  MembraneGeometry<dim> g;
  g.has_membrane = false;
  g.lengths.setConstant(20e-6);
  ParticleSystem<dim> system(p, g);
  const double        r = 0.5e-6, v = 1.0;
  Particle<dim>       q;
  q.radius = r;
  q.position.setConstant(10e-6);
  q.position(1) = r + 1e-9;
  q.velocity(1) = -v;
  system.add_particle(q);
  const double h = system.update_substep_info().contact_substep;
  double       t = 0, t0 = -1, t1 = -1, g_old = 1e-9, max_overlap = 0;
  for (int s = 0; s < 200000 && t1 < 0; ++s)
  {
    system.substeps(h, 1);
    t += h;
    const double gap = system.particles()[0].position(1) - r;
    if (g_old >= 0 && gap < 0)
      t0 = t - h * gap / (gap - g_old);
    if (g_old < 0 && gap >= 0)
      t1 = t - h * gap / (gap - g_old);
    max_overlap = std::max(max_overlap, -gap);
    g_old       = gap;
  }
  const double E_star = 3.83e9 / (2 * (1 - 0.34 * 0.34));
  // 3D: the sphere's mass. 2D: the disk stands for a cylinder of depth b,
  // whose mass rho pi r^2 b enters the same 3D law (forces per unit depth
  // are the 3D force / b).
  const double m = system.particles()[0].mass * (dim == 2 ? 1e-6 : 1.0);
  const double d_max
    = std::pow(15 * m * v * v / (16 * E_star * std::sqrt(r)), 0.4);
  const double t_c = 2.868 * std::pow(m * m / (r * E_star * E_star * v), 0.2);
  const double e   = system.particles()[0].velocity(1) / v;
  const std::string what = std::to_string(dim) + "D Hertz";
  std::printf("%s: max overlap %.5e m (theory %.5e), t_c %.5e s (theory "
              "%.5e), e %.6f\n",
              what.c_str(),
              max_overlap,
              d_max,
              t1 - t0,
              t_c,
              e);
  check.close(what + ": max overlap", max_overlap, d_max, 1e-3);
  check.close(what + ": contact duration", t1 - t0, t_c, 1e-3);
  check.close(what + ": restitution", e, 1.0, 1e-3);
}

int
main()
{
  dem_test::Checker check;
  hertz<3>(check);
  hertz<2>(check);
  return check.result();
}
