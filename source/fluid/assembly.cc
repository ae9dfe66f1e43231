// The discrete equations of the flow (fluid_internal::FlowAssembler,
// source/fluid/flow_assembler.h): a cell's terms (cell_terms.cc,
// boundary_terms.cc, and through ImmersedTerms nitsche_surface.cc and
// ghost_penalty.cc), the global loop, the rigid rows and columns. The weak
// form is in include/permeate/fluid/navier_stokes.h.
#include <permeate/fluid/navier_stokes.h>

#include "flow_assembler.h"
#include "flow_linear_solver.h"
#include "local_update_solver.h"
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



  namespace fluid_internal
  {
    template <int dim>
    ConvectionTreatment
    FlowAssembler<dim>::effective_convection() const
    {
      // A steady problem with convection is solved by Newton's method,
      // whatever treatment the time stepping will use (and the first stage
      // of the Reynolds-number continuation without convection).
      if (flow.steady && flow.stokes_stage)
        return ConvectionTreatment::off;
      if (flow.steady && flow.prm.convection != ConvectionTreatment::off)
        return ConvectionTreatment::implicit;
      return flow.prm.convection;
    }

    template <int dim>
    bool
    FlowAssembler<dim>::jacobian_is_constant() const
    {
      const ConvectionTreatment c = effective_convection();
      return c == ConvectionTreatment::off
             || c == ConvectionTreatment::explicit_;
    }

    template <int dim>
    bool
    FlowAssembler<dim>::stress_form() const
    {
      const FluidParameters &prm = flow.prm;
      return prm.viscous_form == "stress"
             || (prm.viscous_form == "auto"
                 && (flow.immersed != nullptr || flow.domain.has_particle()));
    }

    template <int dim>
    const BlockVector &
    FlowAssembler<dim>::history_level() const
    {
      return flow.interpolated_history ? flow.history_solution
                                       : flow.older_solution;
    }

    template <int dim>
    void
    FlowAssembler<dim>::make_boundary_terms()
    {
      boundary_terms = fluid_internal::make_boundary_terms<dim>(
        flow.prm,
        flow.exact != nullptr,
        stress_form(),
        flow.prm.inlet_pressure / flow.domain.scaling().pressure());
    }

    template <int dim>
    void
    FlowAssembler<dim>::local_assemble(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      CellScratch<dim>                                     &s,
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

      const TermInput<dim> in{flow.nu,
                              flow.time,
                              time_derivative(),
                              {flow.extrapolation[0], flow.extrapolation[1]},
                              effective_convection(),
                              stress_form(),
                              flow.prm.grad_div,
                              flow.exact.get(),
                              flow.solution,
                              flow.old_solution,
                              history_level()};
      LocalSystem local{local_matrix, local_mass, local_laplace, local_rhs};
      const CellLocation location = flow.immersed && !ignore_bodies
                                      ? flow.immersed->geometry.location(cell)
                                      : CellLocation::fluid;
      if (location == CellLocation::fluid)
      {
        s.fe_values.reinit(cell);
        CellTerms<dim>::assemble(cell, in, s.fe_values, s, local);
      }
      else if (location == CellLocation::cut)
      {
        // Only the fluid part of a cut cell carries the flow equations.
        FEValues<dim> fluid_part(s.fe_values.get_mapping(),
                                 s.fe_values.get_fe(),
                                 flow.immersed->geometry.cut_cell(cell).fluid,
                                 s.fe_values.get_update_flags());
        fluid_part.reinit(cell);
        CellTerms<dim>::assemble(cell, in, fluid_part, s, local);
      }
      // Extension and inactive cells: no fluid, no volume terms.
      if (cell->at_boundary())
        for (const auto &term : boundary_terms)
          term->assemble(cell, in, s, local);
    }

    template <int dim>
    void
    FlowAssembler<dim>::assemble(const bool with_matrix)
    {
      if (flow.linear_solver->local_update_active())
      {
        flow.linear_solver->local_update->assemble(with_matrix);
        return;
      }
      if (with_matrix)
        flow.factorization_current = false;
      TimerOutput::Scope t(flow.timer,
                           with_matrix ? "assembly (matrix + rhs)"
                                       : "assembly (rhs)");
      const bool direct  = flow.prm.linear_solver == LinearSolverType::direct;
      const bool precond = with_matrix && !direct;
      const bool laplace = precond && !flow.steady;
      if (with_matrix)
      {
        if (direct)
          flow.monolithic_matrix = 0;
        else
        {
          flow.block_matrix            = 0;
          flow.pressure_mass_matrix    = 0;
          flow.pressure_laplace_matrix = 0;
        }
      }
      flow.system_rhs = 0;
      if (flow.immersed)
        start_rigid_assembly(with_matrix);

      CellScratch<dim>   scratch(*flow.space.mapping, *flow.space.fe);
      const unsigned int nd = flow.space.fe->n_dofs_per_cell();
      FullMatrix<double> local_matrix(nd, nd), local_mass(nd, nd),
        local_laplace(nd, nd);
      Vector<double>                       local_rhs(nd);
      std::vector<types::global_dof_index> indices(nd);

      for (const auto &cell : flow.space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          const CellLocation location
            = flow.immersed ? flow.immersed->geometry.location(cell)
                            : CellLocation::fluid;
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
          flow.zero_constraints.distribute_local_to_global(local_rhs,
                                                           indices,
                                                           flow.system_rhs);
          if (with_matrix)
          {
            if (direct)
              flow.zero_constraints.distribute_local_to_global(
                local_matrix, indices, flow.monolithic_matrix);
            else
            {
              flow.zero_constraints.distribute_local_to_global(
                local_matrix, indices, flow.block_matrix);
              flow.zero_constraints.distribute_local_to_global(
                local_mass, indices, flow.pressure_mass_matrix);
              if (laplace)
                flow.zero_constraints.distribute_local_to_global(
                  local_laplace, indices, flow.pressure_laplace_matrix);
            }
          }
        }
      if (flow.immersed)
      {
        assemble_ghost_penalty(with_matrix ? &flow.monolithic_matrix : nullptr);
        // DoFs no equation reaches: identity rows (their residual is zero).
        if (with_matrix)
          flow.immersed->add_identity_rows(flow.monolithic_matrix);
      }
      flow.system_rhs.compress(VectorOperation::add);
      if (flow.immersed)
        finish_rigid_rows(with_matrix);
      if (with_matrix)
      {
        if (direct)
          flow.monolithic_matrix.compress(VectorOperation::add);
        else
        {
          flow.block_matrix.compress(VectorOperation::add);
          flow.pressure_mass_matrix.compress(VectorOperation::add);
          if (laplace)
            flow.pressure_laplace_matrix.compress(VectorOperation::add);
        }
        ++flow.stats.matrix_assemblies;
      }
    }

    template <int dim>
    TimeDerivative
    FlowAssembler<dim>::time_derivative() const
    {
      TimeDerivative d;
      d.steady = flow.steady;
      std::copy(flow.bdf_a, flow.bdf_a + 3, d.a);
      d.dt = flow.dt;
      return d;
    }

    template <int dim>
    void
    FlowAssembler<dim>::assemble_ghost_penalty(
      TrilinosWrappers::SparseMatrix *matrix,
      ReplicatedSparseMatrix         *change)
    {
      const typename GhostPenalty<dim>::Input in{
        *flow.space.mapping,
        *flow.space.fe,
        flow.zero_constraints,
        flow.nu,
        flow.immersed->parameters.ghost_velocity,
        flow.immersed->parameters.ghost_pressure,
        time_derivative(),
        flow.solution,
        flow.old_solution,
        history_level()};
      flow.immersed->ghost_penalty.assemble(in,
                                            matrix,
                                            change,
                                            flow.system_rhs);
    }

    template <int dim>
    void
    FlowAssembler<dim>::start_rigid_assembly(const bool with_matrix)
    {
      // The refactorising path accumulates the coupling columns in
      // RigidUnknowns, the local update in its own sparse columns.
      const bool local = flow.linear_solver->local_update_active();
      flow.rigid.start_assembly(with_matrix,
                                !local,
                                flow.space.owned_partitioning,
                                flow.comm);
      if (with_matrix && local)
      {
        flow.linear_solver->local_update->state().rigid_columns.resize(
          flow.rigid.size());
        for (auto &c : flow.linear_solver->local_update->state().rigid_columns)
          c.reinit(flow.space.dof_handler.n_dofs());
      }
    }

    template <int dim>
    void
    FlowAssembler<dim>::finish_rigid_rows(const bool with_matrix)
    {
      if (flow.rigid.empty())
        return;
      flow.rigid.finish_rows(flow.immersed->geometry.bodies(),
                             time_derivative(),
                             with_matrix,
                             flow.comm);
      if (with_matrix && !flow.linear_solver->local_update_active())
        flow.rigid.finish_columns([this](const BlockVector             &v,
                                         TrilinosWrappers::MPI::Vector &x)
                                  { flow.space.to_monolithic(v, x); },
                                  flow.space.locally_owned_dofs,
                                  flow.comm);
    }

    template <int dim>
    void
    FlowAssembler<dim>::assemble_cell_and_surface(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const CellLocation                                    location,
      CellScratch<dim>                                     &scratch,
      FullMatrix<double>                                   *local_matrix,
      FullMatrix<double>                                   *local_pressure_mass,
      FullMatrix<double>                   *local_pressure_laplace,
      Vector<double>                       &local_rhs,
      std::vector<types::global_dof_index> &indices)
    {
      local_assemble(cell,
                     scratch,
                     local_matrix,
                     local_pressure_mass,
                     local_pressure_laplace,
                     local_rhs);
      cell->get_dof_indices(indices);
      if (location == CellLocation::cut)
        flow.immersed->assemble_surface(flow.space,
                                        flow.nu,
                                        flow.solution,
                                        cell,
                                        flow.rigid,
                                        local_matrix,
                                        local_rhs,
                                        [&](const unsigned int    k,
                                            const Vector<double> &column) {
                                          add_rigid_column(k, column, indices);
                                        });
    }

    template <int dim>
    void
    FlowAssembler<dim>::add_rigid_column(
      const unsigned int                          k,
      const Vector<double>                       &local_column,
      const std::vector<types::global_dof_index> &indices)
    {
      if (!flow.linear_solver->local_update_active())
      {
        flow.zero_constraints.distribute_local_to_global(
          local_column, indices, flow.rigid.column_assembly(k));
        return;
      }
      // The local update's sparse column, condensed like a vector.
      auto &column = flow.linear_solver->local_update->state().rigid_columns[k];
      for (unsigned int i = 0; i < indices.size(); ++i)
      {
        if (local_column(i) == 0.)
          continue;
        if (!flow.zero_constraints.is_constrained(indices[i]))
          column.add(indices[i], 0, local_column(i));
        else
          for (const auto &e :
               *flow.zero_constraints.get_constraint_entries(indices[i]))
            column.add(e.first, 0, local_column(i) * e.second);
      }
    }

    template class FlowAssembler<2>;
    template class FlowAssembler<3>;
  } // namespace fluid_internal

} // namespace permeate
