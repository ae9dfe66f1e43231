// Checkpoint state of the DEM (see ParticleSystem::save_state in
// particle_system.h). Numbers are stored as their bytes, so that a resumed
// run continues from exactly the state an uninterrupted run had.
#include <permeate/dem/particle_system.h>

#include <sstream>

namespace permeate
{
  namespace dem
  {
    namespace
    {
      template <typename Matrix>
      void
      put_matrix(BinaryOut &out, const Matrix &m)
      {
        out.put_doubles(m.data(), m.size());
      }

      template <typename Matrix>
      void
      get_matrix(BinaryIn &in, Matrix &m)
      {
        in.get_doubles(m.data(), m.size());
      }

      template <int dim>
      void
      put_particle(BinaryOut &out, const Particle<dim> &p)
      {
        out.put(p.id);
        out.put(p.radius);
        put_matrix(out, p.position);
        put_matrix(out, p.velocity);
        put_matrix(out, p.angular_velocity);
        out.put(p.mass);
        out.put(p.motion);
        put_matrix(out, p.dem_force);
        put_matrix(out, p.dem_torque);
        out.put(p.inertia);
        out.put(p.density);
        out.put(p.contacted);
        put_matrix(out, p.dem_impulse);
        put_matrix(out, p.dem_angular_impulse);
        put_matrix(out, p.hydrodynamic_force);
        put_matrix(out, p.hydrodynamic_torque);
        for (const auto &s : p.wall_springs)
          put_matrix(out, s);
        out.put(p.wall_contacts);
      }

      template <int dim>
      void
      get_particle(BinaryIn &in, Particle<dim> &p)
      {
        in.get(p.id);
        in.get(p.radius);
        get_matrix(in, p.position);
        get_matrix(in, p.velocity);
        get_matrix(in, p.angular_velocity);
        in.get(p.mass);
        in.get(p.motion);
        get_matrix(in, p.dem_force);
        get_matrix(in, p.dem_torque);
        in.get(p.inertia);
        in.get(p.density);
        in.get(p.contacted);
        get_matrix(in, p.dem_impulse);
        get_matrix(in, p.dem_angular_impulse);
        get_matrix(in, p.hydrodynamic_force);
        get_matrix(in, p.hydrodynamic_torque);
        for (auto &s : p.wall_springs)
          get_matrix(in, s);
        in.get(p.wall_contacts);
      }
    } // namespace

    template <int dim>
    void
    ParticleSystem<dim>::save_state(BinaryOut &out) const
    {
      out.put<std::uint64_t>(particle_list.size());
      for (const auto &p : particle_list)
        put_particle(out, p);
      out.put<std::uint64_t>(reference_positions.size());
      for (const auto &x : reference_positions)
        put_matrix(out, x);
      out.put<std::uint64_t>(pairs.size());
      for (const auto &s : pairs)
      {
        out.put(s.i);
        out.put(s.j);
        out.put(s.id_i);
        out.put(s.id_j);
        put_matrix(out, s.spring);
        out.put(s.touching);
      }
      out.put<std::uint64_t>(model_force.size());
      for (const auto &forces : model_force)
      {
        out.put<std::uint64_t>(forces.size());
        for (const auto &f : forces)
          put_matrix(out, f);
      }
      out.put(forces_valid);
      out.put(rebuild_count);
      out.put(contact_onsets);
      out.put(next_id);
      out.put(max_overlap);
      out.put(max_speed);
      out.put(max_accel);
      out.put(substep.contact_duration);
      out.put(substep.rayleigh_time);
      out.put(substep.contact_substep);
      out.put(substep.n_substeps);
      out.put(substep.smallest_substep);
      out.put(substep.largest_substep);
      out.put(substep.n_displacement_limited);
      out.put(substep.justification);
      // The generator's full state, in the standard's text form.
      std::ostringstream r;
      r << rng;
      out.put(r.str());
      out.put(owed_volume);
      out.put(feed);
    }

    template <int dim>
    void
    ParticleSystem<dim>::load_state(BinaryIn &in)
    {
      particle_list.resize(in.get<std::uint64_t>());
      for (auto &p : particle_list)
        get_particle(in, p);
      reference_positions.resize(in.get<std::uint64_t>());
      for (auto &x : reference_positions)
        get_matrix(in, x);
      pairs.resize(in.get<std::uint64_t>());
      for (auto &s : pairs)
      {
        in.get(s.i);
        in.get(s.j);
        in.get(s.id_i);
        in.get(s.id_j);
        get_matrix(in, s.spring);
        in.get(s.touching);
      }
      const auto n_models = in.get<std::uint64_t>();
      if (n_models != model_force.size())
        throw std::runtime_error(
          "the checkpoint's DEM has " + std::to_string(n_models)
          + " force models, this scene " + std::to_string(model_force.size()));
      for (auto &forces : model_force)
      {
        forces.resize(in.get<std::uint64_t>());
        for (auto &f : forces)
          get_matrix(in, f);
      }
      in.get(forces_valid);
      in.get(rebuild_count);
      in.get(contact_onsets);
      in.get(next_id);
      in.get(max_overlap);
      in.get(max_speed);
      in.get(max_accel);
      in.get(substep.contact_duration);
      in.get(substep.rayleigh_time);
      in.get(substep.contact_substep);
      in.get(substep.n_substeps);
      in.get(substep.smallest_substep);
      in.get(substep.largest_substep);
      in.get(substep.n_displacement_limited);
      in.get(substep.justification);
      std::string r;
      in.get(r);
      std::istringstream rs(r);
      rs >> rng;
      in.get(owed_volume);
      in.get(feed);
      new_pairs.clear();
      candidate_pairs.clear();
    }

    template void
    ParticleSystem<2>::save_state(BinaryOut &) const;
    template void
    ParticleSystem<3>::save_state(BinaryOut &) const;
    template void
    ParticleSystem<2>::load_state(BinaryIn &);
    template void
    ParticleSystem<3>::load_state(BinaryIn &);
  } // namespace dem
} // namespace permeate
