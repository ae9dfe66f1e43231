// The neighbour list and the forces of one sub-step of ParticleSystem (see
// particle_system.h): body forces, particle-particle and particle-wall
// interactions of the active models.
#include <permeate/dem/particle_system.h>

#include "wall_clock.h"

#include <algorithm>
#include <cmath>

namespace permeate
{
  namespace dem
  {
    using internal::seconds_now;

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

      compute_body_forces(record);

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
      compute_pair_forces(h, record, I, result);

      {
        const double now = seconds_now();
        timing_stats.pair_forces += now - clock;
        clock = now;
      }

      I.with_wall = true;
      I.radius_j  = 0.0;
      compute_wall_forces(h, record, I, result);
      timing_stats.wall_forces += seconds_now() - clock;
    }

    template <int dim>
    void
    ParticleSystem<dim>::compute_body_forces(const bool record)
    {
      const std::size_t n = particle_list.size();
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
    }

    template <int dim>
    void
    ParticleSystem<dim>::compute_pair_forces(const double           h,
                                             const bool             record,
                                             Interaction<dim>      &I,
                                             InteractionForce<dim> &result)
    {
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
    }

    template <int dim>
    void
    ParticleSystem<dim>::compute_wall_forces(const double           h,
                                             const bool             record,
                                             Interaction<dim>      &I,
                                             InteractionForce<dim> &result)
    {
      const std::size_t n = particle_list.size();
      // Particle-wall, each particle against each wall body in turn.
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
    }

    template <int dim>
    void
    ParticleSystem<dim>::evaluate_forces()
    {
      rebuild_neighbours();
      compute_forces(0.0, true);
      forces_valid = true;
    }

#define PERMEATE_DEM_INSTANTIATE(dim)                              \
  template void ParticleSystem<dim>::rebuild_neighbours();         \
  template void ParticleSystem<dim>::compute_forces(double, bool); \
  template void ParticleSystem<dim>::compute_body_forces(bool);    \
  template void ParticleSystem<dim>::compute_pair_forces(          \
    double, bool, Interaction<dim> &, InteractionForce<dim> &);    \
  template void ParticleSystem<dim>::compute_wall_forces(          \
    double, bool, Interaction<dim> &, InteractionForce<dim> &);    \
  template void ParticleSystem<dim>::evaluate_forces();

    PERMEATE_DEM_INSTANTIATE(2)
    PERMEATE_DEM_INSTANTIATE(3)
#undef PERMEATE_DEM_INSTANTIATE
  } // namespace dem
} // namespace permeate
