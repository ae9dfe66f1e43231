// The body-fitted particle reference; the equations, the modes and the
// units are described in include/permeate/reference/body_fitted_particle.h.
#include <permeate/fluid/flow_integrals.h>
#include <permeate/fluid/navier_stokes.h>
#include <permeate/geometry/particle_mesh.h>
#include <permeate/io/output.h>
#include <permeate/reference/body_fitted_particle.h>

#include <deal.II/base/quadrature.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <deal.II/numerics/rtree.h>

#include <deal.II/lac/full_matrix.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();

    /// (F_x, F_y, T) or (V_x, V_y, omega), non-dimensional.
    using Triple = std::array<double, 3>;

    template <int dim>
    RigidMotion<dim>
    rigid(const Point<dim> &centre, const Triple &w)
    {
      RigidMotion<dim> m;
      m.centre      = centre;
      m.velocity[0] = w[0];
      m.velocity[1] = w[1];
      m.spin        = w[2];
      return m;
    }

    /// Force and torque of the fluid on the particle (volume form).
    template <int dim>
    Triple
    particle_load(const NavierStokesSolver<dim> &solver, const Point<dim> &X)
    {
      Triple f;
      for (unsigned int j = 0; j < 3; ++j)
      {
        Triple e = {{0, 0, 0}};
        e[j]     = 1;
        f[j]     = FlowIntegrals<dim>(solver).rigid_motion_functional(
          BoundaryIds::particle, rigid(X, e));
      }
      return f;
    }

    /// Steady solve with the particle moving with @p w; its load.
    template <int dim>
    Triple
    solve_with_motion(NavierStokesSolver<dim> &solver,
                      const Point<dim>        &X,
                      const Triple            &w)
    {
      solver.set_particle_motion(rigid(X, w));
      solver.solve_steady();
      return particle_load(solver, X);
    }

    /// The Stokes resistance matrix R_ij = F_i(e_j) - F0_i by linearity:
    /// the base problem and three unit motions, one factorisation (the
    /// Stokes operator is constant; only the boundary data change).
    template <int dim>
    FullMatrix<double>
    stokes_resistance(NavierStokesSolver<dim> &solver,
                      const Point<dim>        &X,
                      Triple                  &F0)
    {
      F0 = solve_with_motion(solver, X, {{0, 0, 0}});
      FullMatrix<double> R(3, 3);
      for (unsigned int j = 0; j < 3; ++j)
      {
        Triple e        = {{0, 0, 0}};
        e[j]            = 1;
        const Triple Fj = solve_with_motion(solver, X, e);
        for (unsigned int i = 0; i < 3; ++i)
          R(i, j) = Fj[i] - F0[i];
      }
      return R;
    }

    /// x = A^-1 b for the 3x3 resistance matrix.
    Triple
    solve3(const FullMatrix<double> &A, const Triple &b)
    {
      FullMatrix<double> inverse(3, 3);
      inverse.invert(A);
      Triple x = {{0, 0, 0}};
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          x[i] += inverse(i, j) * b[j];
      return x;
    }

    double
    norm3(const Triple &a)
    {
      return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    }

    /// The points and weights of sampled_plane_mean()'s rule on the plane
    /// x = xp, a < y < b, without the chord inside the particle.
    template <int dim>
    void
    plane_sample_rule(const Domain<dim>       &domain,
                      const double             xp,
                      const double             a,
                      const double             b,
                      std::vector<Point<dim>> &points,
                      std::vector<double>     &weights)
    {
      std::vector<std::pair<double, double>> pieces = {{a, b}};
      const double dx = xp - domain.particle_centre[0];
      const double r  = domain.particle_diameter / 2;
      if (domain.has_particle() && std::abs(dx) < r)
      {
        const double c = std::sqrt(r * r - dx * dx);
        const double Y = domain.particle_centre[1];
        pieces         = {{a, std::max(a, Y - c)}, {std::min(b, Y + c), b}};
      }
      const double g[3]  = {-std::sqrt(0.6), 0., std::sqrt(0.6)};
      const double gw[3] = {5. / 9, 8. / 9, 5. / 9};
      for (const auto &[lo, hi] : pieces)
      {
        if (!(hi > lo))
          continue;
        const unsigned int n = std::max(50., 2000. * (hi - lo) / (b - a));
        for (unsigned int k = 0; k < n; ++k)
          for (unsigned int q = 0; q < 3; ++q)
          {
            const double s  = (k + 0.5 + 0.5 * g[q]) / n;
            const double ds = 0.5 * gw[q] / n;
            points.emplace_back(xp,
                                lo + (hi - lo) * (3 * s * s - 2 * s * s * s));
            weights.push_back((hi - lo) * 6 * s * (1 - s) * ds);
          }
      }
    }

    /// Mean pressure [Pa] and flux [m^2/s] over the fluid part of the plane
    /// x = xp, a < y < b (non-dimensional), by sampling: for a plane that
    /// is not fragmented into the mesh (geometry/particle_mesh.h,
    /// plane_is_meshed()). Composite 3-point Gauss rule on 2000
    /// sub-intervals per plane, graded toward the ends (the corners, where
    /// the pressure varies most) by y(s) = a + (b - a)(3 s^2 - 2 s^3); the
    /// chord inside the particle is left out. Collective.
    template <int dim>
    std::pair<double, double>
    sampled_plane_mean(const NavierStokesSolver<dim> &solver,
                       const Domain<dim>             &domain,
                       const double                   xp,
                       const double                   a,
                       const double                   b)
    {
      std::vector<Point<dim>> points;
      std::vector<double>     weights;
      plane_sample_rule(domain, xp, a, b, points, weights);

      const auto               &dh   = solver.get_space().dof_handler;
      const auto               &tria = solver.get_space().triangulation;
      const MPI_Comm            comm = dh.get_communicator();
      const unsigned int        rank = Utilities::MPI::this_mpi_process(comm);
      const unsigned int        n_ranks = Utilities::MPI::n_mpi_processes(comm);
      GridTools::Cache<dim>     cache(tria, solver.get_space().get_mapping());
      std::vector<unsigned int> owner(points.size(), n_ranks);
      std::vector<double>       p(points.size()), u(points.size());
      // Candidate cells from the R-tree of the locally owned cells'
      // bounding boxes (vertex boxes, so a small box around the point
      // allows for the bulge of the curved cells), then the inverse mapping.
      const auto  &tree  = cache.get_locally_owned_cell_bounding_boxes_rtree();
      const double delta = 1e-2 * (b - a);
      std::vector<std::pair<BoundingBox<dim>,
                            typename Triangulation<dim>::active_cell_iterator>>
        hits;
      for (std::size_t i = 0; i < points.size(); ++i)
      {
        Point<dim> lo = points[i], hi = points[i];
        for (unsigned int c = 0; c < dim; ++c)
        {
          lo[c] -= delta;
          hi[c] += delta;
        }
        hits.clear();
        tree.query(boost::geometry::index::intersects(
                     BoundingBox<dim>(std::make_pair(lo, hi))),
                   std::back_inserter(hits));
        for (const auto &hit : hits)
        {
          Point<dim> unit;
          try
          {
            unit = solver.get_space().get_mapping().transform_real_to_unit_cell(
              hit.second, points[i]);
          }
          catch (const typename Mapping<dim>::ExcTransformationFailed &)
          {
            continue;
          }
          if (!GeometryInfo<dim>::is_inside_unit_cell(unit, 1e-10))
            continue;
          const typename DoFHandler<dim>::active_cell_iterator cell(
            &tria, hit.second->level(), hit.second->index(), &dh);
          FEValues<dim> fv(solver.get_space().get_mapping(),
                           dh.get_fe(),
                           Quadrature<dim>(
                             GeometryInfo<dim>::project_to_unit_cell(unit)),
                           update_values);
          fv.reinit(cell);
          std::vector<Vector<double>> v(1, Vector<double>(dim + 1));
          fv.get_function_values(solver.get_solution(), v);
          p[i]     = v[0][dim];
          u[i]     = v[0][0];
          owner[i] = rank;
          break;
        }
      }
      // A point on a cell boundary may be found by several ranks: the
      // lowest one answers.
      std::vector<unsigned int> lowest(points.size());
      MPI_Allreduce(owner.data(),
                    lowest.data(),
                    static_cast<int>(points.size()),
                    MPI_UNSIGNED,
                    MPI_MIN,
                    comm);
      double sums[3] = {0, 0, 0};
      for (std::size_t i = 0; i < points.size(); ++i)
      {
        if (lowest[i] == n_ranks)
          throw std::runtime_error("a sample point of the pore plane lies "
                                   "outside the mesh");
        if (lowest[i] == rank)
        {
          sums[0] += weights[i] * p[i];
          sums[1] += weights[i] * u[i];
        }
        sums[2] += weights[i];
      }
      sums[0] = Utilities::MPI::sum(sums[0], comm);
      sums[1] = Utilities::MPI::sum(sums[1], comm);
      return {sums[0] / sums[2] * domain.scaling().pressure(),
              sums[1] * domain.scaling().flux_per_depth()};
    }

    /// The free particle in Navier-Stokes flow: quasi-Newton on its
    /// rigid motion @p W with the Stokes resistance matrix @p R of the same
    /// mesh as the Jacobian, until the net load (with @p ext) vanishes.
    /// Returns the hydrodynamic load at the final W.
    template <int dim>
    Triple
    free_navier_stokes(const BodyFittedScene   &prm,
                       MPI_Comm                 comm,
                       TimerOutput             &timer,
                       ConditionalOStream      &pcout,
                       NavierStokesSolver<dim> &solver,
                       const Point<dim>        &X,
                       const Triple            &ext,
                       Triple                  &W,
                       FullMatrix<double>      &R,
                       unsigned int            &outer_iterations)
    {
      const BodyFittedParameters &bf = prm.body_fitted;
      Triple                      F;
      // Quasi-Newton on W with the Stokes resistance matrix of the
      // same mesh as the Jacobian: W <- W - R^-1 (F(W) + F_ext).
      BodyFittedScene ps = prm;
      ps.convection      = ConvectionTreatment::off;
      Domain<dim>             stokes_domain(ps,
                                choose_scaling(ps, ps),
                                ps.mesh_particles());
      NavierStokesSolver<dim> stokes_solver(
        ps, stokes_domain, comm, timer, pcout);
      stokes_solver.setup(prm.global_refinements);
      Triple unused;
      R = stokes_resistance(stokes_solver, X, unused);

      F                  = solve_with_motion(solver, X, W);
      const double scale = std::max(norm3(F), 1e-300);
      for (unsigned int it = 1;; ++it)
      {
        const Triple net = {{F[0] + ext[0], F[1] + ext[1], F[2] + ext[2]}};
        if (norm3(net) <= bf.free_tolerance * std::max(scale, 1.))
          break;
        if (it > bf.free_max_iterations)
        {
          std::ostringstream s;
          s << "the free body-fitted particle did not converge in "
            << bf.free_max_iterations
            << " outer iterations (net non-dimensional load " << norm3(net)
            << "); raise `Body-fitted particle/Free iterations'";
          throw std::runtime_error(s.str());
        }
        const Triple dW = solve3(R, net);
        for (unsigned int i = 0; i < 3; ++i)
          W[i] -= dW[i];
        F                = solve_with_motion(solver, X, W);
        outer_iterations = it;
      }

      return F;
    }

    /// The pore-plane means of @p values (tmp_plane, flux): sampled, as a
    /// check of the face integrals where the plane is in the mesh and
    /// instead of them where it is not (a particle touching the plane;
    /// geometry/particle_mesh.h); tmp_plane_sampled added.
    template <int dim>
    void
    use_plane_means(const NavierStokesSolver<dim> &solver,
                    const Domain<dim>             &domain,
                    const FlowDiagnostics<dim>    &diagnostics,
                    NamedValues                   &values)
    {
      // The plane means sampled, as a check of the face integrals where
      // the plane is in the mesh, and instead of them where it is not
      // (a particle touching the plane; geometry/particle_mesh.h).
      std::array<std::pair<double, double>, 2> plane;
      double                                   sampled[2];
      for (unsigned int k = 0; k < 2; ++k)
      {
        const double x = k == 0 ? domain.x0 : domain.x1;
        // One pore (a body-fitted scene of several is refused).
        const PoreSpan pore = domain.pores.front();
        const auto     s
          = sampled_plane_mean(solver, domain, x, pore.lower, pore.upper);
        sampled[k] = s.first;
        plane[k]   = plane_is_meshed(domain, x)
                       ? diagnostics.plane_mean_pressure_and_flux(x,
                                                                pore.lower,
                                                                pore.upper)
                       : s;
      }
      for (auto &[name, value] : values)
        if (name == "tmp_plane")
          value = plane[0].first - plane[1].first;
        else if (name == "flux")
          value = plane[0].second;
      values.emplace_back("tmp_plane_sampled", sampled[0] - sampled[1]);
    }

    double
    value_of(const NamedValues &v, const std::string &name)
    {
      for (const auto &[n, x] : v)
        if (n == name)
          return x;
      return nan;
    }
  } // namespace

  NamedValues
  BodyFittedResult::values() const
  {
    NamedValues v = {{"vx", vx},
                     {"vy", vy},
                     {"omega", omega},
                     {"drag", drag},
                     {"lift", lift},
                     {"torque", torque}};
    for (const auto &d : diagnostics)
      v.push_back(d);
    return v;
  }

  MeshParticles
  BodyFittedScene::mesh_particles() const
  {
    MeshParticles m;
    m.diameter         = particle_diameter;
    m.body_fitted_mesh = true;
    if (!body_fitted.positions.empty())
      m.cut_out = {body_fitted.positions[0]};
    m.mesh_sizes     = body_fitted;
    m.mesh_directory = output_directory;
    return m;
  }

  template <int dim>
  BodyFittedResult
  solve_body_fitted_particle(const BodyFittedScene &prm,
                             MPI_Comm               comm,
                             TimerOutput           &timer,
                             ConditionalOStream    &pcout,
                             FieldWriter<dim>      *fields,
                             const double           field_time)
  {
    Timer wall;
    wall.start();
    BodyFittedResult r;
    r.resistance.fill(nan);
    r.resistance_asymmetry = nan;

    Domain<dim> domain(prm, choose_scaling(prm, prm), prm.mesh_particles());
    NavierStokesSolver<dim> solver(prm, domain, comm, timer, pcout);
    solver.setup(prm.global_refinements);
    const FlowDiagnostics<dim> diagnostics(prm,
                                           prm.postprocessing,
                                           domain,
                                           solver);
    const Scaling             &sc = domain.scaling();
    const double               L = sc.length, U = sc.velocity;
    const double               rho = sc.density;

    const BodyFittedParameters &bf = prm.body_fitted;
    const bool stokes              = prm.convection == ConvectionTreatment::off;
    if (domain.has_particle())
    {
      r.has_particle = true;
      const auto &X  = domain.particle_centre;
      r.x            = X[0] * L;
      r.y            = X[1] * L;
      // Non-dimensional external load and prescribed motion.
      const Triple ext = {{bf.external_force[0] / sc.force_per_depth(),
                           bf.external_force[1] / sc.force_per_depth(),
                           bf.external_torque / (sc.force_per_depth() * L)}};
      Triple       W   = {{0, 0, 0}};
      if (bf.motion == BodyFittedMotion::prescribed)
        W = {{bf.velocity[0] / U, bf.velocity[1] / U, bf.spin * L / U}};

      FullMatrix<double> R;
      Triple             F0;
      if (stokes)
        R = stokes_resistance(solver, X, F0);
      Triple F;
      if (bf.motion == BodyFittedMotion::free)
      {
        if (stokes)
        {
          const Triple b = {{F0[0] + ext[0], F0[1] + ext[1], F0[2] + ext[2]}};
          W              = solve3(R, b);
          for (double &w : W)
            w = -w;
          F = solve_with_motion(solver, X, W);
        }
        else
        {
          F = free_navier_stokes(
            prm, comm, timer, pcout, solver, X, ext, W, R, r.outer_iterations);
        }
        r.force_residual
          = std::hypot(F[0] + ext[0], F[1] + ext[1]) * sc.force_per_depth();
      }
      else
        F = solve_with_motion(solver, X, W);

      r.vx     = W[0] * U;
      r.vy     = W[1] * U;
      r.omega  = W[2] * U / L;
      r.drag   = F[0] * sc.force_per_depth();
      r.lift   = F[1] * sc.force_per_depth();
      r.torque = F[2] * sc.force_per_depth() * L;
      if (R.m() == 3)
      {
        // SI: rho U L times L for the torque row and the spin column.
        double largest = 0, asym = 0;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
          {
            r.resistance[3 * i + j]
              = R(i, j) * rho * U * L * std::pow(L, (i == 2) + (j == 2));
            largest = std::max(largest, std::abs(R(i, j)));
            asym    = std::max(asym, std::abs(R(i, j) - R(j, i)));
          }
        r.resistance_asymmetry = asym / largest;
      }
    }
    else
      solver.solve_steady();

    r.diagnostics = diagnostics.evaluate();
    if (prm.has_membrane())
      use_plane_means(solver, domain, diagnostics, r.diagnostics);
    r.cells       = solver.get_space().triangulation.n_global_active_cells();
    const auto nd = solver.get_space().n_dofs();
    r.dofs        = nd[0] + nd[1];
    if (fields)
      fields->write(solver, field_time);
    r.wall_time = wall.wall_time();
    return r;
  }

  template <int dim>
  void
  run_body_fitted_particle(const BodyFittedScene &prm,
                           const std::string     &parameter_file,
                           MPI_Comm               comm,
                           TimerOutput           &timer,
                           ConditionalOStream    &pcout)
  {
    (void)parameter_file;
    const std::vector<std::string> columns = {"x",
                                              "y",
                                              "vx",
                                              "vy",
                                              "omega",
                                              "drag",
                                              "lift",
                                              "torque",
                                              "dp_total",
                                              "tmp_plane",
                                              "tmp_corner",
                                              "flux",
                                              "cells",
                                              "dofs",
                                              "wall_time",
                                              "dp_total_rise",
                                              "tmp_plane_rise",
                                              "tmp_corner_rise",
                                              "tmp_vertex",
                                              "force_residual",
                                              "outer_iterations",
                                              "tmp_plane_sampled",
                                              "r_xx",
                                              "r_xy",
                                              "r_xw",
                                              "r_yx",
                                              "r_yy",
                                              "r_yw",
                                              "r_wx",
                                              "r_wy",
                                              "r_ww",
                                              "r_asymmetry"};
    CsvWriter csv(prm.output_directory + "/body_fitted.csv", columns, comm);
    std::unique_ptr<FieldWriter<dim>> fields;
    if (prm.field_format != "none")
      fields = std::make_unique<FieldWriter<dim>>(prm.output_directory,
                                                  prm.field_format,
                                                  choose_scaling(prm, prm));

    const auto row
      = [&](const BodyFittedResult &r, const BodyFittedResult *reference)
    {
      const auto  &d    = r.diagnostics;
      const double p    = r.has_particle ? 1. : nan;
      const auto   rise = [&](const std::string &name)
      {
        return reference && r.has_particle
                 ? value_of(d, name) - value_of(reference->diagnostics, name)
                 : nan;
      };
      std::vector<double> v = {r.x * p,
                               r.y * p,
                               r.vx * p,
                               r.vy * p,
                               r.omega * p,
                               r.drag * p,
                               r.lift * p,
                               r.torque * p,
                               value_of(d, "dp_total"),
                               value_of(d, "tmp_plane"),
                               value_of(d, "tmp_corner"),
                               value_of(d, "flux"),
                               double(r.cells),
                               double(r.dofs),
                               r.wall_time,
                               rise("dp_total"),
                               rise("tmp_plane"),
                               rise("tmp_corner"),
                               value_of(d, "tmp_vertex"),
                               r.force_residual * p,
                               r.outer_iterations * p,
                               value_of(d, "tmp_plane_sampled")};
      for (const double x : r.resistance)
        v.push_back(x);
      v.push_back(r.resistance_asymmetry);
      csv.write_row(v);
    };

    BodyFittedResult reference;
    bool             with_reference = prm.body_fitted.particle_free_reference;
    if (with_reference)
    {
      BodyFittedScene p = prm;
      p.body_fitted.positions.clear();
      reference = solve_body_fitted_particle<dim>(p, comm, timer, pcout);
      row(reference, nullptr);
      pcout << "  particle-free reference: " << reference.cells << " cells, "
            << reference.dofs << " DOFs, dp_total = "
            << value_of(reference.diagnostics, "dp_total") << " Pa, "
            << reference.wall_time << " s" << std::endl;
    }

    const auto &positions = prm.body_fitted.positions;
    for (std::size_t i = 0; i < positions.size(); ++i)
    {
      BodyFittedScene p        = prm;
      p.body_fitted.positions  = {positions[i]};
      const BodyFittedResult r = solve_body_fitted_particle<dim>(
        p, comm, timer, pcout, fields.get(), double(i));
      row(r, with_reference ? &reference : nullptr);
      pcout << "  position " << i + 1 << "/" << positions.size() << " (" << r.x
            << ", " << r.y << ") m: " << r.cells << " cells, " << r.dofs
            << " DOFs, V = (" << r.vx << ", " << r.vy
            << ") m/s, omega = " << r.omega << " 1/s, F = (" << r.drag << ", "
            << r.lift << ") N/m, T = " << r.torque
            << " N m/m, dp_total = " << value_of(r.diagnostics, "dp_total")
            << " Pa, " << std::setprecision(3) << r.wall_time << " s"
            << std::setprecision(6) << std::endl;
    }
  }

  // The functions defined here, for each dimension the flow solver is built
  // for.
#define PERMEATE_INSTANTIATE(dim)                                      \
  template BodyFittedResult solve_body_fitted_particle<dim>(           \
    const BodyFittedScene &,                                           \
    MPI_Comm,                                                          \
    TimerOutput &,                                                     \
    ConditionalOStream &,                                              \
    FieldWriter<dim> *,                                                \
    double);                                                           \
  template void run_body_fitted_particle<dim>(const BodyFittedScene &, \
                                              const std::string &,     \
                                              MPI_Comm,                \
                                              TimerOutput &,           \
                                              ConditionalOStream &);

  PERMEATE_INSTANTIATE(2)
#undef PERMEATE_INSTANTIATE
} // namespace permeate
