// The local-update solver of the flow with immersed bodies (Fluid solver/
// Particle operator = local update).
//
// The bodies change the flow operator only on the cells they cut, cover or
// reach with the ghost penalty: A = A0 + dA, with A0 the operator of the same
// mesh without bodies and dA supported on those cells. A0 does not move with
// the bodies: it is factorised once (per mesh, time-step coefficient, and -
// with Newton's method - Jacobian update). Each solve is then FGMRES on the
// true system, with the rigid unknowns W of the free bodies eliminated
// exactly through the small block D (x the fluid unknowns):
//
//   A_r x = (A - B D^-1 B^T) x = f - B D^-1 g,     W = D^-1 (g - B^T x),
//
// preconditioned around the factorisation of A0 by one of
//   capacitance  Woodbury's identity on each block of the change
//                (fluid/capacitance_preconditioner.cc): exact for one
//                block, so that FGMRES stops after one iteration;
//   patch        a symmetric Schwarz step with exact solves on a patch
//                around the bodies (fluid/patch_preconditioner.cc);
// `Particle preconditioner = auto' takes the first for one block, the
// second otherwise.
//
// The change dA, the columns B and the patch are small; they are held on
// every process (fluid_internal::ReplicatedSparseMatrix, merged in a fixed
// order), and the small factorisations are done on every process, so that
// the result does not depend on the order of messages (bit-identical runs on
// the same processes) and agrees between process counts to the solver
// tolerance.
//
// When FGMRES does not converge (fluid_internal::LocalUpdateFailure), the
// step falls back to a new factorisation of the whole operator
// (solve_linear_system); the run summary counts the fallbacks.
#include <permeate/fluid/navier_stokes.h>

#include "solver_internals.h"

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace permeate
{
  using namespace dealii;
  using TrilinosVector = TrilinosWrappers::MPI::Vector;

  namespace
  {
    unsigned int
    position_in(const std::vector<types::global_dof_index> &sorted,
                const types::global_dof_index               i)
    {
      const auto it = std::lower_bound(sorted.begin(), sorted.end(), i);
      Assert(it != sorted.end() && *it == i, ExcInternalError());
      return it - sorted.begin();
    }

    /// FGMRES restart length of the local update: with either
    /// preconditioner it converges in far fewer iterations.
    constexpr unsigned int local_update_restart = 50;
  } // namespace

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_base_operator()
  {
    if (!patch)
      patch = std::make_unique<PatchSolver>();
    PatchSolver &ps    = *patch;
    const double a0    = steady ? 0. : bdf_a[0] / dt;
    const auto   match = [a0](const typename PatchSolver::BaseOperator &b)
    { return std::abs(b.time_coeff - a0) <= 1e-14 * std::abs(a0); };
    if (jacobian_stale
        || (ps.base && ps.base->matrix.m() != monolithic_pattern->n_rows()))
      ps.base_stash.clear(); // a new linearisation or mesh: all are stale
    else if (ps.base && match(*ps.base))
      return;
    else
    {
      // Another time coefficient: keep the current A0, take a stashed one
      // if it matches.
      if (ps.base)
        ps.base_stash.push_front(std::move(ps.base));
      for (auto it = ps.base_stash.begin(); it != ps.base_stash.end(); ++it)
        if (match(**it))
        {
          ps.base = std::move(*it);
          ps.base_stash.erase(it);
          break;
        }
      while (ps.base_stash.size() > PatchSolver::max_stashed_bases)
        ps.base_stash.pop_back();
      if (ps.base)
      {
        ps.base_block_dofs.clear(); // the patch's rows of A0
        return;
      }
    }
    TimerOutput::Scope t(timer, "particle-free operator");
    if (!ps.base)
      ps.base = std::make_unique<typename PatchSolver::BaseOperator>();
    typename PatchSolver::BaseOperator &base = *ps.base;
    if (base.matrix.m() != monolithic_pattern->n_rows() || base.matrix.m() == 0)
      base.matrix.reinit(*monolithic_pattern);
    base.matrix = 0;
    ScratchData                          scratch(*space.mapping, *space.fe);
    const unsigned int                   nd = space.fe->n_dofs_per_cell();
    FullMatrix<double>                   local_matrix(nd, nd);
    Vector<double>                       local_rhs(nd);
    std::vector<types::global_dof_index> indices(nd);
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        local_assemble(
          cell, scratch, &local_matrix, nullptr, nullptr, local_rhs, true);
        cell->get_dof_indices(indices);
        zero_constraints.distribute_local_to_global(local_matrix,
                                                    indices,
                                                    base.matrix);
      }
    base.matrix.compress(VectorOperation::add);
    // Every A0 of this patch solver has the mesh's pattern: a new one (a
    // new time coefficient) and A0^T take the ordering of the last.
    if (!ps.base_stash.empty())
      base.solver.use_ordering_of(ps.base_stash.front()->solver);
    base.solver.initialize(base.matrix,
                           prm.direct_solver_package,
                           prm.serial_direct_solver);
    base.caches.clear(); // inverse entries of the old A0
    if (use_capacitance())
    {
      base.transpose.use_ordering_of(base.solver);
      base.transpose.initialize_transpose(base.matrix,
                                          prm.serial_direct_solver);
    }
    ++stats.preconditioner_builds;
    base.time_coeff = a0;
    ps.base_block_dofs.clear(); // the patch's rows of A0 are out of date
    jacobian_stale = false;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_with_local_update(const bool with_matrix)
  {
    TimerOutput::Scope t(timer,
                         with_matrix ? "assembly (rhs + local operator)"
                                     : "assembly (rhs)");
    if (with_matrix)
      assemble_base_operator();
    PatchSolver &ps = *patch;

    system_rhs = 0;
    start_rigid_assembly(with_matrix);
    if (with_matrix)
      ps.change.reinit(space.dof_handler.n_dofs(), &zero_constraints);

    ScratchData        scratch(*space.mapping, *space.fe);
    const unsigned int nd = space.fe->n_dofs_per_cell();
    FullMatrix<double> local_matrix(nd, nd), base_local(nd, nd);
    Vector<double>     local_rhs(nd), base_rhs(nd);
    std::vector<types::global_dof_index> indices(nd);
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const CellLocation location = immersed->location(cell);
        const bool         modified = location != CellLocation::fluid;
        cell->get_dof_indices(indices);
        if (location == CellLocation::fluid || location == CellLocation::cut)
        {
          assemble_cell_and_surface(cell,
                                    location,
                                    scratch,
                                    with_matrix && modified ? &local_matrix
                                                            : nullptr,
                                    nullptr,
                                    nullptr,
                                    local_rhs,
                                    indices);
          zero_constraints.distribute_local_to_global(local_rhs,
                                                      indices,
                                                      system_rhs);
        }
        else
          local_matrix = 0;
        if (with_matrix && modified)
        {
          // dA_K = A_K - A0_K, entered as two condensed contributions.
          local_assemble(
            cell, scratch, &base_local, nullptr, nullptr, base_rhs, true);
          base_local *= -1.;
          zero_constraints.distribute_local_to_global(local_matrix,
                                                      indices,
                                                      ps.change);
          zero_constraints.distribute_local_to_global(base_local,
                                                      indices,
                                                      ps.change);
        }
      }
    {
      TimerOutput::Scope t2(timer, "ghost penalty");
      assemble_ghost_penalty(nullptr, with_matrix ? &ps.change : nullptr);
    }
    // Inactive DoFs: A has the identity row e_i; the cells above removed
    // A0's row (all cells around an inactive DoF are inactive).
    if (with_matrix)
      for (const auto i : inactive_dofs->dofs())
        ps.change.add(i, i, 1.);
    system_rhs.compress(VectorOperation::add);
    finish_rigid_rows(with_matrix);
    if (with_matrix)
    {
      TimerOutput::Scope t3(timer, "change merge");
      ps.change.compress(comm);
      for (auto &c : ps.rigid_columns)
        c.compress(comm);
      ++stats.matrix_assemblies;
      ps.build(
        rigid.block(),
        use_capacitance(),
        prm.particle_preconditioner == "auto",
        [this] { return patch_dofs(); },
        space.locally_owned_dofs,
        comm,
        timer);
    }
  }

  template <int dim>
  std::vector<types::global_dof_index>
  NavierStokesSolver<dim>::patch_dofs() const
  {
    // The cells within (layers + 1/2) cell diameters of a body surface, at
    // least within layers/2 radii (the width the patch has at d/h = 4, kept
    // relative to the particle on finer meshes: at d/h = 16 two layers
    // are a quarter radius, and FGMRES took 497 iterations in the 46
    // solves of the 40-step passage benchmark, 259 with six layers; 2026-
    // 12-24), and every cell the bodies modify; all processes' DoFs of them.
    const auto                           disks  = immersed->disk_centres();
    const auto                          &bodies = immersed->bodies();
    const double                         layers = prm.particle_patch_layers;
    std::vector<types::global_dof_index> local_dofs,
      indices(space.fe->n_dofs_per_cell());
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        bool near = immersed->location(cell) != CellLocation::fluid;
        for (unsigned int k = 0; k < disks.size() && !near; ++k)
        {
          const double radius = bodies[disks[k].first].radius;
          near                = cell->center().distance(disks[k].second)
                 < radius
                     + std::max((layers + 0.5) * cell->diameter(),
                                layers * radius / 2);
        }
        if (!near)
          continue;
        cell->get_dof_indices(indices);
        local_dofs.insert(local_dofs.end(), indices.begin(), indices.end());
      }
    // Every DoF the change or the coupling columns reach, whatever the
    // geometry says (the masters of hanging nodes, the ghost faces'
    // neighbours).
    auto       dofs    = all_gather_concatenated(local_dofs, comm);
    const auto changed = patch->change_dofs();
    dofs.insert(dofs.end(), changed.begin(), changed.end());
    std::sort(dofs.begin(), dofs.end());
    dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
    return dofs;
  }

  namespace fluid_internal
  {
    void
    PatchSolver::apply_change(const std::vector<double> &x_P,
                              std::vector<double>       &y_P,
                              const double               factor) const
    {
      // y_P += factor (dA - B D^-1 B^T) x_P (every row and column of both
      // lies in the patch).
      const auto &C = change;
      for (unsigned int r = 0; r < C.rows.size(); ++r)
      {
        double s = 0;
        for (unsigned int e = C.row_start[r]; e < C.row_start[r + 1]; ++e)
          s += C.values[e] * x_P[change_column_in_patch[e]];
        y_P[change_row_in_patch[r]] += factor * s;
      }
      const unsigned int m = n_rigid();
      if (m == 0)
        return;
      Vector<double> bt(m), dbt(m);
      for (unsigned int k = 0; k < m; ++k)
        bt(k) = rigid_column_dot(k, x_P);
      rigid_block_inverse.vmult(dbt, bt);
      for (unsigned int k = 0; k < m; ++k)
      {
        const auto &c = rigid_columns[k];
        for (unsigned int r = 0; r < c.rows.size(); ++r)
          y_P[rigid_rows_in_patch[k][r]]
            -= factor * dbt(k) * c.values[c.row_start[r]];
      }
    }

    double
    PatchSolver::rigid_column_dot(const unsigned int         k,
                                  const std::vector<double> &x_P) const
    {
      const auto &c = rigid_columns[k];
      double      s = 0;
      for (unsigned int r = 0; r < c.rows.size(); ++r)
        s += c.values[c.row_start[r]] * x_P[rigid_rows_in_patch[k][r]];
      return s;
    }

    void
    PatchSolver::set_dofs(std::vector<types::global_dof_index> patch_dofs,
                          const IndexSet                      &owned,
                          const MPI_Comm                       comm)
    {
      PatchSolver       &ps = *this;
      const unsigned int m  = n_rigid();
      ps.dofs               = std::move(patch_dofs);
      ps.patch_indices.reinit(ps.dofs, owned, comm);
      // The change and the coupling columns in patch positions.
      ps.change_row_in_patch.resize(ps.change.rows.size());
      for (unsigned int r = 0; r < ps.change.rows.size(); ++r)
        ps.change_row_in_patch[r] = position_in(ps.dofs, ps.change.rows[r]);
      // (Each distinct column looked up once, not once per entry.)
      std::vector<unsigned int> column_in_patch(ps.change.column_set.size());
      for (unsigned int c = 0; c < column_in_patch.size(); ++c)
        column_in_patch[c] = position_in(ps.dofs, ps.change.column_set[c]);
      ps.change_column_in_patch.resize(ps.change.column_position.size());
      for (unsigned int e = 0; e < ps.change.column_position.size(); ++e)
        ps.change_column_in_patch[e]
          = column_in_patch[ps.change.column_position[e]];
      ps.rigid_rows_in_patch.resize(m);
      for (unsigned int k = 0; k < m; ++k)
      {
        const auto &c = ps.rigid_columns[k];
        ps.rigid_rows_in_patch[k].resize(c.rows.size());
        for (unsigned int r = 0; r < c.rows.size(); ++r)
          ps.rigid_rows_in_patch[k][r] = position_in(ps.dofs, c.rows[r]);
      }
    }

    std::vector<types::global_dof_index>
    PatchSolver::change_dofs() const
    {
      const PatchSolver                   &ps   = *this;
      std::vector<types::global_dof_index> dofs = ps.change.rows;
      dofs.insert(dofs.end(),
                  ps.change.column_set.begin(),
                  ps.change.column_set.end());
      for (const auto &c : ps.rigid_columns)
        dofs.insert(dofs.end(), c.rows.begin(), c.rows.end());
      std::sort(dofs.begin(), dofs.end());
      dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
      return dofs;
    }

    void
    PatchSolver::build(
      const FullMatrix<double> &rigid_block,
      const bool                with_capacitance,
      const bool                automatic,
      const std::function<std::vector<types::global_dof_index>()> &patch_dofs,
      const IndexSet                                              &owned,
      const MPI_Comm                                               comm,
      TimerOutput                                                 &timer)
    {
      TimerOutput::Scope t(timer, "particle patch");
      PatchSolver       &ps = *this;
      const unsigned int m  = n_rigid();
      ps.rigid_block_inverse.reinit(m, m);
      if (m > 0)
        ps.rigid_block_inverse.invert(rigid_block);

      // The capacitance preconditioner works on the DoFs of the change
      // itself, the patch one on a patch around them.
      ps.capacitance_now = false;
      if (with_capacitance)
      {
        set_dofs(change_dofs(), owned, comm);
        if (!ps.dofs.empty() && capacitance::build(ps, automatic, timer))
        {
          ps.capacitance_now = true;
          ps.solver.clear();
          return;
        }
      }
      set_dofs(patch_dofs(), owned, comm);
      if (ps.dofs.empty())
      {
        ps.solver.clear();
        return; // no bodies: A = A0, no patch
      }
      patch_step::factorize(ps, rigid_block, owned, comm);
    }

    void
    PatchSolver::apply_reduced_operator(TrilinosVector       &y,
                                        const TrilinosVector &x) const
    {
      // y = (A0 + dA - B D^-1 B^T) x.
      const PatchSolver &ps = *this;
      auto              &w  = ps.work;
      ps.base->matrix.vmult(y, x);
      ps.patch_indices.gather(x, w.x_P);
      std::fill(w.y_P.begin(), w.y_P.end(), 0.);
      ps.apply_change(w.x_P, w.y_P, 1.);
      ps.patch_indices.add_to(y, w.y_P);
    }

    unsigned int
    PatchSolver::solve(TrilinosVector            &x,
                       TrilinosVector            &b,
                       const std::vector<double> &rigid_residual,
                       std::vector<double>       &rigid_update,
                       const unsigned int         max_iterations,
                       const double               tolerance,
                       const IndexSet            &owned,
                       const MPI_Comm             comm)
    {
      PatchSolver       &ps = *this;
      const unsigned int m  = rigid_residual.size();
      const unsigned int n  = ps.dofs.size();
      auto              &w  = ps.work;
      w.resize(n, owned, comm);

      struct Operator
      {
        std::function<void(TrilinosVector &, const TrilinosVector &)> apply;
        void
        vmult(TrilinosVector &y, const TrilinosVector &x) const
        {
          apply(y, x);
        }
      };
      Operator op, pre;
      op.apply = [&](TrilinosVector &y, const TrilinosVector &v)
      { apply_reduced_operator(y, v); };
      pre.apply = [&](TrilinosVector &z, const TrilinosVector &r)
      {
        if (ps.capacitance_now)
          capacitance::apply(ps, z, r);
        else
          patch_step::apply(ps, z, r);
      };

      // Right-hand side f - B D^-1 g (b is f on entry).
      Vector<double> g(m), Dg(m);
      for (unsigned int k = 0; k < m; ++k)
        g(k) = rigid_residual[k];
      ps.rigid_block_inverse.vmult(Dg, g);
      if (m > 0)
      {
        std::fill(w.y_P.begin(), w.y_P.end(), 0.);
        for (unsigned int k = 0; k < m; ++k)
        {
          const auto &c = ps.rigid_columns[k];
          for (unsigned int r = 0; r < c.rows.size(); ++r)
            w.y_P[ps.rigid_rows_in_patch[k][r]]
              -= Dg(k) * c.values[c.row_start[r]];
        }
        ps.patch_indices.add_to(b, w.y_P);
      }

      const double                 norm = b.l2_norm();
      SolverControl                control(max_iterations,
                            std::max(tolerance * norm, 1e-300),
                            false,
                            false);
      SolverFGMRES<TrilinosVector> fgmres(
        control,
        SolverFGMRES<TrilinosVector>::AdditionalData(local_update_restart));
      x                       = 0;
      unsigned int iterations = 0;
      try
      {
        if (norm > 0 && ps.capacitance_now)
        {
          // The capacitance preconditioner is exact for one block: one
          // application solves the system up to rounding. Its true residual
          // is checked, and FGMRES runs on what is left only if that is not
          // small enough. (deal.II 9.4's FGMRES tests convergence from its
          // second iteration on, so it would always apply the
          // preconditioner twice: two more solves with A0 per step.)
          pre.vmult(x, b);
          iterations = 1;
          TrilinosVector r(b);
          op.vmult(r, x);
          r.sadd(-1., 1., b);
          if (r.l2_norm() > control.tolerance())
          {
            TrilinosVector d(x);
            d = 0;
            fgmres.solve(op, d, r, pre);
            x += d;
            iterations += control.last_step();
          }
        }
        else if (norm > 0)
        {
          fgmres.solve(op, x, b, pre);
          iterations = control.last_step();
        }
      }
      catch (const SolverControl::NoConvergence &e)
      {
        std::ostringstream s;
        s << "FGMRES with the "
          << (ps.capacitance_now ? "capacitance" : "patch")
          << " preconditioner did not converge in " << e.last_step
          << " iterations (residual " << e.last_residual << " against "
          << control.tolerance() << ")";
        throw LocalUpdateFailure(s.str());
      }
      ps.iterations = iterations;

      // W = D^-1 (g - B^T x).
      Vector<double> c(m), dW(m);
      if (m > 0)
      {
        ps.patch_indices.gather(x, w.x_P);
        for (unsigned int k = 0; k < m; ++k)
          c(k) = g(k) - ps.rigid_column_dot(k, w.x_P);
        ps.rigid_block_inverse.vmult(dW, c);
      }
      rigid_update.assign(dW.begin(), dW.end());
      return iterations;
    }
  } // namespace fluid_internal

  template <int dim>
  unsigned int
  NavierStokesSolver<dim>::solve_with_local_update()
  {
    TrilinosVector b(space.locally_owned_dofs, comm),
      x(space.locally_owned_dofs, comm);
    space.to_monolithic(system_rhs, b);
    const unsigned int iterations = patch->solve(x,
                                                 b,
                                                 rigid.residual(),
                                                 rigid.update(),
                                                 prm.linear_max_iterations,
                                                 prm.linear_tolerance,
                                                 space.locally_owned_dofs,
                                                 comm);
    stats.linear_iterations += iterations;
    rigid.project_onto_allowed_motions(immersed->bodies(),
                                       rigid.update()); // contact constraints
    space.from_monolithic(x, newton_update);
    zero_constraints.distribute(newton_update);
    return iterations;
  }

  template void
  NavierStokesSolver<2>::assemble_base_operator();
  template unsigned int
  NavierStokesSolver<2>::solve_with_local_update();
  template void
  NavierStokesSolver<2>::assemble_with_local_update(bool);
  template std::vector<types::global_dof_index>
  NavierStokesSolver<2>::patch_dofs() const;
} // namespace permeate
