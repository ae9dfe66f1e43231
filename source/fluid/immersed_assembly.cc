// Immersed rigid bodies in the Taylor-Hood flow: a cut finite element method
// (CutFEM) with Nitsche's method on the body surfaces, a ghost penalty, and
// the free bodies' velocities as unknowns of the same system.
//
// Non-dimensional (core/scaling.h), nu = 1/Re, sigma(u, p) = 2 nu eps(u) - p I
// (the stress form of the viscous term, see NavierStokesSolver::stress_form),
// Omega_f the fluid part of the mesh, Gamma the body surfaces with the normal
// n pointing out of the fluid, w = V + omega e_z x (x - X) a body's rigid
// velocity, y = Y + theta e_z x (x - X) its test function, h the cell size.
// For all (v, q, Y, theta), besides the volume terms of the flow over
// Omega_f (navier_stokes.cc):
//
//   - (sigma(u, p) n, v - y)_Gamma                    consistency
//   - (2 nu eps(v) n - q n, u - w)_Gamma              symmetry (adjoint)
//   + gamma_N nu / h (u - w, v - y)_Gamma             Nitsche penalty
//   + g_u(u, v) - g_p(p, q)                           ghost penalty
//   + M (d V/dt) . Y + I (d omega/dt) theta - F_ext . Y - T_ext theta
//                                                     free bodies' momentum
//
// (Nitsche 1971; for Stokes with cut elements: Burman & Hansbo 2014, ESAIM
// M2AN 48:859; Massing, Larson, Logg & Rognes 2014, J. Sci. Comput. 61:604;
// Taylor-Hood on cut meshes: Guzman & Olshanskii 2018, Math. Comp. 87:2091.)
// The terms with y are the body's momentum balance with the hydrodynamic
// force
//
//   F = int_Gamma ( -sigma(u, p) n + gamma_N nu / h (u - w) ) ds,
//
// the consistent flux of the discrete problem: at the solution, M dV/dt =
// F + F_ext holds exactly (to the Newton tolerance), and the fluid sees the
// body's velocity in the same solve. No sub-iteration between fluid and
// particles: stable at any density ratio (the added mass is implicit).
//
// The ghost penalty on the faces of cut and extension cells is defined in
// source/fluid/ghost_penalty.cc.
//
// The rigid unknowns W (dim + 1 per free body in 2D) are eliminated by a
// Schur complement with the factorised fluid operator K:
//   [K  B ] [x]   [f]      K Z = B (one back-substitution per unknown),
//   [B^T D] [W] = [g],     (D - B^T Z) W = g - B^T K^-1 f,  x = K^-1 f - Z W,
// the columns B equal the rows by the symmetry of the coupling terms.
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

  using fluid_internal::rigid_mode;
  using fluid_internal::rigid_modes;

  namespace
  {
    /// Row @p i of the cell matrix of the Nitsche terms at surface point
    /// @p q: consistency, symmetry and penalty for the velocity rows, the
    /// continuity coupling -(q n, u) for the pressure rows; @p eps_i_n is
    /// 2 nu eps(v_i) n of the row's shape function.
    template <int dim>
    void
    add_nitsche_row(const FEValues<dim>             &fs,
                    const unsigned int               q,
                    const unsigned int               i,
                    const std::vector<unsigned int> &component,
                    const Tensor<1, dim>            &eps_i_n,
                    const Tensor<1, dim>            &n,
                    const double                     nu,
                    const double                     penalty,
                    const double                     JxW,
                    FullMatrix<double>              &matrix)
    {
      const unsigned int ci    = component[i];
      const double       phi_i = fs.shape_value(i, q);
      for (unsigned int j = 0; j < component.size(); ++j)
      {
        const unsigned int    cj    = component[j];
        const double          phi_j = fs.shape_value(j, q);
        const Tensor<1, dim> &gj    = fs.shape_grad(j, q);
        double                a     = 0;
        if (ci < dim && cj < dim)
        {
          // -(2 nu eps(phi_j) n)_ci phi_i - (2 nu eps(v_i) n)_cj phi_j
          const double eps_j_n_ci
            = nu * (gj[ci] * n[cj] + (ci == cj ? gj * n : 0.));
          a = -eps_j_n_ci * phi_i - eps_i_n[cj] * phi_j
              + (ci == cj ? penalty * phi_i * phi_j : 0.);
        }
        else if (ci < dim)
          a = phi_j * n[ci] * phi_i;
        else if (cj < dim)
          a = phi_i * n[cj] * phi_j;
        matrix(i, j) += a * JxW;
      }
    }
  } // namespace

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
    // The ghost penalty exists only with bodies; a new one has no faces.
    if (!ib)
      ghost_penalty.reset();
    else if (!ghost_penalty)
      ghost_penalty = std::make_unique<fluid_internal::GhostPenalty<dim>>();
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
      *mapping,
      *fe,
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
      locally_owned_dofs, locally_owned_dofs, locally_relevant_dofs, comm);
    DoFTools::make_sparsity_pattern(dof_handler,
                                    coupling,
                                    *monolithic_pattern,
                                    zero_constraints,
                                    false,
                                    Utilities::MPI::this_mpi_process(comm));
    if (ghost_penalty)
      ghost_penalty->add_to_pattern(zero_constraints,
                                    *monolithic_pattern,
                                    fe->n_dofs_per_cell());
    // Identity rows of the inactive DoFs.
    for (const auto i : inactive_dofs)
      monolithic_pattern->add(i, i);
    monolithic_pattern->compress();
    monolithic_matrix.reinit(*monolithic_pattern);
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::mark_inactive_dofs()
  {
    inactive_dofs.clear();
    if (!immersed)
      return;
    std::vector<bool> reached(locally_relevant_dofs.n_elements(), false);
    std::vector<types::global_dof_index> indices(fe->n_dofs_per_cell());
    const auto reach = [&](const types::global_dof_index i)
    {
      if (locally_relevant_dofs.is_element(i))
        reached[locally_relevant_dofs.index_within_set(i)] = true;
    };
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (!cell->is_artificial()
          && immersed->location(cell) != CellLocation::inactive)
      {
        cell->get_dof_indices(indices);
        for (const auto i : indices)
        {
          reach(i);
          // The masters of a constrained DoF of an active cell receive its
          // equation.
          if (const auto *entries = zero_constraints.get_constraint_entries(i))
            for (const auto &e : *entries)
              reach(e.first);
        }
      }
    for (const auto i : locally_owned_dofs)
      if (!reached[locally_relevant_dofs.index_within_set(i)])
        inactive_dofs.push_back(i);
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::set_inactive_dofs_to_rigid_motion()
  {
    // Collective (vector compress and ghost update below): every rank
    // takes part if any has inactive DoFs.
    if (!immersed || !Utilities::MPI::logical_or(!inactive_dofs.empty(), comm))
      return;
    if (support_points.empty())
    {
      DoFTools::map_dofs_to_support_points(*mapping,
                                           dof_handler,
                                           support_points);
      relevant_component.assign(locally_relevant_dofs.n_elements(), dim);
      std::vector<types::global_dof_index> indices(fe->n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
        {
          cell->get_dof_indices(indices);
          for (unsigned int i = 0; i < indices.size(); ++i)
            relevant_component[locally_relevant_dofs.index_within_set(
              indices[i])]
              = fe->system_to_component_index(i).first;
        }
    }
    const auto &bodies = immersed->bodies();
    const auto  disks  = immersed->disk_centres();
    BlockVector owned(owned_partitioning, comm);
    owned = solution;
    for (const auto i : inactive_dofs)
    {
      const unsigned int c
        = relevant_component[locally_relevant_dofs.index_within_set(i)];
      double value = 0;
      if (c < dim)
      {
        const Point<dim> &x = support_points[i];
        for (const auto &[b, centre] : disks)
          if (x.distance(centre) <= bodies[b].radius)
          {
            const auto [v, spin] = rigid.motion(bodies[b], b);
            value = v[c] + spin * rigid_mode<dim>(dim, x - centre)[c];
            break;
          }
      }
      owned(i) = value;
    }
    owned.compress(VectorOperation::insert);
    solution = owned;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::start_rigid_assembly(const bool with_matrix)
  {
    // The refactorising path accumulates the coupling columns in
    // RigidUnknowns, the local update in its own sparse columns.
    const bool local = local_update_active();
    rigid.start_assembly(with_matrix, !local, owned_partitioning, comm);
    if (with_matrix && local)
    {
      patch->rigid_columns.resize(rigid.size());
      for (auto &c : patch->rigid_columns)
        c.reinit(dof_handler.n_dofs());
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
                           { to_monolithic(v, x); },
                           locally_owned_dofs,
                           comm);
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_immersed_surface(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    const CutCell<dim>                                   &cut,
    const std::vector<types::global_dof_index>           &indices,
    FullMatrix<double>                                   *local_matrix,
    Vector<double>                                       &local_rhs)
  {
    const unsigned int nd = fe->n_dofs_per_cell();
    const double       penalty
      = immersed_prm.nitsche_penalty * nu / fluid_internal::mesh_size(cell);
    const auto               &bodies = immersed->bodies();
    std::vector<unsigned int> component(nd);
    for (unsigned int i = 0; i < nd; ++i)
      component[i] = fe->system_to_component_index(i).first;

    for (const auto &piece : cut.surface)
    {
      const unsigned int                           nq = piece.quadrature.size();
      const fluid_internal::SurfaceEvaluation<dim> surface(
        *mapping, *fe, piece.quadrature, cell, solution);
      const auto &fs             = surface.fe_values;
      const auto &[u, grad_u, p] = surface.values;

      const int first      = rigid.first(piece.body);
      const auto [V, spin] = rigid.motion(bodies[piece.body], piece.body);
      std::array<Vector<double>, rigid_modes> columns;
      for (auto &c : columns)
        c.reinit(nd);

      for (unsigned int q = 0; q < nq; ++q)
      {
        const double          JxW = piece.quadrature.weight(q);
        const Tensor<1, dim> &n   = piece.normals[q];
        const Tensor<1, dim>  r   = fs.quadrature_point(q) - piece.centre;
        std::array<Tensor<1, dim>, rigid_modes> zeta;
        for (unsigned int k = 0; k < rigid_modes; ++k)
          zeta[k] = rigid_mode<dim>(k, r);
        const Tensor<1, dim> w = V + spin * zeta[dim];
        const Tensor<1, dim> sigma_n
          = nu * ((grad_u[q] + transpose(grad_u[q])) * n) - p[q] * n;
        const Tensor<1, dim> diff = u[q] - w;

        for (unsigned int i = 0; i < nd; ++i)
        {
          const unsigned int    ci    = component[i];
          const double          phi_i = fs.shape_value(i, q);
          const Tensor<1, dim> &gi    = fs.shape_grad(i, q);
          // 2 nu eps(v_i) n for v_i = phi_i e_ci.
          Tensor<1, dim> eps_i_n;
          double         R_i;
          if (ci < dim)
          {
            eps_i_n = nu * gi * n[ci];
            eps_i_n[ci] += nu * (gi * n);
            R_i = -sigma_n[ci] * phi_i - eps_i_n * diff
                  + penalty * diff[ci] * phi_i;
            for (unsigned int k = 0; k < rigid_modes; ++k)
              columns[k](i)
                += (eps_i_n * zeta[k] - penalty * zeta[k][ci] * phi_i) * JxW;
          }
          else
          {
            R_i = phi_i * (n * diff);
            for (unsigned int k = 0; k < rigid_modes; ++k)
              columns[k](i) -= phi_i * (n * zeta[k]) * JxW;
          }
          local_rhs(i) -= R_i * JxW;

          if (local_matrix)
            add_nitsche_row(
              fs, q, i, component, eps_i_n, n, nu, penalty, JxW, *local_matrix);
        }

        if (first >= 0)
          for (unsigned int l = 0; l < rigid_modes; ++l)
          {
            // -R_Y: the hydrodynamic force (torque) on the body.
            rigid.residual()[first + l]
              -= (sigma_n * zeta[l] - penalty * (diff * zeta[l])) * JxW;
            if (local_matrix)
              for (unsigned int k = 0; k < rigid_modes; ++k)
                rigid.block()(first + l, first + k)
                  += penalty * (zeta[l] * zeta[k]) * JxW;
          }
      }
      if (first >= 0 && local_matrix)
        for (unsigned int k = 0; k < rigid_modes; ++k)
          add_rigid_column(first + k, columns[k], indices);
    }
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
      assemble_immersed_surface(
        cell, immersed->cut_cell(cell), indices, local_matrix, local_rhs);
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
  NavierStokesSolver<2>::mark_inactive_dofs();
  template void
  NavierStokesSolver<2>::set_inactive_dofs_to_rigid_motion();
  template void
  NavierStokesSolver<2>::start_rigid_assembly(bool);
  template void
  NavierStokesSolver<2>::finish_rigid_rows(bool);
  template void
  NavierStokesSolver<2>::assemble_immersed_surface(
    const DoFHandler<2>::active_cell_iterator &,
    const CutCell<2> &,
    const std::vector<types::global_dof_index> &,
    FullMatrix<double> *,
    Vector<double> &);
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
