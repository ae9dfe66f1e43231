// The flow solver's assembly loops: a cell's terms (source/fluid/
// cell_terms.cc, boundary_terms.cc, nitsche_surface.cc) and the global loop;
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

    const fluid_internal::TermInput<dim> in{nu,
                                            time,
                                            time_derivative(),
                                            {extrapolation[0],
                                             extrapolation[1]},
                                            effective_convection(),
                                            stress_form(),
                                            prm.grad_div,
                                            exact.get(),
                                            solution,
                                            old_solution,
                                            history_level()};
    fluid_internal::LocalSystem          local{local_matrix,
                                      local_mass,
                                      local_laplace,
                                      local_rhs};
    const CellLocation                   location = immersed && !ignore_bodies
                                                      ? immersed->location(cell)
                                                      : CellLocation::fluid;
    if (location == CellLocation::fluid)
    {
      s.fe_values.reinit(cell);
      fluid_internal::CellTerms<dim>::assemble(cell, in, s.fe_values, s, local);
    }
    else if (location == CellLocation::cut)
    {
      // Only the fluid part of a cut cell carries the flow equations.
      FEValues<dim> fluid_part(s.fe_values.get_mapping(),
                               s.fe_values.get_fe(),
                               immersed->cut_cell(cell).fluid,
                               s.fe_values.get_update_flags());
      fluid_part.reinit(cell);
      fluid_internal::CellTerms<dim>::assemble(cell, in, fluid_part, s, local);
    }
    // Extension and inactive cells: no fluid, no volume terms.
    if (cell->at_boundary())
      for (const auto &term : boundary_terms)
        term->assemble(cell, in, s, local);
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

    ScratchData        scratch(*space.mapping, *space.fe);
    const unsigned int nd = space.fe->n_dofs_per_cell();
    FullMatrix<double> local_matrix(nd, nd), local_mass(nd, nd),
      local_laplace(nd, nd);
    Vector<double>                       local_rhs(nd);
    std::vector<types::global_dof_index> indices(nd);

    for (const auto &cell : space.dof_handler.active_cell_iterators())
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
  NavierStokesSolver<2>::make_boundary_terms();
  template std::vector<std::string>
  NavierStokesSolver<2>::term_names() const;
  template void
  NavierStokesSolver<2>::assemble(const bool with_matrix);
} // namespace permeate
