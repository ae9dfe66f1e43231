// The coupling of the DEM particles and the flow; the scheme is described in
// include/permeate/coupling/particle_coupling.h and doc/coupling.md.
#include <permeate/core/input_error.h>
#include <permeate/coupling/particle_coupling.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    /// Calls @p f on each of the velocity and spin levels of a particle's
    /// history, in the order of the checkpoint.
    template <typename History, typename F>
    void
    for_each_level(History &h, F &&f)
    {
      for (auto *v : {&h.velocity_old, &h.velocity_older, &h.velocity_oldest})
        f(*v);
      for (auto *w : {&h.spin_old, &h.spin_older, &h.spin_oldest})
        f(*w);
    }

    template <int dim>
    dem::MembraneGeometry<dim>
    membrane_geometry(const GeometryParameters &prm, const Domain<dim> &domain)
    {
      dem::MembraneGeometry<dim> g;
      const double               L = domain.scaling().length;
      g.lengths(0)                 = domain.length * L;
      g.lengths(1)                 = domain.height * L;
      g.has_membrane               = prm.has_membrane();
      if (g.has_membrane)
      {
        g.membrane_x0 = domain.x0 * L;
        g.membrane_x1 = domain.x1 * L;
        g.pores.clear();
        for (const PoreSpan &pore : domain.pores)
          g.pores.push_back({{pore.lower * L, pore.upper * L}});
      }
      g.lateral = prm.lateral_boundary == LateralBoundary::periodic
                    ? dem::LateralBoundary::periodic
                  : prm.lateral_boundary == LateralBoundary::no_slip
                    ? dem::LateralBoundary::no_slip_wall
                    : dem::LateralBoundary::slip_wall;
      return g;
    }

    /// Rule of the cut-cell quadratures: Gauss points per direction, as for
    /// the cells of the flow assembly.
    unsigned int
    cut_points(const FluidParameters &prm)
    {
      return prm.pressure_degree + 3;
    }
  } // namespace

  template <int dim>
  ParticleCoupling<dim>::ParticleCoupling(const ParticleParameters &prm,
                                          const Domain<dim>        &domain,
                                          NavierStokesSolver<dim>  &flow,
                                          TimerOutput              &timer)
      : prm(prm)
      , domain(domain)
      , flow(flow)
      , timer(timer)
      , cut_cells(cut_points(flow.parameters()))
  {
    const auto &pp = prm;
    try
    {
      system = std::make_unique<dem::ParticleSystem<dim>>(
        pp.dem, membrane_geometry(domain.parameters(), domain));
      std::vector<dem::Particle<dim>> initial;
      if (!pp.initial_file.empty())
        initial
          = dem::read_particles_csv<dim>(pp.initial_file, pp.dem.material);
      for (const auto &q : pp.initial)
      {
        dem::Particle<dim> p;
        p.radius      = pp.dem.material.particle_diameter / 2;
        p.density     = pp.dem.material.particle_density;
        p.position(0) = q[0];
        p.position(1) = q[1];
        p.velocity(0) = q[2];
        p.velocity(1) = q[3];
        initial.push_back(p);
      }
      for (auto &p : initial)
      {
        if (pp.fixed)
        {
          p.motion = dem::MotionType::fixed;
          p.velocity.setZero();
          p.angular_velocity.setZero();
        }
        else if (pp.prescribed)
          p.motion = dem::MotionType::prescribed;
        system->add_particle(p);
      }
    }
    catch (const std::invalid_argument &e)
    {
      throw InputError(std::string("invalid particle input: ") + e.what());
    }

    ImmersedParameters ip;
    ip.nitsche_penalty = pp.nitsche_penalty;
    ip.ghost_velocity  = pp.ghost_penalty_velocity;
    ip.ghost_pressure  = pp.ghost_penalty_pressure;
    cut_cells.set_ghost_band(pp.ghost_penalty_band);
    flow.set_immersed_boundary(&cut_cells, ip);
    update_geometry(true);

    budget.emplace_back("hydrodynamic", 0.);
    for (const auto &name : system->active_model_names())
      budget.emplace_back(name, 0.);
  }

  template <int dim>
  void
  ParticleCoupling<dim>::release()
  {
    released = true;
    update_geometry(true);
  }

  template <int dim>
  void
  ParticleCoupling<dim>::predict_positions(const Clock &clock)
  {
    TimerOutput::Scope t(timer, "DEM");
    const double       dt = clock.step_size();
    dt_si                 = dt;
    history_weights       = clock.history();
    try
    {
      system->advance(dt);
    }
    catch (const std::runtime_error &e)
    {
      // Name the step: the DEM does not know it.
      const double       t_si = flow.get_time() * domain.scaling().time();
      std::ostringstream s;
      s << std::setprecision(10) << "time step " << clock.step_number() + 1
        << " (from t = " << t_si << " s, dt = " << dt << " s): " << e.what();
      throw std::runtime_error(s.str());
    }
    for (unsigned int m = 1; m < budget.size(); ++m)
      for (const auto &f : system->model_forces(m - 1))
        budget[m].second = std::max(budget[m].second, f.norm());
  }

  template <int dim>
  void
  ParticleCoupling<dim>::mark_sealed_pores(
    const Point<dim>          &centre,
    const double               radius,
    const unsigned int         id,
    std::vector<unsigned int> &sealed_by) const
  {
    // In 2D a disk that overlaps both walls of a pore closes that slit.
    // The distance of the centre to the solid blocks of the membrane on
    // either side of pore k, {x0 <= x <= x1, y <= y0_k} and {x0 <= x <= x1,
    // y >= y1_k}, is that of a point to an axis-aligned box
    // (non-dimensional lengths); with periodic sides the images of the
    // disk across y = 0 and y = H count too.
    if (domain.type() != GeometryType::membrane_pore)
      return;
    std::vector<double> shifts{0.};
    if (domain.parameters().lateral_boundary == LateralBoundary::periodic)
      shifts = {0., domain.height, -domain.height};
    const double dx
      = std::max({domain.x0 - centre[0], 0., centre[0] - domain.x1});
    for (unsigned int k = 0; k < domain.pores.size(); ++k)
      for (const double shift : shifts)
      {
        const double y     = centre[1] + shift;
        const double below = std::max(y - domain.pores[k].lower, 0.);
        const double above = std::max(domain.pores[k].upper - y, 0.);
        if (std::hypot(dx, below) < radius && std::hypot(dx, above) < radius)
          sealed_by[k] = id;
      }
  }

  template <int dim>
  void
  ParticleCoupling<dim>::check_not_sealed(
    const std::vector<unsigned int> &sealed_by) const
  {
    // When every pore is closed the fluid region falls apart into an
    // upstream and a downstream part, and a constant-flux inflow has no
    // solution (the TMP needed to push the flux through the vanishing gaps
    // grows without bound as they close). Stop with the cause instead of
    // letting the solver fail on a singular system. While one pore of
    // several stays open the flux goes through it. At constant pressure
    // (Inflow/Driving = pressure) both parts keep a solution: upstream the
    // fluid stands at the inlet pressure, downstream it drains through the
    // outlet, and the flux falls to zero.
    if (flow.parameters().pressure_driven || sealed_by.empty())
      return;
    for (const unsigned int id : sealed_by)
      if (id == numbers::invalid_unsigned_int)
        return;
    const Scaling     &sc = domain.scaling();
    std::ostringstream s;
    s << std::setprecision(10);
    for (unsigned int k = 0; k < sealed_by.size(); ++k)
      s << (k == 0 ? "" : "; ") << "particle " << sealed_by[k]
        << " seals the pore"
        << (sealed_by.size() > 1 ? " " + std::to_string(k + 1) : "")
        << " (width " << domain.pores[k].width() * sc.length << " m)";
    s << ": it overlaps both pore walls. With every pore closed and the "
         "constant-flux inflow of this "
         "scene the flow problem has no solution (in 2D a disk resting on "
         "both corners closes the slit). Particles wider than `Geometry/"
         "Membrane/Pore width' cannot be filtered at constant flux when "
         "they close every pore (Inflow/Driving = flux); at constant "
         "pressure (Inflow/Driving = pressure) the run goes on and the flux "
         "falls to zero.";
    throw std::runtime_error(s.str());
  }

  template <int dim>
  void
  ParticleCoupling<dim>::save_state(BinaryOut &out) const
  {
    system->save_state(out);
    out.put(released);
    out.put(dt_si);
    out.put<std::uint64_t>(history.size());
    for (const auto &[id, h] : history)
    {
      out.put(id);
      for_each_level(h,
                     [&](const auto &v)
                     { out.put_doubles(v.data(), v.size()); });
    }
    out.put(budget);
  }

  template <int dim>
  void
  ParticleCoupling<dim>::load_state(BinaryIn &in)
  {
    system->load_state(in);
    in.get(released);
    in.get(dt_si);
    history.clear();
    const auto n = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < n; ++k)
    {
      const auto id = in.get<dem::ParticleId>();
      History    h;
      for_each_level(h, [&](auto &v) { in.get_doubles(v.data(), v.size()); });
      history[id] = h;
    }
    in.get(budget);
    update_geometry(true);
  }

  template <int dim>
  void
  ParticleCoupling<dim>::update_geometry(const bool mesh_changed)
  {
    TimerOutput::Scope t(timer, "cut cells");
    const Scaling     &sc = domain.scaling();
    const double       M  = sc.density * sc.length * sc.length; // kg/m
    const double       I  = M * sc.length * sc.length;
    const double       F  = sc.force_per_depth();
    const double       dt = dt_si / sc.time();

    std::vector<ImmersedBody<dim>> bodies;
    std::vector<Disk<dim>>         disks;
    const auto                    &ps = system->particles();
    // For each pore, the id of a particle that closes it (invalid: open).
    std::vector<unsigned int> sealed_by(domain.pores.size(),
                                        numbers::invalid_unsigned_int);
    for (unsigned int k = 0; k < ps.size(); ++k)
    {
      const auto       &p = ps[k];
      ImmersedBody<dim> b;
      for (unsigned int i = 0; i < dim; ++i)
      {
        b.centre[i]   = p.position(i) / sc.length;
        b.velocity[i] = p.velocity(i) / sc.velocity;
      }
      b.radius = p.radius / sc.length;
      b.spin   = p.angular_velocity(0) * sc.time();
      // A free particle is free in the flow solve, also in contact: the
      // contacts it has at the end of the DEM's step constrain its normal
      // velocity relative to the partner to the DEM's (add_wall_contacts(),
      // add_pair_contacts(); RigidUnknowns::add_contact_constraints()
      // in source/fluid/rigid_unknowns.cc), and the other components of
      // its motion are solved for with the fluid. (Before, a particle that
      // touched anything during the step moved with the whole velocity the DEM
      // gave it -- explicit coupling, unstable once the fluid's resistance over
      // a step exceeds twice the particle's mass.)
      b.free = released && p.motion == dem::MotionType::free;
      if (b.free)
      {
        b.mass       = p.mass / M;
        b.inertia    = p.inertia / I;
        const auto h = history.find(p.id);
        // A new particle (fed, or the first step) has a constant history.
        const dem::Vector<dim> v1
          = h != history.end() ? h->second.velocity_old : p.velocity;
        // The BDF2 history level at t^n - dt (the clock's interpolation
        // after a change of the step; V^{n-1} for constant steps).
        const auto      &l        = history_weights;
        const bool       constant = l[0] == 0 && l[1] == 1 && l[2] == 0;
        dem::Vector<dim> v2       = v1;
        double           w1 = p.angular_velocity(0), w2 = w1;
        if (h != history.end())
        {
          const auto &H = h->second;
          w1            = H.spin_old(0);
          v2            = constant ? H.velocity_older
                                   : dem::Vector<dim>(l[0] * H.velocity_old
                                           + l[1] * H.velocity_older
                                           + l[2] * H.velocity_oldest);
          w2            = constant ? H.spin_older(0)
                                   : l[0] * H.spin_old(0) + l[1] * H.spin_older(0)
                            + l[2] * H.spin_oldest(0);
        }
        for (unsigned int i = 0; i < dim; ++i)
        {
          b.velocity_old[i]   = v1(i) / sc.velocity;
          b.velocity_older[i] = v2(i) / sc.velocity;
          // The mean DEM force over the step (contact, DLVO, gravity with
          // buoyancy).
          b.external_force[i] = dt_si > 0 ? p.dem_impulse(i) / dt_si / F : 0.;
        }
        b.spin_old   = w1 * sc.time();
        b.spin_older = w2 * sc.time();
        b.external_torque
          = dt_si > 0 ? p.dem_angular_impulse(0) / dt_si / (F * sc.length) : 0.;
      }
      mark_sealed_pores(b.centre, b.radius, p.id, sealed_by);
      bodies.push_back(b);
      if (b.free && p.contacted)
        add_wall_contacts(k, bodies.back());

      // The cells within delta of the surface stay active: the fluid the
      // particle may uncover in the next two steps (with Extension region
      // = body, every cell inside: delta beyond the diameter).
      const double speed = std::max(b.velocity.norm(), b.velocity_old.norm());
      Disk<dim>    d{k,
                  b.centre,
                  b.radius,
                  prm.extend_whole_body
                       ? 2 * b.radius
                       : prm.extension_factor * speed * dt + 1e-3 * b.radius};
      disks.push_back(d);
      if (domain.parameters().lateral_boundary == LateralBoundary::periodic)
      {
        // Images across the periodic sides y = 0 and y = height.
        const double reach = b.radius;
        if (d.centre[1] < reach)
        {
          disks.push_back(d);
          disks.back().centre[1] += domain.height;
        }
        if (d.centre[1] > domain.height - reach)
        {
          disks.push_back(d);
          disks.back().centre[1] -= domain.height;
        }
      }
    }
    check_not_sealed(sealed_by);
    add_pair_contacts(bodies);
    cut_cells.update(flow.get_space().triangulation,
                     bodies,
                     disks,
                     mesh_changed);
  }

  template <int dim>
  void
  ParticleCoupling<dim>::add_wall_contacts(const unsigned int k,
                                           ImmersedBody<dim> &body) const
  {
    // The wall bodies the particle overlaps at the end of the DEM's step
    // (the DEM's last evaluation): normal towards the wall, whose velocity
    // is zero.
    const auto &p     = system->particles()[k];
    const auto &walls = system->walls();
    for (unsigned int w = 0; w < walls.n_bodies(); ++w)
    {
      if (!(p.wall_contacts & (1u << w)))
        continue;
      const auto d = walls.distance(w, p.position);
      if (d.distance >= p.radius)
        continue;
      ContactConstraint<dim> c;
      c.partner = -1;
      for (unsigned int i = 0; i < dim; ++i)
        c.normal[i] = d.normal(i);
      c.normal_velocity = c.normal * body.velocity; // the DEM's
      body.contacts.push_back(c);
    }
  }

  template <int dim>
  void
  ParticleCoupling<dim>::add_pair_contacts(
    std::vector<ImmersedBody<dim>> &bodies) const
  {
    // Overlapping pairs at the end of the DEM's step, at least one of them
    // free (only particles that touched something in the step can
    // overlap): the constraint on (V_i - V_j).n, n from i to j, at the
    // free body of lower index.
    const auto &ps = system->particles();
    for (unsigned int i = 0; i < ps.size(); ++i)
    {
      if (!ps[i].contacted)
        continue;
      for (unsigned int j = i + 1; j < ps.size(); ++j)
      {
        if (!ps[j].contacted || (!bodies[i].free && !bodies[j].free))
          continue;
        const dem::Vector<dim> d
          = system->periodicity().difference(ps[i].position, ps[j].position);
        const double dist = d.norm();
        if (dist >= ps[i].radius + ps[j].radius || dist == 0)
          continue;
        ContactConstraint<dim> c;
        const bool             at_i = bodies[i].free;
        c.partner                   = at_i ? j : i;
        for (unsigned int l = 0; l < dim; ++l)
          c.normal[l] = (at_i ? 1. : -1.) * d(l) / dist;
        const auto &self  = bodies[at_i ? i : j];
        const auto &other = bodies[at_i ? j : i];
        c.normal_velocity = c.normal * (self.velocity - other.velocity);
        bodies[at_i ? i : j].contacts.push_back(c);
      }
    }
  }

  template <int dim>
  void
  ParticleCoupling<dim>::correct()
  {
    const auto    &states = flow.immersed_body_states();
    const Scaling &sc     = domain.scaling();
    const double   F      = sc.force_per_depth();
    auto          &ps     = system->mutable_particles();
    AssertThrow(states.size() == ps.size(),
                ExcMessage("particle count changed during the flow solve"));
    for (unsigned int k = 0; k < ps.size(); ++k)
    {
      auto       &p = ps[k];
      const auto &s = states[k];
      History     h;
      const auto  old = history.find(p.id);
      h.velocity_older
        = old != history.end() ? old->second.velocity_old : p.velocity;
      h.spin_older
        = old != history.end() ? old->second.spin_old : p.angular_velocity;
      h.velocity_oldest
        = old != history.end() ? old->second.velocity_older : h.velocity_older;
      h.spin_oldest
        = old != history.end() ? old->second.spin_older : h.spin_older;
      dem::Vector<dim> force;
      // (The disks' torque is about z; a 3D scene has no particles here.)
      dem::AngularVector<dim> torque = dem::AngularVector<dim>::Zero();
      for (unsigned int i = 0; i < dim; ++i)
        force(i) = s.force[i] * F;
      torque(0)                  = s.torque * F * sc.length;
      const bool finite_velocity = std::isfinite(s.velocity[0])
                                   && std::isfinite(s.velocity[1])
                                   && std::isfinite(s.spin);
      if (!force.allFinite() || !std::isfinite(torque(0)) || !finite_velocity)
      {
        const double       t_si = flow.get_time() * sc.time();
        std::ostringstream m;
        m << std::setprecision(10) << "particle " << p.id << " at ("
          << p.position(0) << ", " << p.position(1) << ") m: the hydrodynamic "
          << (!force.allFinite()          ? "force"
              : !std::isfinite(torque(0)) ? "torque"
                                          : "velocity")
          << " from the flow solve is not finite (NaN or Inf) at t = " << t_si
          << " s (time step " << (dt_si > 0 ? std::llround(t_si / dt_si) : 0)
          << "); force (" << force.transpose() << ") N/m";
        throw std::runtime_error(m.str());
      }
      if (released && p.motion == dem::MotionType::free)
      {
        for (unsigned int i = 0; i < dim; ++i)
          p.velocity(i) = s.velocity[i] * sc.velocity;
        p.angular_velocity(0) = s.spin / sc.time();
      }
      h.velocity_old               = p.velocity;
      h.spin_old                   = p.angular_velocity;
      history[p.id]                = h;
      auto &particle               = system->mutable_particles()[k];
      particle.hydrodynamic_force  = force;
      particle.hydrodynamic_torque = torque;
      budget[0].second             = std::max(budget[0].second, force.norm());
    }
    // Forget the particles that left.
    for (auto it = history.begin(); it != history.end();)
    {
      bool present = false;
      for (const auto &p : ps)
        present = present || p.id == it->first;
      it = present ? std::next(it) : history.erase(it);
    }
  }

  template <int dim>
  double
  ParticleCoupling<dim>::step_error(const Clock &clock) const
  {
    if (!clock.has_error_estimate() || !released)
      return 0;
    const auto    &states = flow.immersed_body_states();
    const Scaling &sc     = domain.scaling();
    const auto    &ps     = system->particles();
    const auto    &q      = clock.predictor();
    double         error  = 0;
    for (unsigned int k = 0; k < ps.size() && k < states.size(); ++k)
    {
      const auto &p = ps[k];
      const auto  h = history.find(p.id);
      if (p.motion != dem::MotionType::free || h == history.end())
        continue;
      const History   &H = h->second;
      dem::Vector<dim> V;
      for (unsigned int i = 0; i < dim; ++i)
        V(i) = states[k].velocity[i] * sc.velocity;
      const dem::Vector<dim> e = V - q[0] * H.velocity_old
                                 - q[1] * H.velocity_older
                                 - q[2] * H.velocity_oldest;
      const double spin   = states[k].spin / sc.time();
      const double e_spin = (spin - q[0] * H.spin_old(0)
                             - q[1] * H.spin_older(0) - q[2] * H.spin_oldest(0))
                            * p.radius;
      const double scale = std::max(V.norm(), sc.velocity);
      error              = std::max(error,
                       std::abs(clock.error_factor())
                         * std::hypot(e.norm(), e_spin) / scale);
    }
    return error;
  }

  template <int dim>
  double
  ParticleCoupling<dim>::step_limit(const double courant) const
  {
    double      limit = std::numeric_limits<double>::infinity();
    const auto &ps    = system->particles();
    if (!released || ps.empty())
      return limit;
    // The cut cells' size.
    const double h
      = Utilities::MPI::min(cut_cells.smallest_cut_cell_size(),
                            flow.get_space().triangulation.get_communicator())
        * domain.scaling().length;
    const double t_contact = system->substep_info().contact_duration;
    for (unsigned int i = 0; i < ps.size(); ++i)
    {
      const auto &a = ps[i];
      if (a.motion != dem::MotionType::free)
        continue;
      const double speed = a.velocity.norm();
      if (courant > 0 && speed > 0 && h > 0)
        limit = std::min(limit, courant * h / speed);
      // Approach to the walls and to the other particles.
      const double wall_gap
        = system->walls().min_distance(a.position) - a.radius;
      if (wall_gap > 0 && speed > 0)
        limit = std::min(limit, std::max(0.5 * wall_gap / speed, t_contact));
      for (unsigned int j = 0; j < ps.size(); ++j)
      {
        if (j == i)
          continue;
        const auto            &b   = ps[j];
        const dem::Vector<dim> d   = b.position - a.position;
        const double           gap = d.norm() - a.radius - b.radius;
        const double closing = (a.velocity - b.velocity).dot(d) / d.norm();
        if (gap > 0 && closing > 0)
          limit = std::min(limit, std::max(0.5 * gap / closing, t_contact));
      }
    }
    return limit;
  }

  template <int dim>
  Vector<float>
  ParticleCoupling<dim>::cell_fraction() const
  {
    const auto f = cut_cells.covered_fraction(flow.get_space().triangulation);
    return Vector<float>(f.begin(), f.end());
  }

  template <int dim>
  double
  ParticleCoupling<dim>::kinetic_energy() const
  {
    double e = 0;
    for (const auto &p : system->particles())
      e += 0.5 * p.mass * p.velocity.squaredNorm()
           + 0.5 * p.inertia * p.angular_velocity.squaredNorm();
    return e;
  }

  template <int dim>
  void
  ParticleCoupling<dim>::write_particles(std::ostream &out,
                                         const double  time_si,
                                         const bool    header) const
  {
    const auto names = system->active_model_names();
    if (header)
    {
      out << "time,id,d,x,y,vx,vy,omega,fh_x,fh_y,th,place,pore";
      for (const auto &n : names)
      {
        std::string c = n;
        for (auto &ch : c)
          if (ch == ' ')
            ch = '_';
        out << ",f_" << c << "_x,f_" << c << "_y";
      }
      out << '\n';
    }
    out << std::setprecision(10);
    const auto &ps = system->particles();
    for (std::size_t k = 0; k < ps.size(); ++k)
    {
      const auto &p = ps[k];
      out << time_si << ',' << p.id << ',' << 2 * p.radius << ','
          << p.position(0) << ',' << p.position(1) << ',' << p.velocity(0)
          << ',' << p.velocity(1) << ',' << p.angular_velocity(0) << ','
          << p.hydrodynamic_force(0) << ',' << p.hydrodynamic_force(1) << ','
          << p.hydrodynamic_torque(0);
      // Where it is relative to the membrane (Domain::place_of).
      Point<dim> centre;
      for (unsigned int i = 0; i < dim; ++i)
        centre[i] = p.position(i) / domain.scaling().length;
      const auto [place, pore]
        = domain.place_of(centre, p.radius / domain.scaling().length);
      out << ',' << static_cast<int>(place) << ',' << pore;
      for (unsigned int m = 0; m < names.size(); ++m)
      {
        const auto &f = system->model_forces(m);
        if (k < f.size())
          out << ',' << f[k](0) << ',' << f[k](1);
        else
          out << ",0,0";
      }
      out << '\n';
    }
    out.flush();
  }

  template <int dim>
  std::vector<std::pair<std::string, double>>
  ParticleCoupling<dim>::force_budget() const
  {
    return budget;
  }

  template class ParticleCoupling<2>;
  template class ParticleCoupling<3>;
} // namespace permeate
