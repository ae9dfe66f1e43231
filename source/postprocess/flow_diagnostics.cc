// Flow diagnostics; see include/permeate/postprocess/flow_diagnostics.h.
#include <permeate/postprocess/flow_diagnostics.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/grid/grid_tools.h>

#include <cmath>
#include <limits>

namespace permeate
{
  using namespace dealii;

  template <int dim>
  FlowDiagnostics<dim>::FlowDiagnostics(const Parameters              &prm,
                                        const Domain<dim>             &domain,
                                        const NavierStokesSolver<dim> &solver)
      : prm(prm)
      , domain(domain)
      , solver(solver)
  {
  }

  template <int dim>
  std::vector<std::string>
  FlowDiagnostics<dim>::names() const
  {
    std::vector<std::string> n;
    switch (domain.type())
    {
      case GeometryType::membrane_pore:
        n = {"tmp_corner", "tmp_vertex", "tmp_plane", "dp_total", "flux"};
        if (prm.particles.active())
          n.emplace_back("tmp_plane_forcing");
        break;
      case GeometryType::cylinder_in_channel:
        n = {"drag",
             "lift",
             "drag_coefficient",
             "lift_coefficient",
             "dp_probe",
             "dp_total"};
        break;
      case GeometryType::channel:
        n = {"dp_total", "flux"};
        break;
    }
    if (prm.energy_diagnostics)
      for (const char *e : {"kinetic_energy",
                            "dissipation",
                            "divergence_l2",
                            "weak_divergence_max"})
        n.emplace_back(e);
    if (prm.manufactured_solution != "none")
      for (const char *e :
           {"velocity_l2_error", "pressure_l2_error", "velocity_h1_error"})
        n.emplace_back(e);
    return n;
  }

  template <int dim>
  double
  FlowDiagnostics<dim>::pressure_at(const Point<dim> &p) const
  {
    const MPI_Comm     comm   = solver.get_dof_handler().get_communicator();
    const unsigned int rank   = Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_rank = Utilities::MPI::n_mpi_processes(comm);
    double             value  = 0;
    bool               found  = false;
    try
    {
      const auto cell_and_point
        = GridTools::find_active_cell_around_point(solver.get_mapping(),
                                                   solver.get_dof_handler(),
                                                   p);
      if (cell_and_point.first.state() == IteratorState::valid
          && cell_and_point.first->is_locally_owned())
      {
        const Quadrature<dim> q(
          GeometryInfo<dim>::project_to_unit_cell(cell_and_point.second));
        FEValues<dim>       fv(solver.get_mapping(),
                         solver.get_dof_handler().get_fe(),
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
    const auto                 &dh = solver.get_dof_handler();
    FEFaceValues<dim>           fv(solver.get_mapping(),
                         dh.get_fe(),
                         QGauss<dim - 1>(dh.get_fe().degree + 1),
                         update_values | update_JxW_values);
    const unsigned int          nq = fv.n_quadrature_points;
    std::vector<double>         p(nq);
    std::vector<Tensor<1, dim>> u(nq);
    double                      integral_p = 0, integral_u = 0, measure = 0;
    for (const auto &cell : dh.active_cell_iterators())
      if (cell->is_locally_owned() && cell->center()[0] < x_plane)
        for (const unsigned int f : cell->face_indices())
        {
          const Point<dim> c = cell->face(f)->center();
          if (std::abs(c[0] - x_plane) > 1e-6 * cell->diameter() || c[1] < a
              || c[1] > b)
            continue;
          fv.reinit(cell, f);
          fv[FEValuesExtractors::Scalar(dim)].get_function_values(v, p);
          fv[FEValuesExtractors::Vector(0)].get_function_values(v, u);
          for (unsigned int q = 0; q < nq; ++q)
          {
            integral_p += p[q] * fv.JxW(q);
            integral_u += u[q][0] * fv.JxW(q);
            measure += fv.JxW(q);
          }
        }
    const MPI_Comm comm = dh.get_communicator();
    integral_p          = Utilities::MPI::sum(integral_p, comm);
    integral_u          = Utilities::MPI::sum(integral_u, comm);
    measure             = Utilities::MPI::sum(measure, comm);
    return {integral_p / measure * domain.scaling().pressure(),
            integral_u * domain.scaling().flux_per_depth()};
  }

  template <int dim>
  std::pair<double, double>
  FlowDiagnostics<dim>::boundary_mean_pressure_and_flux(
    const types::boundary_id id) const
  {
    const auto                 &dh = solver.get_dof_handler();
    FEFaceValues<dim>           fv(solver.get_mapping(),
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
            integral_u * domain.scaling().flux_per_depth()};
  }

  template <int dim>
  NamedValues
  FlowDiagnostics<dim>::evaluate() const
  {
    NamedValues  v;
    const auto  &sc = domain.scaling();
    const double dp_total
      = boundary_mean_pressure_and_flux(BoundaryIds::inlet).first
        - boundary_mean_pressure_and_flux(BoundaryIds::outlet).first;
    switch (domain.type())
    {
      case GeometryType::membrane_pore:
      {
        const auto probes
          = domain.corner_probe_points(prm.corner_probe_distance / sc.length);
        const auto corners = domain.pore_corners();
        const auto in
          = plane_mean_pressure_and_flux(domain.x0, domain.y0, domain.y1);
        const auto out
          = plane_mean_pressure_and_flux(domain.x1, domain.y0, domain.y1);
        v.emplace_back("tmp_corner",
                       pressure_at(probes[0]) - pressure_at(probes[1]));
        v.emplace_back("tmp_vertex",
                       pressure_at(corners[0]) - pressure_at(corners[2]));
        v.emplace_back("tmp_plane", in.first - out.first);
        v.emplace_back("dp_total", dp_total);
        v.emplace_back("flux", in.second);
        if (prm.particles.active())
        {
          // The part of tmp_plane that the last forcing projection added
          // (its Lagrange multiplier / dt).
          const BlockVector *fp = solver.get_forcing_pressure();
          v.emplace_back("tmp_plane_forcing",
                         fp ? plane_mean_pressure_and_flux(
                                domain.x0, domain.y0, domain.y1, fp)
                                  .first
                                - plane_mean_pressure_and_flux(
                                    domain.x1, domain.y0, domain.y1, fp)
                                    .first
                            : 0.);
        }
        break;
      }
      case GeometryType::cylinder_in_channel:
      {
        const Tensor<1, dim> f = solver.boundary_force(BoundaryIds::obstacle);
        // C = 2 F / (rho U^2 D): non-dimensional F' = F / (rho U^2 L).
        const double c = 2. / domain.obstacle_diameter;
        v.emplace_back("drag", f[0] * sc.force_per_depth());
        v.emplace_back("lift", f[1] * sc.force_per_depth());
        v.emplace_back("drag_coefficient", c * f[0]);
        v.emplace_back("lift_coefficient", c * f[1]);
        v.emplace_back(
          "dp_probe",
          pressure_at(Point<dim>(0.15 / sc.length, 0.2 / sc.length))
            - pressure_at(Point<dim>(0.25 / sc.length, 0.2 / sc.length)));
        v.emplace_back("dp_total", dp_total);
        break;
      }
      case GeometryType::channel:
        v.emplace_back("dp_total", dp_total);
        v.emplace_back(
          "flux", boundary_mean_pressure_and_flux(BoundaryIds::outlet).second);
        break;
    }
    if (prm.energy_diagnostics)
    {
      // SI per unit depth: energy rho U^2 L^2 [J/m], power rho U^3 L
      // [W/m], ||div u|| (U/L) L [m/s], mean divergence U/L [1/s].
      const auto   e = solver.energy_and_divergence();
      const double U = sc.velocity, L = sc.length, rho = sc.density;
      v.emplace_back("kinetic_energy", e.kinetic_energy * rho * U * U * L * L);
      v.emplace_back("dissipation", e.dissipation * rho * U * U * U * L);
      v.emplace_back("divergence_l2", e.divergence_l2 * U);
      v.emplace_back("weak_divergence_max", e.weak_divergence_max * U / L);
    }
    if (prm.manufactured_solution != "none")
    {
      const auto e = solver.manufactured_errors();
      v.emplace_back("velocity_l2_error", e[0]);
      v.emplace_back("pressure_l2_error", e[1]);
      v.emplace_back("velocity_h1_error", e[2]);
    }
    return v;
  }

  template class FlowDiagnostics<2>;
} // namespace permeate
