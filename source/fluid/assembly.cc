// The flow solver's assembly: the cell terms (momentum, continuity,
// grad-div, BDF time derivative), the outlet terms and the global loop;
// see include/permeate/fluid/navier_stokes.h.
#include <permeate/fluid/navier_stokes.h>

#include "solver_internals.h"

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/distributed/solution_transfer.h>

#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/numerics/error_estimator.h>
#include <deal.II/numerics/vector_tools.h>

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
    /// The coefficients of the cell Jacobian: grad-div gamma, viscosity nu,
    /// BDF a0/dt, and which terms it has.
    struct JacobianCoefficients
    {
      double gamma, nu, a0;
      bool   stress, advective, implicit;
    };

    /// Row @p i of the cell Jacobian at one quadrature point, for the
    /// primitive Taylor-Hood shape functions of @p s (s.component[i], their
    /// values s.phi and gradients s.grad_phi): momentum (mass, viscous in
    /// gradient or stress form, grad-div, linearised advection with the
    /// convecting velocity @p w and the Newton term grad u) and continuity.
    template <int dim, typename Scratch>
    void
    add_jacobian_row(const Scratch              &s,
                     const unsigned int          i,
                     const unsigned int          nd,
                     const Tensor<1, dim>       &w,
                     const Tensor<2, dim>       &grad_u,
                     const JacobianCoefficients &k,
                     const double                JxW,
                     FullMatrix<double>         &matrix)
    {
      const std::vector<unsigned int> &component = s.component;
      const unsigned int               ci        = component[i];
      for (unsigned int j = 0; j < nd; ++j)
      {
        const unsigned int cj = component[j];
        double             a  = 0;
        if (ci < dim)
        {
          if (cj < dim)
          {
            a = k.gamma * s.grad_phi[i][ci] * s.grad_phi[j][cj];
            if (k.stress)
              a += k.nu * s.grad_phi[j][ci] * s.grad_phi[i][cj];
            if (ci == cj)
            {
              a += k.nu * (s.grad_phi[i] * s.grad_phi[j])
                   + k.a0 * s.phi[i] * s.phi[j];
              if (k.advective)
                a += s.phi[i] * (w * s.grad_phi[j]);
            }
            if (k.implicit)
              a += grad_u[ci][cj] * s.phi[j] * s.phi[i];
          }
          else
            a = -s.grad_phi[i][ci] * s.phi[j];
        }
        else if (cj < dim)
          a = -s.phi[i] * s.grad_phi[j][cj];
        else
          continue;
        matrix(i, j) += a * JxW;
      }
    }
  } // namespace

  template <int dim>
  ConvectionTreatment
  NavierStokesSolver<dim>::effective_convection() const
  {
    // A steady problem with convection is solved by Newton's method,
    // whatever treatment the time stepping will use (and the first stage
    // of the Reynolds-number continuation without convection).
    if (steady && stokes_stage)
      return ConvectionTreatment::off;
    if (steady && prm.convection != ConvectionTreatment::off)
      return ConvectionTreatment::implicit;
    return prm.convection;
  }

  template <int dim>
  bool
  NavierStokesSolver<dim>::jacobian_is_constant() const
  {
    const ConvectionTreatment c = effective_convection();
    return c == ConvectionTreatment::off || c == ConvectionTreatment::explicit_;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::make_boundary_terms()
  {
    boundary_terms = fluid_internal::make_boundary_terms<dim>(
      prm,
      exact != nullptr,
      stress_form(),
      prm.inlet_pressure / domain.scaling().pressure());
  }

  template <int dim>
  std::vector<std::string>
  NavierStokesSolver<dim>::term_names() const
  {
    std::vector<std::string> names{"Navier-Stokes cells"};
    for (const auto &term : boundary_terms)
      names.push_back(term->name());
    if (immersed)
      names.insert(names.end(),
                   {"Nitsche surface",
                    ghost_penalty ? "ghost penalty" : "",
                    "rigid-body rows"});
    names.erase(std::remove(names.begin(), names.end(), ""), names.end());
    return names;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::local_assemble(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    ScratchData                                          &s,
    FullMatrix<double>                                   *local_matrix,
    FullMatrix<double>                                   *local_mass,
    FullMatrix<double>                                   *local_laplace,
    Vector<double>                                       &local_rhs,
    const bool                                            ignore_bodies) const
  {
    local_rhs = 0;
    if (local_matrix)
      *local_matrix = 0;
    if (local_mass)
      *local_mass = 0;
    if (local_laplace)
      *local_laplace = 0;

    const CellLocation location = immersed && !ignore_bodies
                                    ? immersed->location(cell)
                                    : CellLocation::fluid;
    if (location == CellLocation::fluid)
    {
      s.fe_values.reinit(cell);
      assemble_volume_terms(
        s.fe_values, s, local_matrix, local_mass, local_laplace, local_rhs);
    }
    else if (location == CellLocation::cut)
    {
      // Only the fluid part of a cut cell carries the flow equations.
      FEValues<dim> fluid_part(s.fe_values.get_mapping(),
                               s.fe_values.get_fe(),
                               immersed->cut_cell(cell).fluid,
                               s.fe_values.get_update_flags());
      fluid_part.reinit(cell);
      assemble_volume_terms(
        fluid_part, s, local_matrix, local_mass, local_laplace, local_rhs);
    }
    // Extension and inactive cells: no fluid, no volume terms.
    if (cell->at_boundary() && !boundary_terms.empty())
    {
      const fluid_internal::TermInput<dim> in{nu,
                                              time,
                                              time_derivative(),
                                              {extrapolation[0],
                                               extrapolation[1]},
                                              effective_convection(),
                                              stress_form(),
                                              exact.get(),
                                              solution,
                                              old_solution,
                                              history_level()};
      fluid_internal::LocalSystem local{local_matrix, local_laplace, local_rhs};
      for (const auto &term : boundary_terms)
        term->assemble(cell, in, s, local);
    }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::evaluate_solution(
    const FEValues<dim>      &fv,
    ScratchData              &s,
    const ConvectionTreatment conv) const
  {
    const FEValuesExtractors::Vector velocities(0);
    const FEValuesExtractors::Scalar pressure(dim);
    fv[velocities].get_function_values(solution, s.u);
    fv[velocities].get_function_gradients(solution, s.grad_u);
    fv[velocities].get_function_divergences(solution, s.div_u);
    fv[pressure].get_function_values(solution, s.p);
    if (!steady)
    {
      fv[velocities].get_function_values(old_solution, s.u_old);
      fv[velocities].get_function_values(history_level(), s.u_older);
      if (conv == ConvectionTreatment::explicit_)
      {
        fv[velocities].get_function_gradients(old_solution, s.grad_u_old);
        fv[velocities].get_function_gradients(history_level(), s.grad_u_older);
      }
    }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_volume_terms(
    const FEValues<dim> &fv,
    ScratchData         &s,
    FullMatrix<double>  *local_matrix,
    FullMatrix<double>  *local_mass,
    FullMatrix<double>  *local_laplace,
    Vector<double>      &local_rhs) const
  {
    const FEValuesExtractors::Vector velocities(0);
    const FEValuesExtractors::Scalar pressure(dim);
    const unsigned int               nq = fv.n_quadrature_points;
    const unsigned int               nd = fv.dofs_per_cell;
    s.resize(nq);

    const ConvectionTreatment conv = effective_convection();
    evaluate_solution(fv, s, conv);

    // Extrapolation of the convecting velocity u* to the new time level:
    // second order ((1 + w) u^n - w u^{n-1}, w the step ratio) for BDF2,
    // first order (u^n) for BDF1 (include/permeate/core/clock.h).
    const double e0 = extrapolation[0];
    const double e1 = extrapolation[1];
    const double a0 = steady ? 0. : bdf_a[0] / dt;

    // The Taylor-Hood element is primitive: every shape function has one
    // non-zero component, component[i], with scalar value phi[i] and
    // gradient grad_phi[i]. Working with these skips the many zero
    // products of the vector-valued form.
    const std::vector<unsigned int> &component = s.component;
    const bool implicit_jacobian = conv == ConvectionTreatment::implicit;
    const bool advective_jacobian
      = implicit_jacobian || conv == ConvectionTreatment::semi_implicit;
    const double gamma  = prm.grad_div;
    const bool   stress = stress_form();

    for (unsigned int q = 0; q < nq; ++q)
    {
      const double JxW = fv.JxW(q);
      for (unsigned int i = 0; i < nd; ++i)
      {
        s.phi[i]      = fv.shape_value(i, q);
        s.grad_phi[i] = fv.shape_grad(i, q);
      }

      // Momentum residual terms tested with phi_u, apart from the
      // viscous, pressure and grad-div terms.
      Tensor<1, dim> r;
      Tensor<1, dim> u_star;
      if (!steady)
      {
        r += (bdf_a[0] * s.u[q] + bdf_a[1] * s.u_old[q]
              + bdf_a[2] * s.u_older[q])
             / dt;
        u_star = e0 * s.u_old[q] + e1 * s.u_older[q];
      }
      // The convecting velocity of the (linearised) advection operator.
      const Tensor<1, dim> w
        = conv == ConvectionTreatment::semi_implicit && !steady ? u_star
                                                                : s.u[q];
      switch (conv)
      {
        case ConvectionTreatment::implicit:
        case ConvectionTreatment::semi_implicit:
          r += s.grad_u[q] * w;
          break;
        case ConvectionTreatment::explicit_:
          r += (e0 * s.grad_u_old[q] + e1 * s.grad_u_older[q]) * u_star;
          break;
        case ConvectionTreatment::off:
          break;
      }
      if (exact)
        r -= exact->body_force(fv.quadrature_point(q),
                               time,
                               nu,
                               conv != ConvectionTreatment::off);

      // Viscous flux tested with grad phi_i: nu grad u (gradient form) or
      // nu (grad u + grad u^T) (stress form, 2 nu eps(u) : eps(v)).
      const Tensor<2, dim> viscous_flux
        = stress ? nu * (s.grad_u[q] + transpose(s.grad_u[q]))
                 : nu * s.grad_u[q];
      const double gd = gamma * s.div_u[q] - s.p[q];
      for (unsigned int i = 0; i < nd; ++i)
      {
        const unsigned int ci = component[i];
        if (ci < dim)
          local_rhs(i) -= (r[ci] * s.phi[i] + viscous_flux[ci] * s.grad_phi[i]
                           + gd * s.grad_phi[i][ci])
                          * JxW;
        else
          local_rhs(i) += s.phi[i] * s.div_u[q] * JxW;

        if (local_matrix)
          add_jacobian_row(
            s,
            i,
            nd,
            w,
            s.grad_u[q],
            JacobianCoefficients{
              gamma, nu, a0, stress, advective_jacobian, implicit_jacobian},
            JxW,
            *local_matrix);
        if (ci == dim && (local_mass || local_laplace))
          for (unsigned int j = 0; j < nd; ++j)
            if (component[j] == dim)
            {
              if (local_mass)
                (*local_mass)(i, j) += s.phi[i] * s.phi[j] * JxW;
              if (local_laplace)
                (*local_laplace)(i, j) += s.grad_phi[i] * s.grad_phi[j] * JxW;
            }
      }
    }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble(const bool with_matrix)
  {
    if (local_update_active())
    {
      assemble_with_local_update(with_matrix);
      return;
    }
    if (with_matrix)
      factorization_current = false;
    TimerOutput::Scope t(timer,
                         with_matrix ? "assembly (matrix + rhs)"
                                     : "assembly (rhs)");
    const bool         direct  = prm.linear_solver == LinearSolverType::direct;
    const bool         precond = with_matrix && !direct;
    const bool         laplace = precond && !steady;
    if (with_matrix)
    {
      if (direct)
        monolithic_matrix = 0;
      else
      {
        block_matrix            = 0;
        pressure_mass_matrix    = 0;
        pressure_laplace_matrix = 0;
      }
    }
    system_rhs = 0;
    if (immersed)
      start_rigid_assembly(with_matrix);

    ScratchData        scratch(*mapping, *fe);
    const unsigned int nd = fe->n_dofs_per_cell();
    FullMatrix<double> local_matrix(nd, nd), local_mass(nd, nd),
      local_laplace(nd, nd);
    Vector<double>                       local_rhs(nd);
    std::vector<types::global_dof_index> indices(nd);

    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const CellLocation location
          = immersed ? immersed->location(cell) : CellLocation::fluid;
        if (location == CellLocation::inactive
            || location == CellLocation::extension)
          continue;
        assemble_cell_and_surface(cell,
                                  location,
                                  scratch,
                                  with_matrix ? &local_matrix : nullptr,
                                  precond ? &local_mass : nullptr,
                                  laplace ? &local_laplace : nullptr,
                                  local_rhs,
                                  indices);
        zero_constraints.distribute_local_to_global(local_rhs,
                                                    indices,
                                                    system_rhs);
        if (with_matrix)
        {
          if (direct)
            zero_constraints.distribute_local_to_global(local_matrix,
                                                        indices,
                                                        monolithic_matrix);
          else
          {
            zero_constraints.distribute_local_to_global(local_matrix,
                                                        indices,
                                                        block_matrix);
            zero_constraints.distribute_local_to_global(local_mass,
                                                        indices,
                                                        pressure_mass_matrix);
            if (laplace)
              zero_constraints.distribute_local_to_global(
                local_laplace, indices, pressure_laplace_matrix);
          }
        }
      }
    if (immersed)
    {
      assemble_ghost_penalty(with_matrix ? &monolithic_matrix : nullptr);
      // DoFs no equation reaches: identity rows (their residual is zero).
      if (with_matrix)
        for (const auto i : inactive_dofs->dofs())
          monolithic_matrix.add(i, i, 1.);
    }
    system_rhs.compress(VectorOperation::add);
    if (immersed)
      finish_rigid_rows(with_matrix);
    if (with_matrix)
    {
      if (direct)
        monolithic_matrix.compress(VectorOperation::add);
      else
      {
        block_matrix.compress(VectorOperation::add);
        pressure_mass_matrix.compress(VectorOperation::add);
        if (laplace)
          pressure_laplace_matrix.compress(VectorOperation::add);
      }
      ++stats.matrix_assemblies;
    }
  }

  // The members defined here (the class is instantiated in
  // navier_stokes.cc).
  template ConvectionTreatment
  NavierStokesSolver<2>::effective_convection() const;
  template bool
  NavierStokesSolver<2>::jacobian_is_constant() const;
  template void
  NavierStokesSolver<2>::local_assemble(
    const typename DoFHandler<2>::active_cell_iterator &cell,
    ScratchData                                        &s,
    FullMatrix<double>                                 *local_matrix,
    FullMatrix<double>                                 *local_mass,
    FullMatrix<double>                                 *local_laplace,
    Vector<double>                                     &local_rhs,
    const bool                                          ignore_bodies) const;
  template void
  NavierStokesSolver<2>::evaluate_solution(const FEValues<2> &,
                                           ScratchData &,
                                           const ConvectionTreatment) const;
  template void
  NavierStokesSolver<2>::assemble_volume_terms(
    const FEValues<2>  &fv,
    ScratchData        &s,
    FullMatrix<double> *local_matrix,
    FullMatrix<double> *local_mass,
    FullMatrix<double> *local_laplace,
    Vector<double>     &local_rhs) const;
  template void
  NavierStokesSolver<2>::make_boundary_terms();
  template std::vector<std::string>
  NavierStokesSolver<2>::term_names() const;
  template void
  NavierStokesSolver<2>::assemble(const bool with_matrix);
} // namespace permeate
