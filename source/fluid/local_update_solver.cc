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
// (FlowLinearSolver::solve()); the run summary counts the fallbacks.
#include <permeate/fluid/navier_stokes.h>

#include "flow_assembler.h"
#include "local_update_solver.h"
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


  namespace fluid_internal
  {
    template <int dim>
    void
    LocalUpdateSolver<dim>::assemble_base_operator()
    {
      if (!patch)
        patch = std::make_unique<PatchSolver>();
      PatchSolver &ps    = *patch;
      const double a0    = flow.steady ? 0. : flow.bdf_a[0] / flow.dt;
      const auto   match = [a0](const typename PatchSolver::BaseOperator &b)
      { return std::abs(b.time_coeff - a0) <= 1e-14 * std::abs(a0); };
      if (flow.jacobian_stale
          || (ps.base
              && ps.base->matrix.m() != flow.monolithic_pattern->n_rows()))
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
      TimerOutput::Scope t(flow.timer, "particle-free operator");
      if (!ps.base)
        ps.base = std::make_unique<typename PatchSolver::BaseOperator>();
      typename PatchSolver::BaseOperator &base = *ps.base;
      if (base.matrix.m() != flow.monolithic_pattern->n_rows()
          || base.matrix.m() == 0)
        base.matrix.reinit(*flow.monolithic_pattern);
      base.matrix = 0;
      CellScratch<dim>   scratch(*flow.space.mapping, *flow.space.fe);
      const unsigned int nd = flow.space.fe->n_dofs_per_cell();
      FullMatrix<double> local_matrix(nd, nd);
      Vector<double>     local_rhs(nd);
      std::vector<types::global_dof_index> indices(nd);
      for (const auto &cell : flow.space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          flow.assembler->local_assemble(
            cell, scratch, &local_matrix, nullptr, nullptr, local_rhs, true);
          cell->get_dof_indices(indices);
          flow.zero_constraints.distribute_local_to_global(local_matrix,
                                                           indices,
                                                           base.matrix);
        }
      base.matrix.compress(VectorOperation::add);
      // Every A0 of this patch solver has the mesh's pattern: a new one (a
      // new time coefficient) and A0^T take the ordering of the last.
      if (!ps.base_stash.empty())
        base.solver.use_ordering_of(ps.base_stash.front()->solver);
      base.solver.initialize(base.matrix,
                             flow.prm.direct_solver_package,
                             flow.prm.serial_direct_solver);
      base.caches.clear(); // inverse entries of the old A0
      if (use_capacitance())
      {
        base.transpose.use_ordering_of(base.solver);
        base.transpose.initialize_transpose(base.matrix,
                                            flow.prm.serial_direct_solver);
      }
      ++flow.stats.preconditioner_builds;
      base.time_coeff = a0;
      ps.base_block_dofs.clear(); // the patch's rows of A0 are out of date
      flow.jacobian_stale = false;
    }

    template <int dim>
    void
    LocalUpdateSolver<dim>::assemble(const bool with_matrix)
    {
      TimerOutput::Scope t(flow.timer,
                           with_matrix ? "assembly (rhs + local operator)"
                                       : "assembly (rhs)");
      if (with_matrix)
        assemble_base_operator();
      PatchSolver &ps = *patch;

      flow.system_rhs = 0;
      flow.assembler->start_rigid_assembly(with_matrix);
      if (with_matrix)
        ps.change.reinit(flow.space.dof_handler.n_dofs(),
                         &flow.zero_constraints);

      CellScratch<dim>   scratch(*flow.space.mapping, *flow.space.fe);
      const unsigned int nd = flow.space.fe->n_dofs_per_cell();
      FullMatrix<double> local_matrix(nd, nd), base_local(nd, nd);
      Vector<double>     local_rhs(nd), base_rhs(nd);
      std::vector<types::global_dof_index> indices(nd);
      for (const auto &cell : flow.space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          const CellLocation location = flow.immersed->geometry.location(cell);
          const bool         modified = location != CellLocation::fluid;
          cell->get_dof_indices(indices);
          if (location == CellLocation::fluid || location == CellLocation::cut)
          {
            flow.assembler->assemble_cell_and_surface(cell,
                                                      location,
                                                      scratch,
                                                      with_matrix && modified
                                                        ? &local_matrix
                                                        : nullptr,
                                                      nullptr,
                                                      nullptr,
                                                      local_rhs,
                                                      indices);
            flow.zero_constraints.distribute_local_to_global(local_rhs,
                                                             indices,
                                                             flow.system_rhs);
          }
          else
            local_matrix = 0;
          if (with_matrix && modified)
          {
            // dA_K = A_K - A0_K, entered as two condensed contributions.
            flow.assembler->local_assemble(
              cell, scratch, &base_local, nullptr, nullptr, base_rhs, true);
            base_local *= -1.;
            flow.zero_constraints.distribute_local_to_global(local_matrix,
                                                             indices,
                                                             ps.change);
            flow.zero_constraints.distribute_local_to_global(base_local,
                                                             indices,
                                                             ps.change);
          }
        }
      {
        TimerOutput::Scope t2(flow.timer, "ghost penalty");
        flow.assembler->assemble_ghost_penalty(nullptr,
                                               with_matrix ? &ps.change
                                                           : nullptr);
      }
      // Inactive DoFs: A has the identity row e_i; the cells above removed
      // A0's row (all cells around an inactive DoF are inactive).
      if (with_matrix)
        flow.immersed->add_identity_rows(ps.change);
      flow.system_rhs.compress(VectorOperation::add);
      flow.assembler->finish_rigid_rows(with_matrix);
      if (with_matrix)
      {
        TimerOutput::Scope t3(flow.timer, "change merge");
        ps.change.compress(flow.comm);
        for (auto &c : ps.rigid_columns)
          c.compress(flow.comm);
        ++flow.stats.matrix_assemblies;
        ps.build(
          flow.rigid.block(),
          use_capacitance(),
          flow.prm.particle_preconditioner == "auto",
          [this] { return patch_dofs(); },
          flow.space.locally_owned_dofs,
          flow.comm,
          flow.timer);
      }
    }

    template <int dim>
    std::vector<types::global_dof_index>
    LocalUpdateSolver<dim>::patch_dofs() const
    {
      // The cells within (layers + 1/2) cell diameters of a body surface, at
      // least within layers/2 radii (the width the patch has at d/h = 4, kept
      // relative to the particle on finer meshes: at d/h = 16 two layers
      // are a quarter radius, and FGMRES took 497 iterations in the 46
      // solves of the 40-step passage benchmark, 259 with six layers; 2026-
      // 12-24), and every cell the bodies modify; all processes' DoFs of them.
      const auto   disks  = flow.immersed->geometry.disk_centres();
      const auto  &bodies = flow.immersed->geometry.bodies();
      const double layers = flow.prm.particle_patch_layers;
      std::vector<types::global_dof_index> local_dofs,
        indices(flow.space.fe->n_dofs_per_cell());
      for (const auto &cell : flow.space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          bool near
            = flow.immersed->geometry.location(cell) != CellLocation::fluid;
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
      auto       dofs    = all_gather_concatenated(local_dofs, flow.comm);
      const auto changed = patch->change_dofs();
      dofs.insert(dofs.end(), changed.begin(), changed.end());
      std::sort(dofs.begin(), dofs.end());
      dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
      return dofs;
    }

    template <int dim>
    unsigned int
    LocalUpdateSolver<dim>::solve()
    {
      TrilinosVector b(flow.space.locally_owned_dofs, flow.comm),
        x(flow.space.locally_owned_dofs, flow.comm);
      flow.space.to_monolithic(flow.system_rhs, b);
      const unsigned int iterations
        = patch->solve(x,
                       b,
                       flow.rigid.residual(),
                       flow.rigid.update(),
                       flow.prm.linear_max_iterations,
                       flow.prm.linear_tolerance,
                       flow.space.locally_owned_dofs,
                       flow.comm);
      flow.stats.linear_iterations += iterations;
      flow.rigid.project_onto_allowed_motions(
        flow.immersed->geometry.bodies(),
        flow.rigid.update()); // contact constraints
      flow.space.from_monolithic(x, flow.newton_update);
      flow.zero_constraints.distribute(flow.newton_update);
      return iterations;
    }

    template <int dim>
    bool
    LocalUpdateSolver<dim>::use_capacitance() const
    {
      const FluidParameters &prm = flow.prm;
      return prm.direct_solver_package == "Amesos_Mumps"
             && (prm.particle_preconditioner == "capacitance"
                 || (prm.particle_preconditioner == "auto"
                     && (prm.serial_direct_solver
                         || Utilities::MPI::n_mpi_processes(flow.comm) == 1)));
    }

    template class LocalUpdateSolver<2>;
    template class LocalUpdateSolver<3>;
  } // namespace fluid_internal
} // namespace permeate
