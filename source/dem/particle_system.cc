// Sub-cycled DEM integrator, feed and removal (see particle_system.h).
//
// Sub-step (reported in SubstepInfo):
//   h = min( f_c t_c / max(1, sqrt(c (1 + m r^2 / I))),  f_x r_min / v_max )
// t_c = pi sqrt(m*/K_n) the undamped contact duration of the stiffest
// contact (smallest effective mass m*: half the smallest particle mass for a
// pair), f_c the contact time fraction, f_x the displacement fraction. The
// fluid step is split into equal sub-steps no longer than h.
//
// Feed: particles of diameter d enter with centres on the plane x = x_feed
// (paper: 1 um) at velocity U, at the rate phi U A_in / V_p (A_in = Ly in 2D,
// Ly Lz in 3D; V_p the particle area/volume), at random lateral positions
// that overlap nothing. A particle that finds no free place is fed later.
#include <permeate/dem/force_models.h>
#include <permeate/dem/particle_system.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace permeate
{
  namespace dem
  {
    namespace
    {
      double
      seconds_now()
      {
        return std::chrono::duration<double>(
                 std::chrono::steady_clock::now().time_since_epoch())
          .count();
      }
    } // namespace

    template <int dim>
    ParticleSystem<dim>::ParticleSystem(const Parameters            &p,
                                        const MembraneGeometry<dim> &g)
        : parameters(p)
        , membrane(g)
        , wall_list(g)
        , rng(p.feed.seed)
    {
      parameters.validate();
      for (int k = 0; k < dim; ++k)
      {
        period.periodic[k] = (k > 0 && g.periodic());
        period.period(k)   = g.lengths(k);
      }
      models = create_force_models<dim>(parameters.forces, parameters);
      for (unsigned int m = 0; m < models.size(); ++m)
      {
        const ForceModel<dim> *model = models[m].get();
        if (model->acts_on_pairs())
        {
          pair_models.push_back(model);
          pair_model_index.push_back(m);
          pair_range = std::max(pair_range, model->range());
        }
        if (model->acts_on_bodies())
        {
          body_models.push_back(model);
          body_model_index.push_back(m);
        }
        if (model->model_name() == ContactModel<dim>::name())
          contact_model = model;
      }
      model_force.resize(models.size());
      feed.requested_fraction
        = parameters.feed.enabled ? parameters.feed.volume_fraction : 0.0;
    }

    template <int dim>
    ParticleId
    ParticleSystem<dim>::add_particle(Particle<dim> p)
    {
      if (p.id == 0)
        p.id = next_id;
      next_id = std::max(next_id, p.id + 1);
      if (!(p.radius > 0))
        throw std::invalid_argument("DEM particle radius must be > 0.");
      if (!(p.mass > 0))
        p.set_mass_from_density();
      period.wrap(p.position);
      for (auto &f : model_force)
        if (f.size() == particle_list.size())
          f.push_back(Vector<dim>::Zero());
      particle_list.push_back(p);
      forces_valid = false;
      return p.id;
    }

    template <int dim>
    std::vector<std::string>
    ParticleSystem<dim>::active_model_names() const
    {
      std::vector<std::string> names;
      for (const auto &m : models)
        names.push_back(m->model_name());
      return names;
    }

    template <int dim>
    void
    ParticleSystem<dim>::rebuild_neighbours()
    {
      const double start = seconds_now();
      ++rebuild_count;
      const double range = pair_range + parameters.integrator.neighbour_skin;
      cell_list.find_pairs(particle_list, period, range, candidate_pairs);

      // Carry the tangential springs over: both lists are in (id_i, id_j)
      // order, so one merge pass finds the surviving pairs.
      new_pairs.clear();
      new_pairs.reserve(candidate_pairs.size());
      std::size_t old = 0;
      for (const NeighbourPair &c : candidate_pairs)
      {
        PairState s;
        s.i    = c.i;
        s.j    = c.j;
        s.id_i = particle_list[c.i].id;
        s.id_j = particle_list[c.j].id;
        s.spring.setZero();
        s.touching = false;
        while (old < pairs.size()
               && (pairs[old].id_i < s.id_i
                   || (pairs[old].id_i == s.id_i && pairs[old].id_j < s.id_j)))
          ++old;
        if (old < pairs.size() && pairs[old].id_i == s.id_i
            && pairs[old].id_j == s.id_j)
        {
          s.spring   = pairs[old].spring;
          s.touching = pairs[old].touching;
        }
        new_pairs.push_back(s);
      }
      pairs.swap(new_pairs);

      reference_positions.resize(particle_list.size());
      for (std::size_t p = 0; p < particle_list.size(); ++p)
        reference_positions[p] = particle_list[p].position;
      timing_stats.neighbour_search += seconds_now() - start;
    }

    template <int dim>
    void
    ParticleSystem<dim>::compute_forces(const double h, const bool record)
    {
      double            clock = seconds_now();
      const std::size_t n     = particle_list.size();
      if (record)
        for (auto &f : model_force)
          f.assign(n, Vector<dim>::Zero());

      for (std::size_t p = 0; p < n; ++p)
      {
        Particle<dim> &P = particle_list[p];
        P.dem_force.setZero();
        P.dem_torque.setZero();
        for (unsigned int b = 0; b < body_models.size(); ++b)
        {
          const Vector<dim> f = body_models[b]->body_force(P);
          P.dem_force += f;
          if (record)
            model_force[body_model_index[b]][p] += f;
        }
      }

      {
        const double now = seconds_now();
        timing_stats.body_forces += now - clock;
        clock = now;
      }
      if (pair_models.empty())
        return;

      InteractionForce<dim> result;
      Interaction<dim>      I;
      I.with_wall = false;
      I.membrane  = false;
      // Particle-particle, in canonical (id_i, id_j) order.
      for (PairState &s : pairs)
      {
        Particle<dim>    &Pi    = particle_list[s.i];
        Particle<dim>    &Pj    = particle_list[s.j];
        const Vector<dim> d     = period.difference(Pi.position, Pj.position);
        const double      r_sum = Pi.radius + Pj.radius;
        const double      reach = r_sum + pair_range;
        const double      dist2 = d.squaredNorm();
        if (dist2 >= reach * reach)
        {
          s.spring.setZero();
          s.touching = false;
          continue;
        }
        const double dist  = std::sqrt(dist2);
        I.normal           = d / dist;
        I.gap              = dist - r_sum;
        I.radius_i         = Pi.radius;
        I.radius_j         = Pj.radius;
        I.effective_radius = Pi.radius * Pj.radius / r_sum;
        const bool free_i  = Pi.motion == MotionType::free;
        const bool free_j  = Pj.motion == MotionType::free;
        I.rigid_partner    = free_i != free_j;
        I.effective_mass   = (free_i == free_j)
                               ? Pi.mass * Pj.mass / (Pi.mass + Pj.mass)
                               : (free_i ? Pi.mass : Pj.mass);
        I.relative_velocity
          = (Pi.velocity
             + rotation_velocity(Pi.angular_velocity, Pi.radius * I.normal))
            - (Pj.velocity
               + rotation_velocity(Pj.angular_velocity, -Pj.radius * I.normal));
        if (I.gap < 0)
        {
          max_overlap
            = std::max(max_overlap, -I.gap / std::min(Pi.radius, Pj.radius));
          if (!s.touching && h > 0)
            ++contact_onsets;
        }
        s.touching = I.gap < 0;
        if (I.gap < 0)
          Pi.contacted = Pj.contacted = true;
        for (unsigned int m = 0; m < pair_models.size(); ++m)
        {
          pair_models[m]->pair_force(I, s.spring, h, result);
          Pi.dem_force += result.force_on_i;
          Pj.dem_force -= result.force_on_i;
          Pi.dem_torque += result.torque_on_i;
          Pj.dem_torque += result.torque_on_j;
          if (record)
          {
            model_force[pair_model_index[m]][s.i] += result.force_on_i;
            model_force[pair_model_index[m]][s.j] -= result.force_on_i;
          }
        }
      }

      {
        const double now = seconds_now();
        timing_stats.pair_forces += now - clock;
        clock = now;
      }

      // Particle-wall, each particle against each wall body in turn.
      I.with_wall = true;
      I.radius_j  = 0.0;
      for (std::size_t p = 0; p < n; ++p)
      {
        Particle<dim> &P = particle_list[p];
        for (unsigned int b = 0; b < wall_list.n_bodies(); ++b)
        {
          Vector<dim>        &spring = P.wall_springs[b];
          const std::uint32_t bit    = 1u << b;
          // Cheap exit for the many particles far from this body.
          if (wall_list.distance_lower_bound(b, P.position) - P.radius
              >= pair_range)
          {
            P.wall_contacts &= ~bit;
            spring.setZero();
            continue;
          }
          const WallDistance<dim> w   = wall_list.distance(b, P.position);
          const double            gap = w.distance - P.radius;
          if (gap < 0 && !(P.wall_contacts & bit) && h > 0)
            ++contact_onsets;
          if (gap < 0)
          {
            P.wall_contacts |= bit;
            P.contacted = true;
          }
          else
            P.wall_contacts &= ~bit;
          if (gap >= pair_range)
          {
            spring.setZero();
            continue;
          }
          I.normal           = w.normal;
          I.gap              = gap;
          I.radius_i         = P.radius;
          I.effective_radius = P.radius;
          I.effective_mass   = P.mass;
          I.rigid_partner    = true;
          I.membrane         = wall_list.body(b).is_membrane;
          I.relative_velocity
            = P.velocity
              + rotation_velocity(P.angular_velocity, P.radius * I.normal);
          if (gap < 0)
            max_overlap = std::max(max_overlap, -gap / P.radius);
          for (unsigned int m = 0; m < pair_models.size(); ++m)
          {
            pair_models[m]->pair_force(I, spring, h, result);
            P.dem_force += result.force_on_i;
            P.dem_torque += result.torque_on_i;
            if (record)
              model_force[pair_model_index[m]][p] += result.force_on_i;
          }
        }
      }
      timing_stats.wall_forces += seconds_now() - clock;
    }

    template <int dim>
    void
    ParticleSystem<dim>::evaluate_forces()
    {
      rebuild_neighbours();
      compute_forces(0.0, true);
      forces_valid = true;
    }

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
          const char *what = nullptr;
          if (!P.dem_force.allFinite())
            what = "DEM force";
          else if (!P.hydrodynamic_force.allFinite())
            what = "hydrodynamic force";
          else if (!P.dem_torque.allFinite())
            what = "DEM torque";
          else if (!P.hydrodynamic_torque.allFinite())
            what = "hydrodynamic torque";
          else if (!P.velocity.allFinite())
            what = "velocity";
          else if (!P.angular_velocity.allFinite())
            what = "angular velocity";
          else if (!P.position.allFinite())
            what = "position";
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

    template <int dim>
    double
    ParticleSystem<dim>::uniform01()
    {
      // 53 random bits -> [0, 1): the same sequence on every platform.
      return static_cast<double>(rng() >> 11) * 0x1.0p-53;
    }

    template <int dim>
    bool
    ParticleSystem<dim>::position_is_free(const Vector<dim> &x,
                                          const double       radius) const
    {
      const double gap = parameters.feed.minimum_gap;
      if (wall_list.min_distance(x) - radius < gap)
        return false;
      for (const auto &p : particle_list)
      {
        const double reach = p.radius + radius + gap;
        if (period.difference(x, p.position).squaredNorm() < reach * reach)
          return false;
      }
      return true;
    }

    template <int dim>
    void
    ParticleSystem<dim>::remove_and_feed(const double dt)
    {
      const double outlet = parameters.feed.outlet_x >= 0
                              ? parameters.feed.outlet_x
                              : membrane.lengths(0);
      // Remove in place, keeping the order of the others and the per-model
      // force budget aligned with the particles.
      const std::size_t n_old = particle_list.size();
      std::size_t       kept  = 0;
      for (std::size_t i = 0; i < n_old; ++i)
      {
        const double x = particle_list[i].position(0);
        if (x <= outlet && x >= 0.0)
        {
          if (kept != i)
          {
            particle_list[kept] = particle_list[i];
            for (auto &f : model_force)
              if (f.size() == n_old)
                f[kept] = f[i];
          }
          ++kept;
        }
        else if (x > outlet)
          ++feed.n_removed_outlet;
        else
        {
          // Only the outlet removes particles; anything else is an error,
          // never a silent loss.
          std::ostringstream m;
          m << std::setprecision(10) << "particle " << particle_list[i].id
            << " left the domain through the inlet (x = " << x
            << " m < 0, velocity (" << particle_list[i].velocity.transpose()
            << ") m/s); only the outlet removes particles";
          throw std::runtime_error(m.str());
        }
      }
      if (kept != n_old)
      {
        particle_list.resize(kept);
        for (auto &f : model_force)
          if (f.size() == n_old)
            f.resize(kept);
        forces_valid = false;
      }

      if (!parameters.feed.enabled)
        return;
      const FeedParameters &fp = parameters.feed;
      Particle<dim>         proto;
      proto.radius  = 0.5 * parameters.material.particle_diameter;
      proto.density = parameters.material.particle_density;
      proto.set_mass_from_density();
      const double volume     = proto.volume();
      double       inlet_area = 1.0;
      for (int k = 1; k < dim; ++k)
        inlet_area *= membrane.lengths(k);
      owed_volume += fp.volume_fraction * fp.inflow_velocity * inlet_area * dt;
      feed.elapsed_time += dt;

      while (owed_volume >= volume)
      {
        bool placed = false;
        for (unsigned int a = 0; a < fp.attempts && !placed; ++a)
        {
          Vector<dim> x;
          x(0) = fp.feed_x;
          for (int k = 1; k < dim; ++k)
          {
            const double L = membrane.lengths(k);
            if (period.periodic[k])
              x(k) = L * uniform01();
            else
            {
              const double margin = proto.radius + fp.minimum_gap;
              x(k)                = margin + (L - 2 * margin) * uniform01();
            }
          }
          if (position_is_free(x, proto.radius))
          {
            Particle<dim> p = proto;
            p.id            = 0;
            p.position      = x;
            p.velocity.setZero();
            p.velocity(0) = fp.inflow_velocity;
            add_particle(p);
            placed = true;
          }
        }
        if (!placed)
          break; // no room now: fed at a later step
        owed_volume -= volume;
        ++feed.n_fed;
        feed.fed_volume += volume;
      }
    }

    template <int dim>
    FeedStatistics
    ParticleSystem<dim>::feed_statistics() const
    {
      FeedStatistics s          = feed;
      double         inlet_area = 1.0;
      for (int k = 1; k < dim; ++k)
        inlet_area *= membrane.lengths(k);
      const double swept
        = parameters.feed.inflow_velocity * inlet_area * feed.elapsed_time;
      s.realised_fraction = swept > 0 ? feed.fed_volume / swept : 0.0;
      return s;
    }

    template <int dim>
    double
    ParticleSystem<dim>::kinetic_energy() const
    {
      double e = 0.0;
      for (const auto &p : particle_list)
        e += 0.5 * p.mass * p.velocity.squaredNorm()
             + 0.5 * p.inertia * p.angular_velocity.squaredNorm();
      return e;
    }

    template <int dim>
    double
    ParticleSystem<dim>::potential_energy() const
    {
      double           e = 0.0;
      Interaction<dim> I;
      I.with_wall = false;
      I.membrane  = false;
      for (const PairState &s : pairs)
      {
        const Particle<dim> &Pi   = particle_list[s.i];
        const Particle<dim> &Pj   = particle_list[s.j];
        const Vector<dim>    d    = period.difference(Pi.position, Pj.position);
        const double         dist = d.norm();
        I.normal                  = d / dist;
        I.gap                     = dist - Pi.radius - Pj.radius;
        if (I.gap >= pair_range)
          continue;
        I.radius_i         = Pi.radius;
        I.radius_j         = Pj.radius;
        I.effective_radius = Pi.radius * Pj.radius / (Pi.radius + Pj.radius);
        for (const auto *m : pair_models)
          e += m->pair_energy(I, s.spring);
      }
      I.with_wall = true;
      for (const auto &P : particle_list)
        for (unsigned int b = 0; b < wall_list.n_bodies(); ++b)
        {
          const WallDistance<dim> w = wall_list.distance(b, P.position);
          I.gap                     = w.distance - P.radius;
          if (I.gap >= pair_range)
            continue;
          I.normal           = w.normal;
          I.radius_i         = P.radius;
          I.radius_j         = 0.0;
          I.effective_radius = P.radius;
          I.membrane         = wall_list.body(b).is_membrane;
          for (const auto *m : pair_models)
            e += m->pair_energy(I, P.wall_springs[b]);
        }
      return e;
    }

    template <int dim>
    std::string
    ParticleSystem<dim>::summary() const
    {
      std::ostringstream s;
      s << "DEM (" << dim << "D" << (dim == 2 ? ", per unit depth" : "")
        << "): " << particle_list.size() << " particles\n";
      s << "  active force models:";
      if (models.empty())
        s << " none";
      s << "\n";
      for (const auto &m : models)
        s << "    " << m->description() << "\n";
      s << "  " << substep.justification << "\n";
      const TimingStatistics &t = timing_stats;
      const double total = t.neighbour_search + t.body_forces + t.pair_forces
                           + t.wall_forces + t.integration;
      s << "  DEM time " << total << " s: neighbour search "
        << t.neighbour_search << " s, body forces " << t.body_forces
        << " s, particle-particle forces " << t.pair_forces
        << " s, particle-wall forces " << t.wall_forces << " s, integration "
        << t.integration << " s\n";
      s << "  last fluid step: " << substep.n_substeps << " sub-steps ("
        << substep.n_displacement_limited << " limited by displacement)\n";
      if (parameters.feed.enabled)
      {
        const FeedStatistics f = feed_statistics();
        s << "  feed: requested fraction " << f.requested_fraction
          << ", realised " << f.realised_fraction << ", fed " << f.n_fed
          << ", removed at outlet " << f.n_removed_outlet << ", at inlet "
          << f.n_removed_inlet << "\n";
      }
      return s.str();
    }

    // ------------------------------------------------------------------ input

    namespace
    {
      std::string
      trim(const std::string &s)
      {
        const auto b = s.find_first_not_of(" \t\r\n");
        if (b == std::string::npos)
          return "";
        const auto e = s.find_last_not_of(" \t\r\n");
        return s.substr(b, e - b + 1);
      }

      std::vector<std::string>
      split(const std::string &s, const char sep)
      {
        std::vector<std::string> out;
        std::string              item;
        std::istringstream       in(s);
        while (std::getline(in, item, sep))
          out.push_back(trim(item));
        return out;
      }

      template <int dim>
      Particle<dim>
      default_particle(const MaterialParameters &m)
      {
        Particle<dim> p;
        p.radius  = 0.5 * m.particle_diameter;
        p.density = m.particle_density;
        return p;
      }
    } // namespace

    template <int dim>
    std::vector<Particle<dim>>
    read_particles_csv(const std::string        &filename,
                       const MaterialParameters &material)
    {
      std::ifstream in(filename);
      if (!in)
        throw std::runtime_error("Cannot open particle file '" + filename
                                 + "'.");
      std::string line;
      std::getline(in, line);
      const std::vector<std::string>               header = split(line, ',');
      std::unordered_map<std::string, std::size_t> column;
      for (std::size_t c = 0; c < header.size(); ++c)
        column[header[c]] = c;
      const char *axes = "xyz";
      for (int k = 0; k < dim; ++k)
        if (column.count(std::string(1, axes[k])) == 0)
          throw std::runtime_error("Particle file '" + filename
                                   + "' lacks the column '"
                                   + std::string(1, axes[k]) + "'.");
      std::vector<Particle<dim>> particles;
      std::size_t                line_number = 1;
      while (std::getline(in, line))
      {
        ++line_number;
        if (trim(line).empty() || trim(line)[0] == '#')
          continue;
        const std::vector<std::string> f = split(line, ',');
        auto get = [&](const std::string &name, double &value)
        {
          const auto it = column.find(name);
          if (it == column.end() || it->second >= f.size()
              || f[it->second].empty())
            return;
          try
          {
            value = std::stod(f[it->second]);
          }
          catch (const std::exception &)
          {
            throw std::runtime_error("Particle file '" + filename + "', line "
                                     + std::to_string(line_number)
                                     + ": bad value '" + f[it->second]
                                     + "' in column '" + name + "'.");
          }
        };
        Particle<dim> p  = default_particle<dim>(material);
        double        id = 0;
        get("id", id);
        p.id = static_cast<ParticleId>(id);
        for (int k = 0; k < dim; ++k)
        {
          get(std::string(1, axes[k]), p.position(k));
          get(std::string("v") + axes[k], p.velocity(k));
        }
        if constexpr (dim == 2)
          get("omega", p.angular_velocity(0));
        else
          for (int k = 0; k < 3; ++k)
            get(std::string("w") + axes[k], p.angular_velocity(k));
        get("radius", p.radius);
        get("density", p.density);
        const auto m = column.find("motion");
        if (m != column.end() && m->second < f.size())
        {
          const std::string &type = f[m->second];
          if (type == "fixed")
            p.motion = MotionType::fixed;
          else if (type == "prescribed")
            p.motion = MotionType::prescribed;
          else if (type.empty() || type == "free")
            p.motion = MotionType::free;
          else
            throw std::runtime_error(
              "Particle file '" + filename + "', line "
              + std::to_string(line_number) + ": motion '" + type
              + "' is not one of free, fixed, prescribed.");
        }
        p.set_mass_from_density();
        particles.push_back(p);
      }
      return particles;
    }

    template <int dim>
    std::vector<Particle<dim>>
    parse_particle_list(const std::string        &list,
                        const MaterialParameters &material)
    {
      std::vector<Particle<dim>> particles;
      for (const std::string &entry : split(list, ';'))
      {
        if (entry.empty())
          continue;
        std::vector<double> v;
        for (const std::string &number : split(entry, ','))
          v.push_back(std::stod(number));
        if (v.size() != static_cast<std::size_t>(dim)
            && v.size() != static_cast<std::size_t>(2 * dim))
          throw std::invalid_argument(
            "DEM particle list entry '" + entry + "' must have "
            + std::to_string(dim) + " (position) or " + std::to_string(2 * dim)
            + " (position, velocity) numbers.");
        Particle<dim> p = default_particle<dim>(material);
        for (int k = 0; k < dim; ++k)
        {
          p.position(k) = v[k];
          if (v.size() == static_cast<std::size_t>(2 * dim))
            p.velocity(k) = v[dim + k];
        }
        p.set_mass_from_density();
        particles.push_back(p);
      }
      return particles;
    }

    template class ParticleSystem<2>;
    template class ParticleSystem<3>;
    template std::vector<Particle<2>>
    read_particles_csv<2>(const std::string &, const MaterialParameters &);
    template std::vector<Particle<3>>
    read_particles_csv<3>(const std::string &, const MaterialParameters &);
    template std::vector<Particle<2>>
    parse_particle_list<2>(const std::string &, const MaterialParameters &);
    template std::vector<Particle<3>>
    parse_particle_list<3>(const std::string &, const MaterialParameters &);
  } // namespace dem
} // namespace permeate
