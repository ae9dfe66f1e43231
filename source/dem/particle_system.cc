// ParticleSystem (see particle_system.h): construction, the particles and
// models present, and the diagnostics (energies, summary). The other parts
// of the class are in
//   particle_forces.cc       neighbour list and the forces of a sub-step,
//   particle_integration.cc  the sub-step choice and velocity Verlet,
//   particle_feed.cc         removal at the outlet and feed at the inlet,
//   particle_state.cc        checkpoint state,
// and the particle input (CSV file, parameter string) in particle_input.cc.
#include <permeate/dem/force_models.h>
#include <permeate/dem/particle_system.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace permeate
{
  namespace dem
  {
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

    template class ParticleSystem<2>;
    template class ParticleSystem<3>;
  } // namespace dem
} // namespace permeate
