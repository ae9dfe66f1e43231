// Removal at the outlet and feed at the inlet of ParticleSystem (see
// particle_system.h).
//
// Feed: particles enter with centres on the plane x = x_feed (paper: 1 um)
// at velocity U, at random lateral positions that overlap nothing, so that
// the fed volume follows phi U A_in t (A_in = Ly in 2D, Ly Lz in 3D): a
// particle of volume V_p is fed once that much is owed. Its diameter is
// the material's, or drawn from the feed's size distribution
// (FeedParameters::diameter_of). A particle that finds no free place is
// fed later, with the same size.
#include <permeate/dem/particle_system.h>

#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace permeate
{
  namespace dem
  {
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
        else if (parameters.feed.remove_at_inlet)
          ++feed.n_removed_inlet;
        else
        {
          // Only the outlet (and the inlet of a backflush) removes
          // particles; anything else is an error, never a silent loss.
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
      const FeedParameters &fp         = parameters.feed;
      double                inlet_area = 1.0;
      for (int k = 1; k < dim; ++k)
        inlet_area *= membrane.lengths(k);
      owed_volume += fp.volume_fraction * fp.inflow_velocity * inlet_area * dt;
      feed.elapsed_time += dt;

      for (;;)
      {
        // The next particle's size (FeedParameters::diameter_of: the same
        // for the n-th fed particle however long it waits for room).
        Particle<dim> proto;
        proto.radius
          = 0.5
            * fp.diameter_of(feed.n_fed, parameters.material.particle_diameter);
        proto.density = parameters.material.particle_density;
        proto.set_mass_from_density();
        const double volume = proto.volume();
        if (owed_volume < volume)
          break;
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

#define PERMEATE_DEM_INSTANTIATE(dim)                                        \
  template double ParticleSystem<dim>::uniform01();                          \
  template bool   ParticleSystem<dim>::position_is_free(const Vector<dim> &, \
                                                      double) const;       \
  template void   ParticleSystem<dim>::remove_and_feed(double);              \
  template FeedStatistics ParticleSystem<dim>::feed_statistics() const;

    PERMEATE_DEM_INSTANTIATE(2)
    PERMEATE_DEM_INSTANTIATE(3)
#undef PERMEATE_DEM_INSTANTIATE
  } // namespace dem
} // namespace permeate
