// Flow diagnostics; see include/permeate/postprocess/flow_diagnostics.h.
#include <permeate/postprocess/flow_diagnostics.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    /// The volume flux the particles carry through the plane x = x_plane,
    /// a <= y <= b (non-dimensional): a rigid body moving at V_x through
    /// the chord [c_y - s, c_y + s], s = sqrt(r^2 - (c_x - x_plane)^2),
    /// carries V_x times the chord's length inside [a, b]. With the fluid's
    /// flux it is the conserved inflow Q of the dead-end, constant-flux
    /// scene while a particle crosses the plane.
    template <int dim>
    double
    particles_flux_through_plane(const NavierStokesSolver<dim> &solver,
                                 const double                   x_plane,
                                 const double                   a,
                                 const double                   b)
    {
      const auto *immersed = solver.get_immersed_boundary();
      if (!immersed)
        return 0;
      const auto &bodies = immersed->bodies();
      const auto &states = solver.immersed_body_states();
      double      flux   = 0;
      for (unsigned int k = 0; k < bodies.size(); ++k)
      {
        const auto  &body = bodies[k];
        const double dx   = body.centre[0] - x_plane;
        if (std::abs(dx) >= body.radius)
          continue;
        const double s  = std::sqrt(body.radius * body.radius - dx * dx);
        const double lo = std::max(a, body.centre[1] - s);
        const double hi = std::min(b, body.centre[1] + s);
        const double vx
          = k < states.size() ? states[k].velocity[0] : body.velocity[0];
        if (hi > lo)
          flux += vx * (hi - lo);
      }
      return flux;
    }
  } // namespace

  template <int dim>
  double
  FlowDiagnostics<dim>::pressure_at(const Point<dim> &p) const
  {
    const MPI_Comm     comm = solver.get_space().dof_handler.get_communicator();
    const unsigned int rank = Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_rank = Utilities::MPI::n_mpi_processes(comm);
    double             value  = 0;
    bool               found  = false;
    try
    {
      const auto cell_and_point = GridTools::find_active_cell_around_point(
        solver.get_space().get_mapping(), solver.get_space().dof_handler, p);
      if (cell_and_point.first.state() == IteratorState::valid
          && cell_and_point.first->is_locally_owned())
      {
        const Quadrature<dim> q(
          GeometryInfo<dim>::project_to_unit_cell(cell_and_point.second));
        FEValues<dim>       fv(solver.get_space().get_mapping(),
                         solver.get_space().dof_handler.get_fe(),
                         q,
                         update_values);
        std::vector<double> v(1);
        fv.reinit(cell_and_point.first);
        fv[FEValuesExtractors::Scalar(dim)].get_function_values(
          solver.get_solution(), v);
        value = v[0];
        found = true;
      }
    }
    catch (...)
    {
      // Not in the locally owned part of the mesh.
    }
    // The lowest rank that owns a cell containing the point answers.
    const unsigned int owner = Utilities::MPI::min(found ? rank : n_rank, comm);
    if (owner == n_rank)
      return std::numeric_limits<double>::quiet_NaN();
    value = Utilities::MPI::sum(rank == owner ? value : 0., comm);
    return value * domain.scaling().pressure();
  }

  template <int dim>
  std::pair<double, double>
  FlowDiagnostics<dim>::plane_mean_pressure_and_flux(
    const double       x_plane,
    const double       a,
    const double       b,
    const BlockVector *field) const
  {
    const BlockVector          &v  = field ? *field : solver.get_solution();
    const auto                 &dh = solver.get_space().dof_handler;
    const QGauss<dim - 1>       face_rule(dh.get_fe().degree + 1);
    FEFaceValues<dim>           fv(solver.get_space().get_mapping(),
                         dh.get_fe(),
                         face_rule,
                         update_values | update_JxW_values);
    const auto                 *immersed = solver.get_immersed_boundary();
    std::vector<double>         p;
    std::vector<Tensor<1, dim>> u;
    double                      integral_p = 0, integral_u = 0, measure = 0;
    const auto                  integrate = [&](FEFaceValues<dim> &f)
    {
      p.resize(f.n_quadrature_points);
      u.resize(f.n_quadrature_points);
      f[FEValuesExtractors::Scalar(dim)].get_function_values(v, p);
      f[FEValuesExtractors::Vector(0)].get_function_values(v, u);
      for (unsigned int q = 0; q < f.n_quadrature_points; ++q)
      {
        integral_p += p[q] * f.JxW(q);
        integral_u += u[q][0] * f.JxW(q);
        measure += f.JxW(q);
      }
    };
    for (const auto &cell : dh.active_cell_iterators())
      if (cell->is_locally_owned() && cell->center()[0] < x_plane)
        for (const unsigned int f : cell->face_indices())
        {
          // A face of the plane has all its vertices on it (on an
          // unstructured mesh a slanted face may have its centre there)
          // and is interior (a body-fitted particle may cut the plane: the
          // means are over its fluid part).
          const auto       face     = cell->face(f);
          const Point<dim> c        = face->center();
          bool             on_plane = !face->at_boundary();
          for (const unsigned int v : face->vertex_indices())
            on_plane = on_plane
                       && std::abs(face->vertex(v)[0] - x_plane)
                            <= 1e-6 * cell->diameter();
          if (!on_plane || c[1] < a || c[1] > b)
            continue;
          // With particles, only the fluid part of the face (a particle
          // crossing the plane covers a chord of it).
          const double y0 = std::min(cell->face(f)->vertex(0)[1],
                                     cell->face(f)->vertex(1)[1]);
          const double y1 = std::max(cell->face(f)->vertex(0)[1],
                                     cell->face(f)->vertex(1)[1]);
          const auto   pieces
            = immersed ? immersed->fluid_intervals(0, x_plane, y0, y1)
                       : std::vector<std::pair<double, double>>{{y0, y1}};
          if (pieces.size() == 1 && pieces[0].first == y0
              && pieces[0].second == y1)
          {
            fv.reinit(cell, f);
            integrate(fv);
            continue;
          }
          for (const auto &[lo, hi] : pieces)
          {
            // The face's reference coordinate follows y (axis-aligned
            // cells of the pore mesh).
            const double                s0 = y0;
            const double                ds = y1 - y0;
            std::vector<Point<dim - 1>> points;
            std::vector<double>         weights;
            for (unsigned int q = 0; q < face_rule.size(); ++q)
            {
              const double y = lo + face_rule.point(q)[0] * (hi - lo);
              points.emplace_back((y - s0) / ds);
              weights.push_back(face_rule.weight(q) * (hi - lo) / std::abs(ds));
            }
            FEFaceValues<dim> piece(solver.get_space().get_mapping(),
                                    dh.get_fe(),
                                    Quadrature<dim - 1>(points, weights),
                                    update_values | update_JxW_values);
            piece.reinit(cell, f);
            integrate(piece);
          }
        }
    const MPI_Comm comm = dh.get_communicator();
    integral_p          = Utilities::MPI::sum(integral_p, comm);
    integral_u          = Utilities::MPI::sum(integral_u, comm);
    measure             = Utilities::MPI::sum(measure, comm);
    if (field == nullptr)
      integral_u += particles_flux_through_plane(solver, x_plane, a, b);
    // A particle covering the whole section (a disk sealing the pore at
    // constant pressure) leaves no fluid on the plane: its mean pressure
    // is undefined and written as nan (doc/fluid.md), not 0/0 by accident.
    const double mean_p = measure > 0
                            ? integral_p / measure * domain.scaling().pressure()
                            : std::numeric_limits<double>::quiet_NaN();
    return {mean_p, integral_u * domain.scaling().flux(dim)};
  }

  template <int dim>
  std::pair<double, double>
  FlowDiagnostics<dim>::boundary_mean_pressure_and_flux(
    const types::boundary_id id) const
  {
    const auto                 &dh = solver.get_space().dof_handler;
    FEFaceValues<dim>           fv(solver.get_space().get_mapping(),
                         dh.get_fe(),
                         QGauss<dim - 1>(dh.get_fe().degree + 1),
                         update_values | update_JxW_values
                           | update_normal_vectors);
    const unsigned int          nq = fv.n_quadrature_points;
    std::vector<double>         p(nq);
    std::vector<Tensor<1, dim>> u(nq);
    double                      integral_p = 0, integral_u = 0, measure = 0;
    for (const auto &cell : dh.active_cell_iterators())
      if (cell->is_locally_owned() && cell->at_boundary())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary()
              && cell->face(f)->boundary_id() == id)
          {
            fv.reinit(cell, f);
            fv[FEValuesExtractors::Scalar(dim)].get_function_values(
              solver.get_solution(), p);
            fv[FEValuesExtractors::Vector(0)].get_function_values(
              solver.get_solution(), u);
            for (unsigned int q = 0; q < nq; ++q)
            {
              integral_p += p[q] * fv.JxW(q);
              integral_u += u[q] * fv.normal_vector(q) * fv.JxW(q);
              measure += fv.JxW(q);
            }
          }
    const MPI_Comm comm = dh.get_communicator();
    integral_p          = Utilities::MPI::sum(integral_p, comm);
    integral_u          = Utilities::MPI::sum(integral_u, comm);
    measure             = Utilities::MPI::sum(measure, comm);
    return {integral_p / measure * domain.scaling().pressure(),
            integral_u * domain.scaling().flux(dim)};
  }

  template <int dim>
  double
  FlowDiagnostics<dim>::total_pressure_drop() const
  {
    return boundary_mean_pressure_and_flux(BoundaryIds::inlet).first
           - boundary_mean_pressure_and_flux(BoundaryIds::outlet).first;
  }

  void
  PostprocessorParameters::declare(ParameterHandler &prm)
  {
    using Registry = PluginRegistry<FlowPostprocessorPlugin>;
    std::string optional;
    std::string documentation;
    for (const auto *plugin : Registry::instance().all())
    {
      if (!plugin->automatic)
        optional += (optional.empty() ? "" : "|") + plugin->name;
      documentation
        += "\n  " + plugin->name
           + (plugin->automatic ? " (built when the scene has it)" : "") + ": "
           + plugin->description;
    }
    prm.enter_subsection("Output");
    prm.declare_entry("Postprocessors",
                      "",
                      Patterns::List(Patterns::Selection(optional)),
                      "Comma-separated list of the optional flow "
                      "postprocessors whose quantities time_series.csv adds "
                      "(no unit; empty: none). The postprocessors:"
                        + documentation);
    for (const auto *plugin : Registry::instance().all())
      if (plugin->declare_parameters)
      {
        prm.enter_subsection(plugin->name);
        plugin->declare_parameters(prm);
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void
  PostprocessorParameters::parse(ParameterHandler         &prm,
                                 const PostprocessorScene &scene)
  {
    using Registry           = PluginRegistry<FlowPostprocessorPlugin>;
    const Registry &registry = Registry::instance();
    names.clear();
    postprocessors.clear();
    postprocessors_3d.clear();
    std::vector<const FlowPostprocessorPlugin *> chosen;
    for (const auto *plugin : registry.all())
      if (plugin->automatic && plugin->automatic(scene))
        chosen.push_back(plugin);
    std::stable_sort(chosen.begin(),
                     chosen.end(),
                     [](const auto *a, const auto *b)
                     { return a->column_group < b->column_group; });
    prm.enter_subsection("Output");
    const std::string entry = "Output/Postprocessors";
    for (const std::string &name :
         Utilities::split_string_list(prm.get("Postprocessors"), ','))
    {
      const auto &plugin = registry.get(name, entry);
      if (std::find(chosen.begin(), chosen.end(), &plugin) != chosen.end())
        input::fail(entry, "`" + plugin.name + "' is named twice");
      if (plugin.refuses)
        if (const std::string why = plugin.refuses(scene); !why.empty())
          input::fail(entry, "`" + plugin.name + "' " + why);
      chosen.push_back(&plugin);
    }
    for (const auto *plugin : chosen)
    {
      if (plugin->declare_parameters)
        prm.enter_subsection(plugin->name);
      if (scene.dimension == 3)
        postprocessors_3d.push_back(plugin->create_3d(prm, scene));
      else
        postprocessors.push_back(plugin->create_2d(prm, scene));
      if (plugin->declare_parameters)
        prm.leave_subsection();
      names.push_back(plugin->name);
    }
    prm.leave_subsection();
  }

  template <int dim>
  FlowDiagnostics<dim>::FlowDiagnostics(
    const OutputParameters        &prm,
    const PostprocessorParameters &postprocessing,
    const Domain<dim>             &domain,
    const NavierStokesSolver<dim> &solver)
      : prm(prm)
      , postprocessing(postprocessing)
      , domain(domain)
      , solver(solver)
  {
  }

  template <int dim>
  std::vector<std::string>
  FlowDiagnostics<dim>::names() const
  {
    std::vector<std::string> n;
    for (const auto &p : postprocessing.template built<dim>())
      for (const auto &name : p->names())
        n.push_back(name);
    return n;
  }

  template <int dim>
  NamedValues
  FlowDiagnostics<dim>::evaluate() const
  {
    NamedValues v;
    for (const auto &p : postprocessing.template built<dim>())
    {
      const std::vector<std::string> n      = p->names();
      const std::vector<double>      values = p->values(*this);
      if (values.size() != n.size())
        throw std::logic_error("internal error: a flow postprocessor returned "
                               + std::to_string(values.size())
                               + " values for its " + std::to_string(n.size())
                               + " names (" + n.front() + ", ...)");
      for (std::size_t i = 0; i < n.size(); ++i)
        v.emplace_back(n[i], values[i]);
    }
    return v;
  }

  template class FlowDiagnostics<2>;
  template class FlowDiagnostics<3>;
} // namespace permeate
