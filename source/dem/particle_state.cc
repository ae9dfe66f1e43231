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
      // One list of fields serves both directions: `Stream' is BinaryOut
      // (the fields const) or BinaryIn, so that what is saved and what is
      // loaded cannot drift apart in order or content.
      template <typename T>
      constexpr bool is_dense_matrix = false;
      template <int rows, int cols, int options, int max_rows, int max_cols>
      constexpr bool is_dense_matrix<
        Eigen::Matrix<double, rows, cols, options, max_rows, max_cols>> = true;

      template <typename T>
      void
      field(BinaryOut &out, const T &value)
      {
        if constexpr (is_dense_matrix<T>)
          out.put_doubles(value.data(), value.size());
        else
          out.put(value);
      }

      template <typename T>
      void
      field(BinaryIn &in, T &value)
      {
        if constexpr (is_dense_matrix<T>)
          in.get_doubles(value.data(), value.size());
        else
          in.get(value);
      }

      template <typename Stream, typename... T>
      void
      fields(Stream &stream, T &...values)
      {
        (field(stream, values), ...);
      }

      template <typename Stream, typename ParticleType>
      void
      particle_fields(Stream &s, ParticleType &p)
      {
        fields(s, p.id, p.radius, p.position, p.velocity, p.angular_velocity);
        fields(s, p.mass, p.motion, p.dem_force, p.dem_torque, p.inertia);
        fields(s, p.density, p.contacted, p.dem_impulse, p.dem_angular_impulse);
        fields(s, p.hydrodynamic_force, p.hydrodynamic_torque);
        for (auto &spring : p.wall_springs)
          field(s, spring);
        field(s, p.wall_contacts);
      }

      template <typename Stream, typename Pair>
      void
      pair_fields(Stream &s, Pair &pair)
      {
        fields(s, pair.i, pair.j, pair.id_i, pair.id_j, pair.spring);
        field(s, pair.touching);
      }

      template <typename Stream, typename Substep>
      void
      substep_fields(Stream &s, Substep &st)
      {
        fields(s, st.contact_duration, st.rayleigh_time, st.contact_substep);
        fields(s, st.n_substeps, st.smallest_substep, st.largest_substep);
        fields(s, st.n_displacement_limited, st.justification);
      }
    } // namespace

    template <int dim>
    void
    ParticleSystem<dim>::save_state(BinaryOut &out) const
    {
      out.put<std::uint64_t>(particle_list.size());
      for (const auto &p : particle_list)
        particle_fields(out, p);
      out.put<std::uint64_t>(reference_positions.size());
      for (const auto &x : reference_positions)
        field(out, x);
      out.put<std::uint64_t>(pairs.size());
      for (const auto &pair : pairs)
        pair_fields(out, pair);
      out.put<std::uint64_t>(model_force.size());
      for (const auto &forces : model_force)
      {
        out.put<std::uint64_t>(forces.size());
        for (const auto &f : forces)
          field(out, f);
      }
      fields(out, forces_valid, rebuild_count, contact_onsets, next_id);
      fields(out, max_overlap, max_speed, max_accel);
      substep_fields(out, substep);
      // The generator's full state, in the standard's text form.
      std::ostringstream r;
      r << rng;
      out.put(r.str());
      fields(out, owed_volume, feed);
    }

    template <int dim>
    void
    ParticleSystem<dim>::load_state(BinaryIn &in)
    {
      particle_list.resize(in.get<std::uint64_t>());
      for (auto &p : particle_list)
        particle_fields(in, p);
      reference_positions.resize(in.get<std::uint64_t>());
      for (auto &x : reference_positions)
        field(in, x);
      pairs.resize(in.get<std::uint64_t>());
      for (auto &pair : pairs)
        pair_fields(in, pair);
      const auto n_models = in.get<std::uint64_t>();
      if (n_models != model_force.size())
        throw std::runtime_error(
          "the checkpoint's DEM has " + std::to_string(n_models)
          + " force models, this scene " + std::to_string(model_force.size()));
      for (auto &forces : model_force)
      {
        forces.resize(in.get<std::uint64_t>());
        for (auto &f : forces)
          field(in, f);
      }
      fields(in, forces_valid, rebuild_count, contact_onsets, next_id);
      fields(in, max_overlap, max_speed, max_accel);
      substep_fields(in, substep);
      std::string r;
      in.get(r);
      std::istringstream rs(r);
      rs >> rng;
      fields(in, owed_volume, feed);
      new_pairs.clear();
      candidate_pairs.clear();
    }

#define PERMEATE_DEM_INSTANTIATE(dim)                               \
  template void ParticleSystem<dim>::save_state(BinaryOut &) const; \
  template void ParticleSystem<dim>::load_state(BinaryIn &);

    PERMEATE_DEM_INSTANTIATE(2)
    PERMEATE_DEM_INSTANTIATE(3)
#undef PERMEATE_DEM_INSTANTIATE
  } // namespace dem
} // namespace permeate
