// The flow solver with immersed rigid bodies: the immersed boundary handed
// to the solver, the sparsity pattern with the ghost faces, the rigid rows'
// assembly around the cell loop, and the cut cells' surface terms
// (source/fluid/nitsche_surface.cc defines them, source/fluid/ghost_penalty.cc
// the ghost penalty, include/permeate/fluid/rigid_unknowns.h the free
// bodies' unknowns and their elimination).
#include <permeate/fluid/navier_stokes.h>

#include "solver_internals.h"

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_interface_values.h>

#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <cmath>

namespace permeate
{
  using namespace dealii;



  template <int dim>
  void
  NavierStokesSolver<dim>::set_immersed_boundary(
    const ImmersedBoundary<dim> *ib,
    const ImmersedParameters    &parameters)
  {
    if (ib && prm.linear_solver != LinearSolverType::direct)
      throw std::runtime_error(
        "immersed particles need `Fluid solver/Linear solver = direct' (the "
        "rigid-body unknowns are eliminated with the factorised operator)");
    immersed     = ib;
    immersed_prm = parameters;
    matrix_valid = false;
    // The ghost penalty and the inactive DoFs exist only with bodies.
    if (!ib)
    {
      ghost_penalty.reset();
      inactive_dofs.reset();
    }
    else if (!ghost_penalty)
    {
      ghost_penalty = std::make_unique<fluid_internal::GhostPenalty<dim>>();
      inactive_dofs = std::make_unique<fluid_internal::InactiveDofs<dim>>();
    }
    // The viscous form follows the bodies (stress_form()).
    make_boundary_terms();
  }

  template <int dim>
  TimeDerivative
  NavierStokesSolver<dim>::time_derivative() const
  {
    TimeDerivative d;
    d.steady = steady;
    std::copy(bdf_a, bdf_a + 3, d.a);
    d.dt = dt;
    return d;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_ghost_penalty(
    TrilinosWrappers::SparseMatrix         *matrix,
    fluid_internal::ReplicatedSparseMatrix *change)
  {
    const typename fluid_internal::GhostPenalty<dim>::Input in{
      *space.mapping,
      *space.fe,
      zero_constraints,
      nu,
      immersed_prm.ghost_velocity,
      immersed_prm.ghost_pressure,
      time_derivative(),
      solution,
      old_solution,
      history_level()};
    ghost_penalty->assemble(in, matrix, change, system_rhs);
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::make_monolithic_pattern()
  {
    // The factorisation refers to the old matrix: release it first.
    direct_solver.reset();
    rigid.invalidate_schur();
    const auto coupling = fluid_internal::flow_coupling<dim>();
    monolithic_pattern  = std::make_unique<TrilinosWrappers::SparsityPattern>(
      space.locally_owned_dofs,
      space.locally_owned_dofs,
      space.locally_relevant_dofs,
      comm);
    DoFTools::make_sparsity_pattern(space.dof_handler,
                                    coupling,
                                    *monolithic_pattern,
                                    zero_constraints,
                                    false,
                                    Utilities::MPI::this_mpi_process(comm));
    if (ghost_penalty)
      ghost_penalty->add_to_pattern(zero_constraints,
                                    *monolithic_pattern,
                                    space.fe->n_dofs_per_cell());
    // Identity rows of the inactive DoFs.
    if (inactive_dofs)
      for (const auto i : inactive_dofs->dofs())
        monolithic_pattern->add(i, i);
    monolithic_pattern->compress();
    monolithic_matrix.reinit(*monolithic_pattern);
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::start_rigid_assembly(const bool with_matrix)
  {
    // The refactorising path accumulates the coupling columns in
    // RigidUnknowns, the local update in its own sparse columns.
    const bool local = local_update_active();
    rigid.start_assembly(with_matrix, !local, space.owned_partitioning, comm);
    if (with_matrix && local)
    {
      patch->rigid_columns.resize(rigid.size());
      for (auto &c : patch->rigid_columns)
        c.reinit(space.dof_handler.n_dofs());
    }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::finish_rigid_rows(const bool with_matrix)
  {
    if (rigid.empty())
      return;
    rigid.finish_rows(immersed->bodies(), time_derivative(), with_matrix, comm);
    if (with_matrix && !local_update_active())
      rigid.finish_columns([this](const BlockVector             &v,
                                  TrilinosWrappers::MPI::Vector &x)
                           { space.to_monolithic(v, x); },
                           space.locally_owned_dofs,
                           comm);
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_cell_and_surface(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    const CellLocation                                    location,
    ScratchData                                          &scratch,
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
      fluid_internal::NitscheSurface<dim>::assemble(
        {*space.mapping,
         *space.fe,
         nu,
         immersed_prm.nitsche_penalty,
         solution,
         immersed->bodies()},
        cell,
        immersed->cut_cell(cell),
        rigid,
        local_matrix,
        local_rhs,
        [&](const unsigned int k, const Vector<double> &column)
        { add_rigid_column(k, column, indices); });
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::add_rigid_column(
    const unsigned int                          k,
    const Vector<double>                       &local_column,
    const std::vector<types::global_dof_index> &indices)
  {
    if (!local_update_active())
    {
      zero_constraints.distribute_local_to_global(local_column,
                                                  indices,
                                                  rigid.column_assembly(k));
      return;
    }
    // The local update's sparse column, condensed like a vector.
    auto &column = patch->rigid_columns[k];
    for (unsigned int i = 0; i < indices.size(); ++i)
    {
      if (local_column(i) == 0.)
        continue;
      if (!zero_constraints.is_constrained(indices[i]))
        column.add(indices[i], 0, local_column(i));
      else
        for (const auto &e :
             *zero_constraints.get_constraint_entries(indices[i]))
          column.add(e.first, 0, local_column(i) * e.second);
    }
  }

  template void
  NavierStokesSolver<2>::set_immersed_boundary(const ImmersedBoundary<2> *,
                                               const ImmersedParameters &);
  template TimeDerivative
  NavierStokesSolver<2>::time_derivative() const;
  template void
  NavierStokesSolver<2>::assemble_ghost_penalty(
    TrilinosWrappers::SparseMatrix *,
    fluid_internal::ReplicatedSparseMatrix *);
  template void
  NavierStokesSolver<2>::make_monolithic_pattern();
  template void
  NavierStokesSolver<2>::start_rigid_assembly(bool);
  template void
  NavierStokesSolver<2>::finish_rigid_rows(bool);
  template void
  NavierStokesSolver<2>::assemble_cell_and_surface(
    const DoFHandler<2>::active_cell_iterator &,
    CellLocation,
    ScratchData &,
    FullMatrix<double> *,
    FullMatrix<double> *,
    FullMatrix<double> *,
    Vector<double> &,
    std::vector<types::global_dof_index> &);
  template void
  NavierStokesSolver<2>::add_rigid_column(
    unsigned int,
    const Vector<double> &,
    const std::vector<types::global_dof_index> &);
} // namespace permeate
