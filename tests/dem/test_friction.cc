// Friction and rotation (Coulomb slider of the Voigt model, paper eqs
// 19-20), checked against rigid-body mechanics:
//  * sliding to rolling: a disk (sphere) launched without spin on a wall
//    under a normal load ends rolling at v = v0 / (1 + I / (m r^2)), i.e.
//    2/3 v0 for a disk and 5/7 v0 for a sphere, with omega r = -v;
//  * oblique impacts on a wall at constant speed and varying angle (Chung &
//    Ooi 2011, test 6 type): in gross sliding (tan(theta) > mu (1 + e)
//    (1 + m r^2 / I)) the impulse theory gives v_t' = v_t - mu (1 + e) v_n
//    and omega' = -mu (1 + e) v_n m r / I;
//  * impacts with spin and no tangential velocity (Chung & Ooi test 7
//    type): v_t' = -mu (1 + e) v_n sign(omega0), omega' = omega0 - mu (1 + e)
//    v_n m r / I sign(omega0);
//  * sticking regime (small angle): no energy is created.
// Paper's material (E = 3.83 GPa), mu = 0.1, elastic normal (zeta = 0,
// e = 1) for the impacts; the paper's zeta = 1 for the rolling test.
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace permeate::dem;

namespace
{
  template <int dim>
  Vector<dim>
  vec(const double x, const double y)
  {
    Vector<dim> v = Vector<dim>::Zero();
    v(0)          = x;
    v(1)          = y;
    return v;
  }

  template <int dim>
  double
  spin(const Particle<dim> &p)
  {
    // Rotation about the axis normal to the x-y plane (z).
    return dim == 2 ? p.angular_velocity(0)
                    : p.angular_velocity(p.angular_velocity.size() - 1);
  }

  template <int dim>
  ParticleSystem<dim>
  make_system(const double zeta, const double fraction = 0.05)
  {
    Parameters p;
    p.integrator.contact_time_fraction = fraction;
    p.contact.damping_ratio            = zeta;
    p.contact.friction_coefficient     = 0.1;
    MembraneGeometry<dim> g;
    g.has_membrane = false;
    g.lengths.setConstant(2e-3); // far lateral walls except y = 0
    return ParticleSystem<dim>(p, g);
  }

  template <int dim>
  void
  rolling(dem_test::Checker &check)
  {
    ParticleSystem<dim> system = make_system<dim>(1.0);
    const double        r = 0.5e-6, v0 = 0.01, load = 1e5; // m/s^2
    Particle<dim>       q;
    q.radius = r;
    q.set_mass_from_density();
    // Resting on y = 0 with the static overlap of the load.
    const double K
      = 2 * 3.83e9 / (3 * (1 - 0.34 * 0.34)) * (dim == 2 ? 1.0 : 1e-6);
    q.position           = vec<dim>(1e-3, r - q.mass * load / K);
    q.position(dim - 1)  = dim == 3 ? 1e-3 : q.position(dim - 1);
    q.position(1)        = r - q.mass * load / K;
    q.velocity           = vec<dim>(v0, 0);
    q.hydrodynamic_force = vec<dim>(0, -q.mass * load);
    system.add_particle(q);
    // Sliding lasts v0 / (3 mu g) ~ 3.3e-7 s (disk); run 1e-6 s.
    for (int s = 0; s < 100; ++s)
      system.advance(1e-8);
    const Particle<dim> &P        = system.particles()[0];
    const double         expected = v0 / (1 + P.inertia / (P.mass * r * r));
    check.close(std::to_string(dim) + "D rolling speed v0/(1 + I/(m r^2))",
                P.velocity(0),
                expected,
                0.005);
    check.close(std::to_string(dim) + "D rolling: omega r = -v",
                spin<dim>(P) * r,
                -P.velocity(0),
                0.005);
    check.less(std::to_string(dim) + "D rolling: vertical speed [m/s]",
               std::abs(P.velocity(1)),
               1e-4 * v0);
  }

  template <int dim>
  void
  impact(dem_test::Checker &check,
         const double       v_t,
         const double       omega0_r,
         const bool         expect_sliding,
         const double       fraction = 0.05)
  {
    ParticleSystem<dim> system = make_system<dim>(0.0, fraction);
    const double        r = 0.5e-6, v_n = 1.0, mu = 0.1, e = 1.0;
    Particle<dim>       q;
    q.radius   = r;
    q.position = vec<dim>(1e-3, r + 0.002e-6);
    if (dim == 3)
      q.position(2) = 1e-3;
    q.velocity                                        = vec<dim>(v_t, -v_n);
    q.angular_velocity(q.angular_velocity.size() - 1) = omega0_r / r;
    system.add_particle(q);
    const double E0 = system.kinetic_energy();
    for (int s = 0; s < 10; ++s)
      system.advance(1e-9); // contact lasts ~ 1.7e-9 s
    const Particle<dim> &P   = system.particles()[0];
    const double         mrI = P.mass * r * r / P.inertia;
    char                 what[128];
    std::snprintf(what,
                  sizeof(what),
                  "%dD impact v_t/v_n = %g, omega0 r/v_n = %g, h = t_c/%g",
                  dim,
                  v_t / v_n,
                  omega0_r / v_n,
                  1 / fraction);
    check.close(std::string(what) + ": normal restitution",
                P.velocity(1) / v_n,
                e,
                0.01);
    if (expect_sliding)
    {
      // Gross sliding: friction opposes the contact-point slip velocity
      // v_t + omega r throughout the contact.
      const double slip = v_t + omega0_r;
      const double sign = slip > 0 ? 1.0 : -1.0;
      const double dv   = mu * (1 + e) * v_n * sign;
      const double v_t1 = v_t - dv;
      const double w_r1 = omega0_r - dv * mrI;
      check.near(std::string(what) + ": v_t' [m/s] (impulse theory)",
                 P.velocity(0),
                 v_t1,
                 0.01 * mu * (1 + e) * v_n);
      check.near(std::string(what) + ": omega' r [m/s] (impulse theory)",
                 spin<dim>(P) * r,
                 w_r1,
                 0.01 * mu * (1 + e) * v_n * mrI);
    }
    std::printf("%s: kinetic energy after / before = %.9f\n",
                what,
                system.kinetic_energy() / E0);
    // Velocity Verlet errs by O(h) in the sticking (tangential spring)
    // phase: a little energy may appear at the default sub-step.
    check.less(std::string(what) + ": energy created / E0",
               system.kinetic_energy() / E0 - 1,
               fraction > 0.02 ? 0.01 : 0.0);
  }
} // namespace

int
main()
{
  dem_test::Checker check;
  rolling<2>(check);
  rolling<3>(check);
  // Gross sliding needs tan(theta) > mu (1 + e)(1 + m r^2 / I): 0.6 (disk),
  // 0.7 (sphere).
  for (const double tan_theta : {1.0, 2.0, 5.0, 10.0})
  {
    impact<2>(check, tan_theta, 0.0, true);
    impact<3>(check, tan_theta, 0.0, true);
  }
  for (const double w : {-5.0, 2.0, 5.0})
  {
    impact<2>(check, 0.0, w, true);
    impact<3>(check, 0.0, w, true);
  }
  // Sticking regime: checked for energy only (no rigid-body solution).
  for (const double fraction : {0.05, 0.01})
  {
    impact<2>(check, 0.1, 0.0, false, fraction);
    impact<3>(check, 0.1, 0.0, false, fraction);
  }
  return check.result();
}
