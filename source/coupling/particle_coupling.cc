// The immersed-boundary coupling of rigid particles and the flow; the scheme
// is described in include/permeate/coupling/particle_coupling.h and
// doc/coupling.md.
#include <permeate/coupling/particle_coupling.h>
#include <permeate/geometry/cell_box.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/hp/q_collection.h>

#include <deal.II/non_matching/quadrature_generator.h>

#include <cmath>
#include <iomanip>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    dem::MembraneGeometry<2>
    membrane_geometry(const Parameters &prm, const Domain<2> &domain)
    {
      dem::MembraneGeometry<2> g;
      const double             L = domain.scaling().length;
      g.lengths(0)               = domain.length * L;
      g.lengths(1)               = domain.height * L;
      g.has_membrane             = prm.has_membrane();
      if (g.has_membrane)
      {
        g.membrane_x0 = domain.x0 * L;
        g.membrane_x1 = domain.x1 * L;
        g.pore_y0     = domain.y0 * L;
        g.pore_y1     = domain.y1 * L;
      }
      g.lateral = prm.lateral_boundary == LateralBoundary::periodic
                    ? dem::LateralBoundary::periodic
                  : prm.lateral_boundary == LateralBoundary::no_slip
                    ? dem::LateralBoundary::no_slip_wall
                    : dem::LateralBoundary::slip_wall;
      return g;
    }
    /// The disk |x - c| - r as a level set on the unit cell of an
    /// axis-aligned box: x = lo + xi (hi - lo). Value, gradient and Hessian,
    /// as NonMatching::QuadratureGenerator needs them.
    template <int dim>
    class UnitCellDisk : public Function<dim>
    {
    public:
      UnitCellDisk(const BoundingBox<dim> &box,
                   const Point<dim>       &c,
                   const double            r)
          : lo(box.get_boundary_points().first)
          , c(c)
          , r(r)
      {
        for (unsigned int d = 0; d < dim; ++d)
          h[d] = box.upper_bound(d) - box.lower_bound(d);
      }
      double
      value(const Point<dim> &xi, const unsigned int = 0) const override
      {
        return x_minus_c(xi).norm() - r;
      }
      Tensor<1, dim>
      gradient(const Point<dim> &xi, const unsigned int = 0) const override
      {
        const Tensor<1, dim> y = x_minus_c(xi);
        const double         n = std::max(y.norm(), 1e-300);
        Tensor<1, dim>       g;
        for (unsigned int d = 0; d < dim; ++d)
          g[d] = y[d] / n * h[d];
        return g;
      }
      SymmetricTensor<2, dim>
      hessian(const Point<dim> &xi, const unsigned int = 0) const override
      {
        const Tensor<1, dim>    y = x_minus_c(xi);
        const double            n = std::max(y.norm(), 1e-300);
        SymmetricTensor<2, dim> H;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            H[i][j] = h[i] * h[j]
                      * ((i == j ? 1. / n : 0.) - y[i] * y[j] / (n * n * n));
        return H;
      }

    private:
      Tensor<1, dim>
      x_minus_c(const Point<dim> &xi) const
      {
        Tensor<1, dim> y;
        for (unsigned int d = 0; d < dim; ++d)
          y[d] = lo[d] + xi[d] * h[d] - c[d];
        return y;
      }
      Point<dim>     lo;
      Point<dim>     c;
      double         r;
      Tensor<1, dim> h;
    };
  } // namespace

  template <int dim>
  bool
  ParticleCoupling<dim>::cut_quadrature(const BoundingBox<dim>       &box,
                                        std::vector<Quadrature<dim>> &rules,
                                        std::vector<unsigned int> &bodies) const
  {
    if (prm.particles.indicator != IndicatorType::cut_cell)
      return false;
    rules.clear();
    bodies.clear();
    const unsigned int n_q = flow.get_dof_handler().get_fe().degree + 2;
    for (unsigned int k = 0; k < disks.size(); ++k)
    {
      const auto &d = disks[k];
      // Distances from the centre to the nearest and farthest box points.
      double near = 0, far = 0;
      for (unsigned int i = 0; i < dim; ++i)
      {
        const double a = box.lower_bound(i) - d.centre[i];
        const double b = d.centre[i] - box.upper_bound(i);
        const double e = std::max({a, 0., b});
        near += e * e;
        const double f = std::max(std::abs(a), std::abs(b));
        far += f * f;
      }
      if (std::sqrt(near) >= d.radius)
        continue;
      if (std::sqrt(far) <= d.radius)
        rules.emplace_back(QGauss<dim>(n_q)); // the cell lies inside
      else
      {
        const hp::QCollection<1>              q1d(QGauss<1>{n_q});
        NonMatching::QuadratureGenerator<dim> generator(q1d);
        BoundingBox<dim> unit(std::make_pair(Point<dim>(), Point<dim>()));
        Point<dim>       one;
        for (unsigned int i = 0; i < dim; ++i)
          one[i] = 1;
        unit = BoundingBox<dim>(std::make_pair(Point<dim>(), one));
        generator.generate(UnitCellDisk<dim>(box, d.centre, d.radius), unit);
        if (generator.get_inside_quadrature().size() == 0)
          continue;
        rules.push_back(generator.get_inside_quadrature());
      }
      bodies.push_back(k);
    }
    return true;
  }

  template <int dim>
  double
  ParticleCoupling<dim>::inside_weight() const
  {
    const double eps = prm.particles.penalty_time_ratio;
    return eps == 0 ? 1. : 1 - std::exp(-1. / eps);
  }

  template <int dim>
  Tensor<1, dim>
  ParticleCoupling<dim>::body_target(const unsigned int b,
                                     const Point<dim>  &x) const
  {
    const auto          &d = disks[b];
    const Tensor<1, dim> r = x - d.centre;
    Tensor<1, dim>       t = d.velocity;
    t[0] -= d.spin * r[1];
    t[1] += d.spin * r[0];
    return t;
  }

  template <int dim>
  Tensor<1, dim>
  ParticleCoupling<dim>::body_value(const unsigned int b,
                                    const Point<dim>  &x) const
  {
    const auto          &d = disks[b];
    const Tensor<1, dim> r = x - d.centre;
    Tensor<1, dim>       f = d.force_density;
    f[0] -= d.torque_density * r[1];
    f[1] += d.torque_density * r[0];
    return f;
  }

  template <int dim>
  ParticleCoupling<dim>::ParticleCoupling(const Parameters        &prm,
                                          const Domain<dim>       &domain,
                                          NavierStokesSolver<dim> &flow,
                                          TimerOutput             &timer)
      : prm(prm)
      , domain(domain)
      , flow(flow)
      , timer(timer)
  {
    const auto &pp = prm.particles;
    try
    {
      system = std::make_unique<dem::ParticleSystem<dim>>(
        pp.dem, membrane_geometry(prm, domain));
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
        system->add_particle(p);
      }
    }
    catch (const std::invalid_argument &e)
    {
      throw InputError(std::string("invalid particle input: ") + e.what());
    }

    set_indicator_width_from_mesh();

    budget.emplace_back("hydrodynamic", 0.);
    for (const auto &name : system->active_model_names())
      budget.emplace_back(name, 0.);
  }

  template <int dim>
  void
  ParticleCoupling<dim>::set_indicator_width_from_mesh()
  {
    // The smallest cell size sets the width of the smoothed indicator.
    double h_min = std::numeric_limits<double>::max();
    for (const auto &cell : flow.get_triangulation().active_cell_iterators())
      if (cell->is_locally_owned())
        h_min = std::min(h_min, cell->minimum_vertex_distance());
    h_min
      = Utilities::MPI::min(h_min, flow.get_dof_handler().get_communicator());
    half_width = prm.particles.indicator == IndicatorType::smoothed
                   ? 0.5 * prm.particles.smoothing_width * h_min
                   : 0.;
  }

  template <int dim>
  double
  ParticleCoupling<dim>::indicator(const double d) const
  {
    if (half_width == 0)
      return d <= 0 ? 1. : 0.;
    if (d <= -half_width)
      return 1;
    if (d >= half_width)
      return 0;
    return 0.5 * (1 - std::sin(0.5 * numbers::PI * d / half_width));
  }

  template <int dim>
  void
  ParticleCoupling<dim>::update_geometry()
  {
    const Scaling &sc = domain.scaling();
    disks.clear();
    unsigned int owner = 0;
    for (const auto &p : system->particles())
    {
      Disk d;
      for (unsigned int i = 0; i < dim; ++i)
      {
        d.centre[i]   = p.position(i) / sc.length;
        d.velocity[i] = p.velocity(i) / sc.velocity;
      }
      d.radius     = p.radius / sc.length;
      d.spin       = p.angular_velocity(0) * sc.time();
      const auto m = memory.find(p.id);
      const auto v = moments.find(p.id);
      if (m != memory.end() && v != moments.end() && v->second.first > 0)
      {
        const double F = sc.force_per_depth(), T = F * sc.length;
        for (unsigned int i = 0; i < dim; ++i)
          d.force_density[i] = -m->second.first(i) / F / v->second.first;
        d.torque_density = -m->second.second(0) / T / v->second.second;
      }
      d.owner = owner++;
      disks.push_back(d);
      if (prm.lateral_boundary == LateralBoundary::periodic)
      {
        // Images across the periodic sides y = 0 and y = height.
        const double reach = d.radius + half_width;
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
  }

  template <int dim>
  bool
  ParticleCoupling<dim>::touches(const BoundingBox<dim> &box) const
  {
    for (const auto &d : disks)
    {
      double s = 0;
      for (unsigned int i = 0; i < dim; ++i)
      {
        const double e = std::max({box.lower_bound(i) - d.centre[i],
                                   0.,
                                   d.centre[i] - box.upper_bound(i)});
        s += e * e;
      }
      if (std::sqrt(s) < d.radius + half_width)
        return true;
    }
    return false;
  }

  template <int dim>
  double
  ParticleCoupling<dim>::weight(const Point<dim> &x,
                                Tensor<1, dim>   &target) const
  {
    double chi = 0;
    for (unsigned int k = 0; k < disks.size(); ++k)
    {
      const double c = indicator(x.distance(disks[k].centre) - disks[k].radius);
      if (c > chi)
      {
        chi    = c;
        target = body_target(k, x);
      }
    }
    if (chi == 0)
      return 0;
    const double eps = prm.particles.penalty_time_ratio;
    // The penalty (1/eps) chi (u - u_p) integrated exactly over one step.
    return eps == 0 ? chi : 1 - std::exp(-chi / eps);
  }

  template <int dim>
  Tensor<1, dim>
  ParticleCoupling<dim>::value(const Point<dim> &x) const
  {
    Tensor<1, dim> f;
    for (unsigned int k = 0; k < disks.size(); ++k)
    {
      const double chi
        = indicator(x.distance(disks[k].centre) - disks[k].radius);
      if (chi != 0)
        f += chi * body_value(k, x);
    }
    return f;
  }

  template <int dim>
  void
  ParticleCoupling<dim>::initialize()
  {
    flow.set_body_force(this);
    update_geometry();
    if (!disks.empty())
      flow.apply_forcing(*this);
  }

  template <int dim>
  void
  ParticleCoupling<dim>::compute_hydrodynamic_forces(const double dt)
  {
    TimerOutput::Scope t(timer, "particle forces");
    const unsigned int n           = disks.size();
    const unsigned int n_particles = system->particles().size();
    const auto        &dh          = flow.get_dof_handler();
    // Per particle: int chi, int chi u^ (dim), int chi |r|^2,
    // int chi r x u^ (non-dimensional).
    const unsigned int               nv = dim + 3;
    std::vector<double>              sums(nv * n_particles, 0.);
    const QGauss<dim>                quadrature(dh.get_fe().degree + 2);
    FEValues<dim>                    fv(flow.get_mapping(),
                     dh.get_fe(),
                     quadrature,
                     update_values | update_quadrature_points
                       | update_JxW_values);
    const unsigned int               nq = quadrature.size();
    std::vector<Tensor<1, dim>>      u_new(nq);
    const FEValuesExtractors::Vector velocities(0);
    for (const auto &cell : dh.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        std::vector<Quadrature<dim>> rules;
        std::vector<unsigned int>    bodies;
        if (cut_quadrature(cell_bounding_box<dim>(cell), rules, bodies))
        {
          // Exact integration over the parts of the cell inside each disk.
          for (unsigned int m = 0; m < rules.size(); ++m)
          {
            FEValues<dim> fc(flow.get_mapping(),
                             dh.get_fe(),
                             rules[m],
                             update_values | update_quadrature_points
                               | update_JxW_values);
            fc.reinit(cell);
            std::vector<Tensor<1, dim>> uc(fc.n_quadrature_points);
            fc[velocities].get_function_values(flow.get_solution(), uc);
            const auto &d = disks[bodies[m]];
            double     *s = &sums[nv * d.owner];
            for (unsigned int q = 0; q < fc.n_quadrature_points; ++q)
            {
              const double         w = fc.JxW(q);
              const Tensor<1, dim> r = fc.quadrature_point(q) - d.centre;
              s[0] += w;
              for (unsigned int i = 0; i < dim; ++i)
                s[1 + i] += w * uc[q][i];
              s[dim + 1] += w * r.norm_square();
              s[dim + 2] += w * (r[0] * uc[q][1] - r[1] * uc[q][0]);
            }
          }
          continue;
        }
        const Point<dim> c      = cell->center();
        const double     rad    = cell->diameter() / 2;
        bool             reinit = false;
        for (unsigned int k = 0; k < n; ++k)
        {
          const auto &d = disks[k];
          if (c.distance(d.centre) > d.radius + half_width + rad)
            continue;
          if (!reinit)
          {
            fv.reinit(cell);
            fv[velocities].get_function_values(flow.get_solution(), u_new);
            reinit = true;
          }
          double *s = &sums[nv * d.owner];
          for (unsigned int q = 0; q < nq; ++q)
          {
            const Point<dim> &x   = fv.quadrature_point(q);
            const double      chi = indicator(x.distance(d.centre) - d.radius);
            if (chi == 0)
              continue;
            const double         w = chi * fv.JxW(q);
            const Tensor<1, dim> r = x - d.centre;
            s[0] += w;
            for (unsigned int i = 0; i < dim; ++i)
              s[1 + i] += w * u_new[q][i];
            s[dim + 1] += w * r.norm_square();
            s[dim + 2] += w * (r[0] * u_new[q][1] - r[1] * u_new[q][0]);
          }
        }
      }
    Utilities::MPI::sum(sums, dh.get_communicator(), sums);

    const Scaling &sc    = domain.scaling();
    const double   rho   = sc.density;
    const double   L     = sc.length;
    const double   dt_si = dt * sc.time();
    const auto    &ps    = system->particles();
    for (unsigned int k = 0; k < n_particles; ++k)
    {
      const double *s               = &sums[nv * k];
      const auto   &p               = ps[k];
      moments[p.id]                 = {s[0], s[dim + 1]};
      dem::Vector<dim>        F_old = dem::Vector<dim>::Zero();
      dem::AngularVector<dim> T_old = dem::AngularVector<dim>::Zero();
      if (const auto m = memory.find(p.id); m != memory.end())
      {
        F_old = m->second.first;
        T_old = m->second.second;
      }
      dem::Vector<dim>        F;
      dem::AngularVector<dim> T;
      if (s[0] <= 0)
      {
        F.setZero();
        T.setZero();
      }
      else
      {
        // SI: internal fluid mass and moment of inertia (per unit
        // depth), its mean velocity and spin after the fluid step.
        const double     M_f = rho * s[0] * L * L;
        const double     I_f = rho * s[dim + 1] * L * L * L * L;
        dem::Vector<dim> U_hat;
        for (unsigned int i = 0; i < dim; ++i)
          U_hat(i) = s[1 + i] / s[0] * sc.velocity;
        const double W_hat = s[dim + 2] / s[dim + 1] / sc.time();
        if (p.motion == dem::MotionType::free)
        {
          const double a = p.mass / (p.mass + M_f);
          const double b = p.inertia / (p.inertia + I_f);
          F              = a * F_old + a * M_f * (U_hat - p.velocity) / dt_si;
          T(0)
            = b * T_old(0) + b * I_f * (W_hat - p.angular_velocity(0)) / dt_si;
        }
        else
        {
          // Held (or prescribed) particles: the force needed to keep
          // the internal fluid in the prescribed motion.
          F    = F_old + M_f * (U_hat - p.velocity) / dt_si;
          T(0) = T_old(0) + I_f * (W_hat - p.angular_velocity(0)) / dt_si;
        }
      }
      memory[p.id] = {F, T};
      system->set_hydrodynamics(k, F, T);
      budget[0].second = std::max(budget[0].second, F.norm());
    }
  }

  template <int dim>
  void
  ParticleCoupling<dim>::step(const double dt_si)
  {
    if (!disks.empty())
      compute_hydrodynamic_forces(flow.get_time_step());
    {
      TimerOutput::Scope t(timer, "DEM");
      system->advance(dt_si);
      for (unsigned int m = 1; m < budget.size(); ++m)
        for (const auto &f : system->model_forces(m - 1))
          budget[m].second = std::max(budget[m].second, f.norm());
    }
    update_geometry();
    if (!disks.empty())
      flow.apply_forcing(*this);
  }

  template <int dim>
  double
  ParticleCoupling<dim>::chi(const Point<dim> &x) const
  {
    double c = 0;
    for (const auto &d : disks)
      c = std::max(c, indicator(x.distance(d.centre) - d.radius));
    return c;
  }

  template <int dim>
  template <typename Kernel>
  void
  ParticleCoupling<dim>::integrate_over_particles(
    const Quadrature<dim> &quadrature,
    const UpdateFlags      flags,
    const Kernel          &kernel) const
  {
    const auto   &dh = flow.get_dof_handler();
    FEValues<dim> fv(flow.get_mapping(),
                     dh.get_fe(),
                     quadrature,
                     flags | update_quadrature_points | update_JxW_values);
    const auto    one          = [](const Point<dim> &) { return 1.; };
    const auto    indicator_at = [&](const Point<dim> &x) { return chi(x); };
    for (const auto &cell : dh.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const auto box = cell_bounding_box<dim>(cell);
        if (!touches(box))
          continue;
        std::vector<Quadrature<dim>> rules;
        std::vector<unsigned int>    bodies;
        if (cut_quadrature(box, rules, bodies))
        {
          for (const auto &rule : rules)
          {
            FEValues<dim> fc(flow.get_mapping(),
                             dh.get_fe(),
                             rule,
                             flags | update_quadrature_points
                               | update_JxW_values);
            fc.reinit(cell);
            kernel(cell, fc, one);
          }
          continue;
        }
        fv.reinit(cell);
        kernel(cell, fv, indicator_at);
      }
  }

  template <int dim>
  Vector<float>
  ParticleCoupling<dim>::cell_fraction() const
  {
    Vector<float> fraction(flow.get_triangulation().n_active_cells());
    integrate_over_particles(QGauss<dim>(3),
                             update_default,
                             [&](const auto &cell, const auto &f, const auto &c)
                             {
                               double inside = 0;
                               for (unsigned int q = 0;
                                    q < f.n_quadrature_points;
                                    ++q)
                                 inside += c(f.quadrature_point(q)) * f.JxW(q);
                               fraction[cell->active_cell_index()]
                                 += inside / cell->measure();
                             });
    return fraction;
  }

  template <int dim>
  std::array<double, 3>
  ParticleCoupling<dim>::energy_terms() const
  {
    const FEValuesExtractors::Vector velocities(0);
    // chi-weighted 1/2 |u|^2 and 2 nu eps(u) : eps(u).
    double sums[2] = {0, 0};
    integrate_over_particles(
      QGauss<dim>(flow.get_dof_handler().get_fe().degree + 2),
      update_values | update_gradients,
      [&](const auto &, const auto &f, const auto &c)
      {
        std::vector<Tensor<1, dim>> u(f.n_quadrature_points);
        std::vector<Tensor<2, dim>> g(f.n_quadrature_points);
        f[velocities].get_function_values(flow.get_solution(), u);
        f[velocities].get_function_gradients(flow.get_solution(), g);
        for (unsigned int q = 0; q < f.n_quadrature_points; ++q)
        {
          const double                  w = c(f.quadrature_point(q)) * f.JxW(q);
          const SymmetricTensor<2, dim> e = symmetrize(g[q]);
          sums[0] += 0.5 * u[q].norm_square() * w;
          sums[1] += 2 * flow.viscosity() * (e * e) * w;
        }
      });
    Utilities::MPI::sum(sums, flow.get_dof_handler().get_communicator(), sums);
    const Scaling &sc = domain.scaling();
    const double   U = sc.velocity, L = sc.length, rho = sc.density;
    double         particle_energy = 0;
    for (const auto &p : system->particles())
      particle_energy += 0.5 * p.mass * p.velocity.squaredNorm()
                         + 0.5 * p.inertia * p.angular_velocity.squaredNorm();
    return {{particle_energy,
             sums[0] * rho * U * U * L * L,
             sums[1] * rho * U * U * U * L}};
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
      out << "time,id,x,y,vx,vy,omega,fh_x,fh_y,th";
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
      out << time_si << ',' << p.id << ',' << p.position(0) << ','
          << p.position(1) << ',' << p.velocity(0) << ',' << p.velocity(1)
          << ',' << p.angular_velocity(0) << ',' << p.hydrodynamic_force(0)
          << ',' << p.hydrodynamic_force(1) << ',' << p.hydrodynamic_torque(0);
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
} // namespace permeate
