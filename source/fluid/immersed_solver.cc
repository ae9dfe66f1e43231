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
//   (A - B D^-1 B^T) x = f - B D^-1 g,     W = D^-1 (g - B^T x),
//
// preconditioned by the two-level (multiplicative Schwarz) step
//
//   z = A0^-1 r,   z_P += (A - B D^-1 B^T)_PP^-1 (r - (A - B D^-1 B^T) z)_P,
//
// where P is the patch of DoFs of the cells within a few cell sizes of the
// bodies' surfaces (Fluid solver/Particle patch layers). After the first
// half the residual lives only on the modified rows, all inside P; the
// exact patch solve removes it there, leaving a residual on the patch's
// rim, where the bodies' disturbance has decayed. A few iterations per solve
// (doc/coupling.md, solver cost) replace a new factorisation of the whole
// operator per step. The patch system is small (a few thousand DoFs per
// body) and is gathered and factorised (UMFPACK) on every rank, so that the
// result is the same on any number of ranks.
#include <permeate/fluid/navier_stokes.h>

#include "solver_internals.h"

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <Amesos.h>
#include <Amesos_Mumps.h>
#include <Epetra_CrsMatrix.h>
#include <Epetra_LinearProblem.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace permeate
{
  using namespace dealii;
  using TrilinosVector = TrilinosWrappers::MPI::Vector;

  namespace
  {
    /// Entries (row, column, value) of the locally owned rows of @p m that
    /// lie in the sorted index list @p set, with columns in it too.
    void
    append_rows(const TrilinosWrappers::SparseMatrix       &m,
                const std::vector<types::global_dof_index> &set,
                const IndexSet                             &owned,
                std::vector<types::global_dof_index>       &rows,
                std::vector<types::global_dof_index>       &cols,
                std::vector<double>                        &values)
    {
      // Epetra's row view (deal.II's row iterators allocate per row).
      const Epetra_CrsMatrix &A = m.trilinos_matrix();
      for (const auto i : set)
      {
        if (!owned.is_element(i))
          continue;
        const int local_row = A.LRID(static_cast<int>(i));
        int       n_entries = 0;
        double   *v         = nullptr;
        int      *c         = nullptr;
        A.ExtractMyRowView(local_row, n_entries, v, c);
        for (int e = 0; e < n_entries; ++e)
        {
          const types::global_dof_index col = A.GCID(c[e]);
          if (v[e] != 0. && std::binary_search(set.begin(), set.end(), col))
          {
            rows.push_back(i);
            cols.push_back(col);
            values.push_back(v[e]);
          }
        }
      }
    }

    template <typename T>
    std::vector<T>
    gather(const std::vector<T> &local, const MPI_Comm comm)
    {
      const auto     all = dealii::Utilities::MPI::all_gather(comm, local);
      std::vector<T> r;
      for (const auto &v : all)
        r.insert(r.end(), v.begin(), v.end());
      return r;
    }
  } // namespace

  DirectFactorization::DirectFactorization()  = default;
  DirectFactorization::~DirectFactorization() = default;

  void
  DirectFactorization::initialize(const TrilinosWrappers::SparseMatrix &A,
                                  const std::string                    &package)
  {
    solver.reset(); // refers to the problem
    problem = std::make_unique<Epetra_LinearProblem>();
    problem->SetOperator(const_cast<Epetra_CrsMatrix *>(&A.trilinos_matrix()));
    if (package == "Amesos_Mumps")
    {
      auto mumps = std::make_unique<Amesos_Mumps>(*problem);
      // METIS nested dissection (ICNTL(7) = 5): measured on the 85k-DOF
      // single-particle mesh, 10% faster factorisations and 25% faster
      // back-substitutions than MUMPS's default (AMD).
      mumps->SetICNTL(7, 5);
      solver = std::move(mumps);
    }
    else
    {
      // The other Amesos packages of Fluid solver/Direct solver package.
      Amesos factory;
      solver.reset(factory.Create(package.c_str(), *problem));
      AssertThrow(solver,
                  ExcMessage("the Amesos package " + package
                             + " of `Fluid solver/Direct solver package' is "
                               "not available in this Trilinos"));
    }
    AssertThrow(solver->SymbolicFactorization() == 0,
                ExcMessage(package + ": symbolic factorisation failed"));
    AssertThrow(solver->NumericFactorization() == 0,
                ExcMessage(package + ": numeric factorisation failed"));
  }

  void
  DirectFactorization::solve(TrilinosWrappers::MPI::Vector       &x,
                             const TrilinosWrappers::MPI::Vector &b)
  {
    problem->SetLHS(&x.trilinos_vector());
    problem->SetRHS(const_cast<Epetra_MultiVector *>(
      static_cast<const Epetra_MultiVector *>(&b.trilinos_vector())));
    AssertThrow(solver->Solve() == 0,
                ExcMessage("direct solver: the solve failed"));
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_base_operator()
  {
    if (!patch)
      patch = std::make_unique<PatchSolver>();
    PatchSolver &ps = *patch;
    const double a0 = steady ? 0. : bdf_a[0] / dt;
    if (ps.base_valid && !jacobian_stale
        && std::abs(ps.base_time_coeff - a0) <= 1e-14 * std::abs(a0))
      return;
    TimerOutput::Scope t(timer, "particle-free operator");
    if (ps.base_matrix.m() != monolithic_matrix.m() || ps.base_matrix.m() == 0)
      ps.base_matrix.reinit(*monolithic_pattern);
    ps.base_matrix = 0;
    ScratchData                          scratch(*mapping, *fe);
    const unsigned int                   nd = fe->n_dofs_per_cell();
    FullMatrix<double>                   local_matrix(nd, nd);
    Vector<double>                       local_rhs(nd);
    std::vector<types::global_dof_index> indices(nd);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        local_assemble(
          cell, scratch, &local_matrix, nullptr, nullptr, local_rhs, true);
        cell->get_dof_indices(indices);
        zero_constraints.distribute_local_to_global(local_matrix,
                                                    indices,
                                                    ps.base_matrix);
      }
    ps.base_matrix.compress(VectorOperation::add);
    ps.base_solver.initialize(ps.base_matrix, prm.direct_solver_package);
    ++stats.preconditioner_builds;
    ps.base_valid      = true;
    ps.base_time_coeff = a0;
    jacobian_stale     = false;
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
    {
      // The pattern of dA: the modified cells' couplings, the ghost faces,
      // the diagonals of the inactive DoFs.
      ps.delta_pattern = std::make_unique<TrilinosWrappers::SparsityPattern>(
        locally_owned_dofs, locally_owned_dofs, locally_relevant_dofs, comm);
      std::vector<types::global_dof_index> idx(fe->n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned()
            && immersed->location(cell) != CellLocation::fluid)
        {
          cell->get_dof_indices(idx);
          zero_constraints.add_entries_local_to_global(idx,
                                                       *ps.delta_pattern,
                                                       false);
        }
      std::vector<types::global_dof_index> a(fe->n_dofs_per_cell()),
        b(fe->n_dofs_per_cell());
      for (const auto &g : ghost_faces)
      {
        g.cell->get_dof_indices(a);
        g.neighbor->get_dof_indices(b);
        a.insert(a.end(), b.begin(), b.end());
        zero_constraints.add_entries_local_to_global(a,
                                                     *ps.delta_pattern,
                                                     false);
        a.resize(fe->n_dofs_per_cell());
      }
      for (const auto i : locally_owned_dofs)
        if (zero_constraints.is_constrained(i))
          ps.delta_pattern->add(i, i);
      for (const auto i : inactive_dofs)
        ps.delta_pattern->add(i, i);
      ps.delta_pattern->compress();
      ps.delta_matrix.reinit(*ps.delta_pattern);
    }

    ScratchData        scratch(*mapping, *fe);
    const unsigned int nd = fe->n_dofs_per_cell();
    FullMatrix<double> local_matrix(nd, nd), base_local(nd, nd);
    Vector<double>     local_rhs(nd), base_rhs(nd);
    std::vector<types::global_dof_index> indices(nd);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const CellLocation location = immersed->location(cell);
        const bool         modified = location != CellLocation::fluid;
        cell->get_dof_indices(indices);
        if (location == CellLocation::fluid || location == CellLocation::cut)
        {
          local_assemble(cell,
                         scratch,
                         with_matrix && modified ? &local_matrix : nullptr,
                         nullptr,
                         nullptr,
                         local_rhs);
          if (location == CellLocation::cut)
            assemble_immersed_surface(cell,
                                      immersed->cut_cell(cell),
                                      indices,
                                      with_matrix ? &local_matrix : nullptr,
                                      local_rhs);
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
                                                      ps.delta_matrix);
          zero_constraints.distribute_local_to_global(base_local,
                                                      indices,
                                                      ps.delta_matrix);
        }
      }
    assemble_ghost_penalty(with_matrix ? &ps.delta_matrix : nullptr);
    if (with_matrix)
      for (const auto i : inactive_dofs)
        ps.delta_matrix.add(i, i, 1.);
    system_rhs.compress(VectorOperation::add);
    finish_rigid_rows(with_matrix);
    if (with_matrix)
    {
      ps.delta_matrix.compress(VectorOperation::add);
      // Constrained rows: A0 keeps its (arbitrary, positive) diagonal;
      // the condensed contributions above added |.| averages of their own.
      for (const auto i : locally_owned_dofs)
        if (zero_constraints.is_constrained(i))
          ps.delta_matrix.set(i, i, 0.);
      ps.delta_matrix.compress(VectorOperation::insert);
      // Inactive DoFs: A has the identity row e_i, A0 the fluid one.
      ++stats.matrix_assemblies;
      build_patch();
    }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::build_patch()
  {
    TimerOutput::Scope t(timer, "particle patch");
    PatchSolver       &ps = *patch;
    const unsigned int m  = rigid_solution.size();
    ps.rigid_block_inverse.reinit(m, m);
    if (m > 0)
      ps.rigid_block_inverse.invert(rigid_block);

    // The patch cells: within (layers) cell diameters of a body surface.
    const auto                           disks  = immersed->disk_centres();
    const auto                          &bodies = immersed->bodies();
    const double                         layers = prm.particle_patch_layers;
    std::vector<types::global_dof_index> local_dofs,
      indices(fe->n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        bool near = immersed->location(cell) != CellLocation::fluid;
        for (unsigned int k = 0; k < disks.size() && !near; ++k)
          near = cell->center().distance(disks[k].second)
                 < bodies[disks[k].first].radius
                     + (layers + 0.5) * cell->diameter();
        if (!near)
          continue;
        cell->get_dof_indices(indices);
        local_dofs.insert(local_dofs.end(), indices.begin(), indices.end());
      }
    // (The DoF numbering is the direct solver's: velocity block first.)
    ps.dofs = gather(local_dofs, comm);
    std::sort(ps.dofs.begin(), ps.dofs.end());
    ps.dofs.erase(std::unique(ps.dofs.begin(), ps.dofs.end()), ps.dofs.end());
    const unsigned int n = ps.dofs.size();
    ps.matrix.clear();
    if (n == 0)
      return; // no bodies: A = A0, no patch
    const auto local_index = [&](const types::global_dof_index i)
    {
      return static_cast<unsigned int>(
        std::lower_bound(ps.dofs.begin(), ps.dofs.end(), i) - ps.dofs.begin());
    };

    // (A0 + dA)_PP from the owned rows of every rank, and B_P.
    std::vector<types::global_dof_index> rows, cols;
    std::vector<double>                  values;
    append_rows(
      ps.base_matrix, ps.dofs, locally_owned_dofs, rows, cols, values);
    append_rows(
      ps.delta_matrix, ps.dofs, locally_owned_dofs, rows, cols, values);
    rows   = gather(rows, comm);
    cols   = gather(cols, comm);
    values = gather(values, comm);
    std::vector<std::vector<double>> columns(m, std::vector<double>(n, 0.));
    {
      std::vector<double> local(m * n, 0.);
      for (unsigned int k = 0; k < m; ++k)
        for (unsigned int j = 0; j < n; ++j)
          if (locally_owned_dofs.is_element(ps.dofs[j]))
            local[k * n + j] = rigid_columns[k][ps.dofs[j]];
      dealii::Utilities::MPI::sum(local, comm, local);
      for (unsigned int k = 0; k < m; ++k)
        for (unsigned int j = 0; j < n; ++j)
          columns[k][j] = local[k * n + j];
    }

    // The patch system is bordered by the rigid unknowns, [A_PP B_P; B_P^T
    // D] (sparse: B_k lives on the surface DoFs); eliminating them gives
    // exactly the reduced operator (A - B D^-1 B^T)_PP of the FGMRES.
    DynamicSparsityPattern dsp(n + m, n + m);
    for (unsigned int e = 0; e < rows.size(); ++e)
      dsp.add(local_index(rows[e]), local_index(cols[e]));
    for (unsigned int k = 0; k < m; ++k)
    {
      for (unsigned int j = 0; j < n; ++j)
        if (columns[k][j] != 0.)
        {
          dsp.add(j, n + k);
          dsp.add(n + k, j);
        }
      for (unsigned int l = 0; l < m; ++l)
        dsp.add(n + k, n + l);
    }
    for (unsigned int i = 0; i < n; ++i)
      dsp.add(i, i);
    ps.pattern.copy_from(dsp);
    ps.matrix.reinit(ps.pattern);
    for (unsigned int e = 0; e < rows.size(); ++e)
      ps.matrix.add(local_index(rows[e]), local_index(cols[e]), values[e]);
    for (unsigned int k = 0; k < m; ++k)
    {
      for (unsigned int j = 0; j < n; ++j)
        if (columns[k][j] != 0.)
        {
          ps.matrix.add(j, n + k, columns[k][j]);
          ps.matrix.add(n + k, j, columns[k][j]);
        }
      for (unsigned int l = 0; l < m; ++l)
        ps.matrix.add(n + k, n + l, rigid_block(k, l));
    }
    ps.solver.initialize(ps.matrix);
  }

  template <int dim>
  unsigned int
  NavierStokesSolver<dim>::solve_with_local_update()
  {
    PatchSolver       &ps = *patch;
    const unsigned int m  = rigid_solution.size();
    const unsigned int n  = ps.dofs.size();

    // The reduced operator x -> (A0 + dA) x - B D^-1 B^T x.
    const auto rigid_part = [&](const TrilinosVector &x)
    {
      Vector<double> c(m), d(m);
      for (unsigned int k = 0; k < m; ++k)
        c(k) = rigid_columns[k] * x;
      ps.rigid_block_inverse.vmult(d, c);
      return d;
    };
    struct Operator
    {
      std::function<void(TrilinosVector &, const TrilinosVector &)> apply;
      void
      vmult(TrilinosVector &y, const TrilinosVector &x) const
      {
        apply(y, x);
      }
    };
    Operator op;
    op.apply = [&](TrilinosVector &y, const TrilinosVector &x)
    {
      ps.base_matrix.vmult(y, x);
      ps.delta_matrix.vmult_add(y, x);
      const Vector<double> d = rigid_part(x);
      for (unsigned int k = 0; k < m; ++k)
        y.add(-d(k), rigid_columns[k]);
    };

    // Preconditioner: z = A0^-1 r, then the exact patch correction of the
    // residual r - A_r z = -dA z + B D^-1 B^T z (A0 z = r).
    TrilinosVector work(locally_owned_dofs, comm);
    Operator       pre;
    pre.apply = [&](TrilinosVector &z, const TrilinosVector &r)
    {
      ps.base_solver.solve(z, r);
      ps.delta_matrix.vmult(work, z);
      work *= -1.;
      const Vector<double> d = rigid_part(z);
      for (unsigned int k = 0; k < m; ++k)
        work.add(d(k), rigid_columns[k]);
      if (n == 0)
        return;
      std::vector<double> s(n, 0.);
      for (unsigned int j = 0; j < n; ++j)
        if (locally_owned_dofs.is_element(ps.dofs[j]))
          s[j] = work[ps.dofs[j]];
      dealii::Utilities::MPI::sum(s, comm, s);
      Vector<double> s_local(n + m); // [s; 0] for the bordered patch
      std::copy(s.begin(), s.end(), s_local.begin());
      ps.solver.solve(s_local);
      for (unsigned int j = 0; j < n; ++j)
        if (locally_owned_dofs.is_element(ps.dofs[j]))
          z[ps.dofs[j]] += s_local(j);
      z.compress(VectorOperation::insert);
    };

    // Right-hand side f - B D^-1 g, in the direct solver's numbering.
    TrilinosVector b(locally_owned_dofs, comm), x(locally_owned_dofs, comm);
    to_monolithic(system_rhs, b);
    Vector<double> g(m), Dg(m);
    for (unsigned int k = 0; k < m; ++k)
      g(k) = rigid_residual[k];
    ps.rigid_block_inverse.vmult(Dg, g);
    for (unsigned int k = 0; k < m; ++k)
      b.add(-Dg(k), rigid_columns[k]);

    const double                 norm = b.l2_norm();
    SolverControl                control(prm.linear_max_iterations,
                          std::max(prm.linear_tolerance * norm, 1e-300),
                          false,
                          false);
    SolverFGMRES<TrilinosVector> fgmres(
      control, SolverFGMRES<TrilinosVector>::AdditionalData(50));
    x = 0;
    try
    {
      if (norm > 0)
        fgmres.solve(op, x, b, pre);
    }
    catch (const SolverControl::NoConvergence &e)
    {
      std::ostringstream s;
      s << "the particle solver (FGMRES with the patch preconditioner) did "
           "not converge in "
        << e.last_step << " iterations (residual " << e.last_residual
        << "); use `Fluid solver/Particle operator = refactorise' or raise "
           "`Fluid solver/Particle patch layers'";
      throw std::runtime_error(s.str());
    }
    ps.iterations = control.last_step();
    stats.linear_iterations += control.last_step();

    // W = D^-1 (g - B^T x).
    Vector<double> c(m), dW(m);
    for (unsigned int k = 0; k < m; ++k)
      c(k) = g(k) - rigid_columns[k] * x;
    ps.rigid_block_inverse.vmult(dW, c);
    rigid_update.assign(dW.begin(), dW.end());
    project_onto_allowed_motions(rigid_update); // contact constraints

    from_monolithic(x, newton_update);
    zero_constraints.distribute(newton_update);
    return control.last_step();
  }

  template void
  NavierStokesSolver<2>::assemble_base_operator();
  template void
  NavierStokesSolver<2>::assemble_with_local_update(bool);
  template void
  NavierStokesSolver<2>::build_patch();
  template unsigned int
  NavierStokesSolver<2>::solve_with_local_update();
} // namespace permeate
