// The DEM solver: particles, the active force models, walls, neighbour
// search, feed and removal, and the sub-cycled velocity-Verlet integrator.
//
// The flow coupling, each fluid step of size dt: sets each particle's
// hydrodynamic force and torque (held over the step), calls advance(dt), and
// reads positions and velocities back. advance() takes as many DEM sub-steps
// as the stiffest active contact requires (a fraction of the contact
// duration) and as the displacement limit requires (no tunnelling), then
// removes particles that left and feeds new ones.
//
// Velocity Verlet (kick-drift-kick), for each free particle:
//   v^{n+1/2} = v^n + h/2 (F^n + F_h) / m,   x^{n+1} = x^n + h v^{n+1/2},
//   F^{n+1} = F(x^{n+1}, v^{n+1/2}),        v^{n+1} = v^{n+1/2} + h/2 (F^{n+1}
//   + F_h) / m,
// and likewise for the angular velocity with the torque and I (paper eqs 4-5;
// the paper itself used a first-order explicit scheme).
#pragma once

#include <permeate/core/binary_stream.h>
#include <permeate/dem/force_model.h>
#include <permeate/dem/neighbour_search.h>
#include <permeate/dem/parameters.h>
#include <permeate/dem/particle.h>
#include <permeate/dem/wall_geometry.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

namespace permeate
{
  namespace dem
  {
    /// How the sub-step was chosen.
    struct SubstepInfo
    {
      /// Shortest undamped contact duration of the active contact law over
      /// the particles present (pairs and walls) [s]; +inf without contact.
      double contact_duration = 0.0;
      /// Rayleigh time of the smallest particle, for reference [s].
      double rayleigh_time = 0.0;
      /// Sub-step the contact requires [s].
      double contact_substep = 0.0;
      /// Sub-steps and the smallest / largest sub-step of the last advance().
      std::uint64_t n_substeps       = 0;
      double        smallest_substep = 0.0;
      double        largest_substep  = 0.0;
      /// Sub-steps limited by the displacement bound in the last advance().
      std::uint64_t n_displacement_limited = 0;
      std::string   justification;
    };

    /// Wall-clock time spent in each phase of the DEM so far [s].
    struct TimingStatistics
    {
      double neighbour_search = 0.0;
      double body_forces      = 0.0;
      double pair_forces      = 0.0; ///< particle-particle, all pair models
      double wall_forces      = 0.0; ///< particle-wall, all pair models
      double integration      = 0.0;
    };

    struct FeedStatistics
    {
      std::uint64_t n_fed              = 0;
      std::uint64_t n_removed_outlet   = 0;
      std::uint64_t n_removed_inlet    = 0;
      double        fed_volume         = 0.0;
      double        elapsed_time       = 0.0;
      double        requested_fraction = 0.0;
      /// fed volume / (U * inlet area * elapsed time)
      double realised_fraction = 0.0;
    };

    /// Counters of the contact and neighbour work, for tests, benchmarks
    /// and the run summary.
    struct ContactStatistics
    {
      /// Largest overlap / min(r_i, r_j) seen so far.
      double max_overlap_fraction = 0.0;
      /// Pairs in the current neighbour list.
      std::size_t listed_pairs = 0;
      /// Contacts (particle-particle and particle-wall) that began so far.
      std::uint64_t contact_onsets = 0;
      /// Neighbour-list rebuilds so far.
      std::uint64_t rebuilds = 0;
    };

    template <int dim>
    class ParticleSystem
    {
    public:
      ParticleSystem(const Parameters            &parameters,
                     const MembraneGeometry<dim> &geometry);

      /// Adds a particle. An id of 0 means "assign the next free id"; ids
      /// must be unique. Mass and inertia are computed from the density when
      /// the given mass is not positive. Returns the id.
      ParticleId
      add_particle(Particle<dim> particle);

      const std::vector<Particle<dim>> &
      particles() const
      {
        return particle_list;
      }

      /// Between advance() calls any state may be changed, particles removed
      /// or reordered (interaction history is keyed by id).
      std::vector<Particle<dim>> &
      mutable_particles()
      {
        return particle_list;
      }

      /// Advances all particles over one fluid step dt, then removes the
      /// particles past the outlet and feeds new ones.
      void
      advance(double dt);

      /// Evaluates all forces at the present state without advancing any
      /// history (fills dem_force and the per-model forces).
      void
      evaluate_forces();

      std::vector<std::string>
      active_model_names() const;

      /// Force of model @p m on each particle (storage index) at the last
      /// sub-step of the last advance() or at evaluate_forces().
      const std::vector<Vector<dim>> &
      model_forces(unsigned int m) const
      {
        return model_force[m];
      }

      /// Translational plus rotational kinetic energy [J, J/m in 2D].
      double
      kinetic_energy() const;

      /// Energy stored in the active pair models (contact springs, DLVO).
      double
      potential_energy() const;

      const SubstepInfo &
      substep_info() const
      {
        return substep;
      }

      /// Computes the sub-step the contact requires for the particles present
      /// (and the feed particles) without advancing.
      const SubstepInfo &
      update_substep_info();

      FeedStatistics
      feed_statistics() const;

      const MembraneGeometry<dim> &
      geometry() const
      {
        return membrane;
      }

      const Walls<dim> &
      walls() const
      {
        return wall_list;
      }

      const Periodicity<dim> &
      periodicity() const
      {
        return period;
      }

      ContactStatistics
      contact_statistics() const
      {
        return {max_overlap, pairs.size(), contact_onsets, rebuild_count};
      }

      /// Text for the run summary: active models, their constants, the
      /// sub-step and its justification, the feed.
      std::string
      summary() const;

      /// The whole dynamic state for a checkpoint (source/dem/
      /// particle_state.cc): every particle (position, velocity, spin,
      /// forces, impulses, wall springs), the pair contact history
      /// (tangential springs), the feed's random generator and owed volume,
      /// the counters. Derived data (cell list, candidate pairs) is rebuilt
      /// at the start of each advance() and is not stored.
      void
      save_state(BinaryOut &out) const;

      /// Restores what save_state() wrote, into a system constructed from
      /// the same parameters.
      void
      load_state(BinaryIn &in);

      /// Runs k sub-steps of size h (benchmarks, tests): no feed, no removal.
      void
      substeps(double h, std::uint64_t k);

    private:
      struct PairState
      {
        std::uint32_t i;
        std::uint32_t j;
        ParticleId    id_i;
        ParticleId    id_j;
        Vector<dim>   spring;
        bool          touching;
      };

      void
      rebuild_neighbours();

      void
      compute_forces(double h, bool record);

      // The three parts of compute_forces() (source/dem/particle_forces.cc),
      // apart so that each stays short. Each adds to dem_force, dem_torque
      // and, with @p record, to model_force; the pair and wall parts share
      // the interaction record @p I and the result buffer of their caller.
      void
      compute_body_forces(bool record);

      void
      compute_pair_forces(double                 h,
                          bool                   record,
                          Interaction<dim>      &I,
                          InteractionForce<dim> &result);

      void
      compute_wall_forces(double                 h,
                          bool                   record,
                          Interaction<dim>      &I,
                          InteractionForce<dim> &result);

      void
      step(double h, bool record);

      void
      remove_and_feed(double dt);

      bool
      position_is_free(const Vector<dim> &x, double radius) const;

      double
      uniform01();

      Parameters                                    parameters;
      MembraneGeometry<dim>                         membrane;
      Walls<dim>                                    wall_list;
      Periodicity<dim>                              period;
      std::vector<std::unique_ptr<ForceModel<dim>>> models;
      std::vector<const ForceModel<dim> *>          pair_models;
      std::vector<unsigned int>                     pair_model_index;
      std::vector<const ForceModel<dim> *>          body_models;
      std::vector<unsigned int>                     body_model_index;
      const ForceModel<dim>                        *contact_model = nullptr;
      double                                        pair_range    = 0.0;

      std::vector<Particle<dim>>            particle_list;
      std::vector<Vector<dim>>              reference_positions;
      std::vector<PairState>                pairs;
      std::vector<PairState>                new_pairs;
      std::vector<NeighbourPair>            candidate_pairs;
      CellList<dim>                         cell_list;
      std::vector<std::vector<Vector<dim>>> model_force;
      bool                                  forces_valid   = false;
      std::uint64_t                         rebuild_count  = 0;
      std::uint64_t                         contact_onsets = 0;
      ParticleId                            next_id        = 1;
      double                                max_overlap    = 0.0;
      double                                max_speed      = 0.0;
      double                                max_accel      = 0.0;
      SubstepInfo                           substep;

      std::mt19937_64  rng;
      double           owed_volume = 0.0;
      FeedStatistics   feed;
      TimingStatistics timing_stats;
    };

    /// Particles from a CSV file with a header line naming the columns:
    /// id, x, y, z, vx, vy, vz, omega (2D) or wx, wy, wz (3D), radius,
    /// density, motion (free | fixed | prescribed). Only x, y (, z) are
    /// required; missing columns take the material defaults.
    template <int dim>
    std::vector<Particle<dim>>
    read_particles_csv(const std::string        &filename,
                       const MaterialParameters &material);

    /// A few particles from a parameter string: entries separated by ';',
    /// each "x, y[, z][, vx, vy[, vz]]" in SI units.
    template <int dim>
    std::vector<Particle<dim>>
    parse_particle_list(const std::string        &list,
                        const MaterialParameters &material);
  } // namespace dem
} // namespace permeate
