// The sub-cycled integrator of ParticleSystem (see particle_system.h).
//
// Sub-step (reported in SubstepInfo):
//   h = min( f_c t_c / max(1, sqrt(c (1 + m r^2 / I))),  f_x r_min / v_max )
// t_c = pi sqrt(m*/K_n) the undamped contact duration of the stiffest
// contact (smallest effective mass m*: half the smallest particle mass for a
// pair), f_c the contact time fraction, f_x the displacement fraction. The
// fluid step is split into equal sub-steps no longer than h.
#include <permeate/dem/force_models.h>
#include <permeate/dem/particle_system.h>

#include "wall_clock.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace permeate
{
  namespace dem
  {
    using internal::seconds_now;

    template <int dim>
    const SubstepInfo &
    ParticleSystem<dim>::update_substep_info()
    {
      double m_min             = std::numeric_limits<double>::infinity();
      double r_min             = std::numeric_limits<double>::infinity();
      double rho_min_r         = 0.0;
      double rotational_factor = 1.0;
      auto   consider          = [&](const Particle<dim> &p)
      {
        if (p.mass < m_min)
        {
          m_min     = p.mass;
          rho_min_r = p.density;
        }
        r_min = std::min(r_min, p.radius);
        rotational_factor
          = std::max(rotational_factor,
                     1.0 + p.mass * p.radius * p.radius / p.inertia);
      };
      for (const auto &p : particle_list)
        consider(p);
      if (parameters.feed.enabled)
      {
        Particle<dim> f;
        f.radius  = 0.5 * parameters.material.particle_diameter;
        f.density = parameters.material.particle_density;
        f.set_mass_from_density();
        consider(f);
      }
      substep.contact_duration = std::numeric_limits<double>::infinity();
      substep.contact_substep  = std::numeric_limits<double>::infinity();
      substep.rayleigh_time    = 0.0;
      std::ostringstream why;
      if (std::isfinite(m_min))
      {
        // Rayleigh time of the smallest particle (Lethe's check):
        // pi r sqrt(rho / G) / (0.1631 nu + 0.8766).
        const double nu = parameters.material.poisson_ratio;
        const double G  = parameters.material.youngs_modulus / (2 * (1 + nu));
        substep.rayleigh_time = constants::pi * r_min * std::sqrt(rho_min_r / G)
                                / (0.1631 * nu + 0.8766);
      }
      if (contact_model != nullptr && std::isfinite(m_min))
      {
        // Stiffest contact: smallest effective mass, m_min / 2 (pair of
        // the lightest particles; a wall contact has m* = m).
        const double m_star
          = particle_list.size() + (parameters.feed.enabled ? 2 : 0) > 1
              ? 0.5 * m_min
              : m_min;
        const auto *cm = static_cast<const ContactModel<dim> *>(contact_model);
        // Hertz contacts shorten with the impact speed: use the larger of
        // the reference speed and twice the fastest particle (head-on).
        double v_max = 0.0;
        for (const auto &p : particle_list)
          v_max = std::max(v_max, p.velocity.norm());
        const double v_impact
          = std::max(parameters.contact.hertz_reference_velocity, 2 * v_max);
        substep.contact_duration
          = cm->contact_duration(m_star, 0.5 * r_min, v_impact);
        // critical_time() divides by the tangential-rotational factor.
        const double t_crit
          = substep.contact_duration
            * cm->critical_time(m_star, 0.5 * r_min, rotational_factor)
            / cm->contact_duration(m_star, 0.5 * r_min);
        substep.contact_substep
          = parameters.integrator.contact_time_fraction * t_crit;
        why << "sub-step " << substep.contact_substep
            << " s = " << parameters.integrator.contact_time_fraction
            << " x contact duration " << substep.contact_duration
            << " s (m* = " << m_star << (dim == 2 ? " kg/m" : " kg")
            << "; tangential-rotational factor "
            << substep.contact_duration / t_crit << "); Rayleigh time "
            << substep.rayleigh_time << " s; displacement per sub-step <= "
            << parameters.integrator.max_displacement_fraction << " r_min";
      }
      else
        why << "no contact model: sub-step limited by the displacement bound "
            << parameters.integrator.max_displacement_fraction << " r_min";
      substep.justification = why.str();
      return substep;
    }

    template <int dim>
    void
    ParticleSystem<dim>::step(const double h, const bool record)
    {
      const double half  = 0.5 * h;
      const double skin2 = 0.25 * parameters.integrator.neighbour_skin
                           * parameters.integrator.neighbour_skin;
      bool   rebuild = false;
      double clock   = seconds_now();
      for (std::size_t p = 0; p < particle_list.size(); ++p)
      {
        Particle<dim> &P = particle_list[p];
        if (P.motion == MotionType::fixed)
        {
          P.velocity.setZero();
          P.angular_velocity.setZero();
          continue;
        }
        if (P.motion == MotionType::free)
        {
          P.velocity += (half / P.mass) * (P.dem_force + P.hydrodynamic_force);
          P.angular_velocity
            += (half / P.inertia) * (P.dem_torque + P.hydrodynamic_torque);
        }
        P.dem_impulse += half * P.dem_force;
        P.dem_angular_impulse += half * P.dem_torque;
        P.position += h * P.velocity;
        period.wrap(P.position);
        if (period.difference(reference_positions[p], P.position).squaredNorm()
            > skin2)
          rebuild = true;
      }
      timing_stats.integration += seconds_now() - clock;
      if (rebuild)
        rebuild_neighbours();
      compute_forces(h, record);
      clock     = seconds_now();
      double v2 = 0.0, a2 = 0.0;
      for (auto &P : particle_list)
      {
        P.dem_impulse += half * P.dem_force;
        P.dem_angular_impulse += half * P.dem_torque;
        if (P.motion == MotionType::free)
        {
          const Vector<dim> a = (P.dem_force + P.hydrodynamic_force) / P.mass;
          P.velocity += half * a;
          P.angular_velocity
            += (half / P.inertia) * (P.dem_torque + P.hydrodynamic_torque);
          a2 = std::max(a2, a.squaredNorm());
        }
        v2 = std::max(v2, P.velocity.squaredNorm());
      }
      max_speed = std::sqrt(v2);
      max_accel = std::sqrt(a2);
      timing_stats.integration += seconds_now() - clock;
    }

    namespace
    {
      template <int dim>
      void
      check_finite(const std::vector<Particle<dim>> &particle_list)
      {
        // A NaN or Inf in any particle state would make the particle vanish
        // silently (no comparison holds for NaN): stop, naming the particle
        // and the first non-finite quantity.
        for (const auto &P : particle_list)
        {
          const std::pair<const char *, bool> finite[]
            = {{"DEM force", P.dem_force.allFinite()},
               {"hydrodynamic force", P.hydrodynamic_force.allFinite()},
               {"DEM torque", P.dem_torque.allFinite()},
               {"hydrodynamic torque", P.hydrodynamic_torque.allFinite()},
               {"velocity", P.velocity.allFinite()},
               {"angular velocity", P.angular_velocity.allFinite()},
               {"position", P.position.allFinite()}};
          const char *what = nullptr;
          for (const auto &[name, ok] : finite)
            if (!ok && !what)
              what = name;
          if (what)
          {
            std::ostringstream s;
            s << std::setprecision(10) << "particle " << P.id << ": its "
              << what
              << " is not finite (NaN or Inf) after the DEM step; DEM force ("
              << P.dem_force.transpose() << ") N/m, hydrodynamic force ("
              << P.hydrodynamic_force.transpose() << ") N/m, position ("
              << P.position.transpose() << ") m, velocity ("
              << P.velocity.transpose() << ") m/s";
            throw std::runtime_error(s.str());
          }
        }
      }
    } // namespace

    template <int dim>
    void
    ParticleSystem<dim>::substeps(const double h, const std::uint64_t k)
    {
      if (!forces_valid)
        evaluate_forces();
      for (std::uint64_t s = 0; s < k; ++s)
        step(h, s + 1 == k);
    }

    template <int dim>
    void
    ParticleSystem<dim>::advance(const double dt)
    {
      if (!(dt > 0))
        throw std::invalid_argument("DEM advance: dt must be > 0.");
      update_substep_info();
      substep.n_substeps             = 0;
      substep.n_displacement_limited = 0;
      substep.smallest_substep       = std::numeric_limits<double>::infinity();
      substep.largest_substep        = 0.0;

      if (!particle_list.empty())
      {
        // State may have been changed since the last call (coupling,
        // removal, feed): rebuild and re-evaluate without advancing the
        // contact history.
        for (auto &P : particle_list)
        {
          if (P.motion == MotionType::fixed)
          {
            P.velocity.setZero();
            P.angular_velocity.setZero();
          }
          P.dem_impulse.setZero();
          P.dem_angular_impulse.setZero();
          P.contacted = false;
        }
        rebuild_neighbours();
        compute_forces(0.0, false);
        double v2 = 0.0, a2 = 0.0;
        double r_min = std::numeric_limits<double>::infinity();
        for (const auto &P : particle_list)
        {
          r_min = std::min(r_min, P.radius);
          if (P.motion == MotionType::fixed)
            continue;
          v2 = std::max(v2, P.velocity.squaredNorm());
          if (P.motion == MotionType::free)
            a2 = std::max(
              a2,
              ((P.dem_force + P.hydrodynamic_force) / P.mass).squaredNorm());
        }
        max_speed = std::sqrt(v2);
        max_accel = std::sqrt(a2);
        const double max_step
          = parameters.integrator.max_displacement_fraction * r_min;

        double t = 0.0;
        while (dt - t > 1e-12 * dt)
        {
          double h = std::min(substep.contact_substep, dt - t);
          // Displacement bound with the speed this step may reach.
          const double v_reach = max_speed + max_accel * h;
          if (v_reach * h > max_step)
          {
            // Solve (v + a h) h = max_step for h.
            const double h_disp
              = max_accel > 0 ? (-max_speed
                                 + std::sqrt(max_speed * max_speed
                                             + 4.0 * max_accel * max_step))
                                  / (2.0 * max_accel)
                              : max_step / max_speed;
            if (h_disp < h)
            {
              h = h_disp;
              ++substep.n_displacement_limited;
            }
          }
          const double remaining = dt - t;
          const double n_left    = std::ceil(remaining / h * (1 - 1e-12));
          h                      = remaining / std::max(1.0, n_left);
          const bool last        = n_left <= 1.0;
          step(h, last);
          t = last ? dt : t + h;
          ++substep.n_substeps;
          substep.smallest_substep = std::min(substep.smallest_substep, h);
          substep.largest_substep  = std::max(substep.largest_substep, h);
          if (substep.n_substeps > parameters.integrator.max_substeps)
            throw std::runtime_error(
              "DEM advance: more than 'maximum sub-steps' sub-steps in one "
              "fluid step; particles too fast or contacts too stiff.");
        }
        forces_valid = true;
        check_finite(particle_list);
      }
      remove_and_feed(dt);
    }

#define PERMEATE_DEM_INSTANTIATE(dim)                                     \
  template const SubstepInfo &ParticleSystem<dim>::update_substep_info(); \
  template void               ParticleSystem<dim>::step(double, bool);    \
  template void ParticleSystem<dim>::substeps(double, std::uint64_t);     \
  template void ParticleSystem<dim>::advance(double);

    PERMEATE_DEM_INSTANTIATE(2)
    PERMEATE_DEM_INSTANTIATE(3)
#undef PERMEATE_DEM_INSTANTIATE
  } // namespace dem
} // namespace permeate
