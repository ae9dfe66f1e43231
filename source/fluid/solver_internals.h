// Internals of the flow solver shared by its translation units: the headers
// of its terms and solvers (cell_terms.h, boundary_terms.h,
// nitsche_surface.h, ghost_penalty.h, inactive_dofs.h, block_schur_solver.h),
// small helpers (the operator's couplings, the rigid velocity as
// a function) and the local-update solver's state and solve (PatchSolver).
#pragma once

#include <permeate/core/mpi_gather.h>
#include <permeate/fluid/navier_stokes.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>

#include <tuple>
#include <utility>

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <memory>
#include <stdexcept>

#include <permeate/fluid/direct_factorization.h>

#include "block_schur_solver.h"
#include "boundary_terms.h"
#include "cell_scratch.h"
#include "cell_terms.h"
#include "ghost_penalty.h"
#include "immersed_terms.h"
#include "inactive_dofs.h"
#include "nitsche_surface.h"
#include "replicated_sparse.h"
#include "sparse_lu.h"



#include <deal.II/base/mpi.h>

#include <functional>
#include <list>
#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    /// The local update's FGMRES did not converge: the solve is redone
    /// with the whole operator factorised (FlowLinearSolver::solve()).
    class LocalUpdateFailure : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /// The entries (A0^-1)(i, j) for i, j in a set of DoFs (sorted global
    /// indices), column by column: G[c * dofs.size() + r].
    struct InverseCache
    {
      std::vector<unsigned int> dofs;
      std::vector<double>       G;
    };

    /// One connected block of the operator change C on the DoFs M_b (patch
    /// positions): the capacitance matrix I + G_b C_b, LU-factorised, with
    /// G_b = (A0^-1) on M_b.
    struct CapacitanceBlock
    {
      std::vector<unsigned int> positions; ///< into the patch
      /// K = I + G_b C_b, LU-factorised in place (LAPACK dgetrf, column
      /// major), and its pivots.
      std::vector<double> K;
      std::vector<int>    pivots;
      // dA_b in rows of local positions: (column, value).
      std::vector<std::vector<std::pair<unsigned int, double>>> rows;
      // The rigid unknowns of the block, their columns (local position,
      // value) and D^-1 restricted to them (row major).
      std::vector<unsigned int>                                 bodies;
      std::vector<std::vector<std::pair<unsigned int, double>>> rigid_columns;
      std::vector<double>                                       rigid_inverse;

      /// v <- K^-1 v.
      void
      solve(double *v) const;
      /// Factorise K.
      void
      factorize();
    };

    /// The couplings of the flow operator: every block but the
    /// pressure-pressure one (Taylor-Hood, no pressure stabilisation).
    template <int dim>
    dealii::Table<2, dealii::DoFTools::Coupling>
    flow_coupling()
    {
      dealii::Table<2, dealii::DoFTools::Coupling> coupling(dim + 1, dim + 1);
      for (unsigned int c = 0; c < dim + 1; ++c)
        for (unsigned int d = 0; d < dim + 1; ++d)
          coupling[c][d] = (c == dim && d == dim) ? dealii::DoFTools::none
                                                  : dealii::DoFTools::always;
      return coupling;
    }

    /// V + omega e_z x (x - X) as a (dim+1)-component function (2D).
    template <int dim>
    class RigidVelocity : public dealii::Function<dim>
    {
    public:
      explicit RigidVelocity(const RigidMotion<dim> &m)
          : dealii::Function<dim>(dim + 1)
          , m(m)
      {
      }
      double
      value(const dealii::Point<dim> &p, const unsigned int c) const override
      {
        if (c >= 2)
          return 0;
        const dealii::Tensor<1, dim> r = p - m.centre;
        return m.velocity[c] + (c == 0 ? -m.spin * r[1] : m.spin * r[0]);
      }

    private:
      const RigidMotion<dim> m;
    };
  } // namespace fluid_internal


  namespace fluid_internal
  {
    /// The local-update solver's state (fluid/local_update_solver.cc): the
    /// factorised particle-free operator A0, the change the bodies make to
    /// it, and the patch or capacitance preconditioner built on them.
    struct PatchSolver
    {
      // The particle-free operator A0 = a0/dt M + K (+ the linearised
      // convection) and its factorisations, for one time coefficient a0/dt:
      // A0, A0^T (capacitance only: its inverse entries are the rows of
      // A0^-1), and the inverse entries of A0 computed so far.
      struct BaseOperator
      {
        dealii::TrilinosWrappers::SparseMatrix    matrix;
        DirectFactorization                       solver;
        DirectFactorization                       transpose;
        std::vector<fluid_internal::InverseCache> caches;
        double                                    time_coeff = -1;
      };
      // The current A0 and the last few with other time coefficients: an
      // adaptive time step moves along a ladder of steps (and the variable-
      // step BDF2 coefficient a0 takes one more value at each change), so
      // a step it returns to finds its factorisation here instead of paying
      // a new one (about 10 solves' worth each).
      std::unique_ptr<BaseOperator>            base;
      std::list<std::unique_ptr<BaseOperator>> base_stash;
      static constexpr unsigned int            max_stashed_bases = 8;

      // C = A - A0 - B D^-1 B^T: the change on the modified cells and ghost
      // faces, the identity rows of the inactive DoFs, and the free bodies'
      // rigid unknowns eliminated (every process holds all of it).
      fluid_internal::ReplicatedSparseMatrix change;
      // The bodies' coupling columns B_k (sparse one-column matrices, merged
      // like the change), D^-1.
      std::vector<fluid_internal::ReplicatedSparseMatrix> rigid_columns;
      dealii::FullMatrix<double>                          rigid_block_inverse;

      // The patch: its DoFs (sorted, global numbering of the direct
      // solver), the patch matrix (A0 + C)_PP and its factorisation (every
      // process), and the rows of A0 on the patch, kept while the patch and
      // A0 are unchanged.
      std::vector<dealii::types::global_dof_index> dofs;
      fluid_internal::ReplicatedIndices            patch_indices;
      std::vector<unsigned int>                    change_row_in_patch;
      std::vector<unsigned int>                    change_column_in_patch;
      std::vector<std::vector<unsigned int>>       rigid_rows_in_patch;
      std::vector<dealii::types::global_dof_index> base_block_dofs;
      std::vector<unsigned int>     base_block_start, base_block_cols; // rows
      std::vector<double>           base_block_values;
      fluid_internal::BlockSparseLU solver;

      // The capacitance preconditioner (Particle preconditioner =
      // capacitance): A0^T factorised too (its inverse entries are the rows
      // of A0^-1), the blocks of the change and the inverse entries of A0 on
      // them, kept from step to step while the bodies stay in the same cells.
      bool capacitance_now = false; ///< this step's preconditioner
      std::vector<fluid_internal::CapacitanceBlock> blocks;

      unsigned int iterations = 0; ///< of the last solve

      /// Scratch vectors of the solve (on the patch, and distributed).
      struct Work
      {
        std::vector<double>                   x_P, y_P, z_P, w_P, bordered;
        dealii::TrilinosWrappers::MPI::Vector residual, delta;
        void
        resize(const unsigned int      n,
               const dealii::IndexSet &owned,
               MPI_Comm                comm)
        {
          x_P.assign(n, 0.);
          y_P.assign(n, 0.);
          z_P.assign(n, 0.);
          w_P.assign(n, 0.);
          if (residual.size() != owned.size())
          {
            residual.reinit(owned, comm);
            delta.reinit(owned, comm);
          }
        }
      };
      mutable Work work;

      /// The number of rigid unknowns (the bodies' coupling columns).
      unsigned int
      n_rigid() const
      {
        return rigid_columns.size();
      }

      /// The DoFs the operator change and the coupling columns reach
      /// (sorted).
      std::vector<dealii::types::global_dof_index>
      change_dofs() const;
      /// The patch's DoFs (sorted, the same on every process) and the
      /// change's and coupling columns' positions in it.
      void
      set_dofs(std::vector<dealii::types::global_dof_index> patch_dofs,
               const dealii::IndexSet                      &owned,
               MPI_Comm                                     comm);
      /// After the change and the columns are assembled and merged: D^-1
      /// from @p rigid_block, and the preconditioner: with @p with_capacitance
      /// the capacitance one on the change's own DoFs (with @p automatic
      /// only when the change is one small block), else the patch step on
      /// the DoFs @p patch_dofs gives (none: A = A0).
      void
      build(const dealii::FullMatrix<double> &rigid_block,
            bool                              with_capacitance,
            bool                              automatic,
            const std::function<std::vector<dealii::types::global_dof_index>()>
                                   &patch_dofs,
            const dealii::IndexSet &owned,
            MPI_Comm                comm,
            dealii::TimerOutput    &timer);
      /// y = A_r x = (A0 + dA - B D^-1 B^T) x.
      void
      apply_reduced_operator(
        dealii::TrilinosWrappers::MPI::Vector       &y,
        const dealii::TrilinosWrappers::MPI::Vector &x) const;
      /// FGMRES on the bordered system with the rigid unknowns eliminated
      /// by D^-1, preconditioned by the capacitance or the patch step: on
      /// entry @p b is the fluid residual f (the direct solver's
      /// numbering), @p rigid_residual g; on exit @p x and @p rigid_update
      /// the fluid and rigid updates. Throws LocalUpdateFailure when
      /// FGMRES does not reach @p tolerance (relative) in
      /// @p max_iterations. Returns the iterations.
      unsigned int
      solve(dealii::TrilinosWrappers::MPI::Vector &x,
            dealii::TrilinosWrappers::MPI::Vector &b,
            const std::vector<double>             &rigid_residual,
            std::vector<double>                   &rigid_update,
            unsigned int                           max_iterations,
            double                                 tolerance,
            const dealii::IndexSet                &owned,
            MPI_Comm                               comm);

      /// y_P += factor (dA - B D^-1 B^T) x_P on the patch.
      void
      apply_change(const std::vector<double> &x_P,
                   std::vector<double>       &y_P,
                   double                     factor) const;

      /// B_k^T x_P.
      double
      rigid_column_dot(unsigned int k, const std::vector<double> &x_P) const;
    };

    // The two preconditioners of the local update (`Fluid solver/Particle
    // preconditioner'), each in its own file.
    namespace capacitance
    {
      /// Builds the capacitance (Woodbury) preconditioner for the change in
      /// @p ps (source/fluid/capacitance_preconditioner.cc); with
      /// @p automatic (`auto') returns false, building nothing, when the
      /// change is not one block small enough (the patch step is then
      /// used).
      bool
      build(PatchSolver &ps, bool automatic, dealii::TimerOutput &timer);

      /// z = P^-1 r.
      void
      apply(const PatchSolver                           &ps,
            dealii::TrilinosWrappers::MPI::Vector       &z,
            const dealii::TrilinosWrappers::MPI::Vector &r);
    } // namespace capacitance

    namespace patch_step
    {
      /// Factorises the bordered patch system [A0_PP + dA_PP, B_P; B_P^T,
      /// D] (source/fluid/patch_preconditioner.cc); @p rigid_block is D,
      /// @p owned the DoFs this process holds rows of A0 for.
      void
      factorize(PatchSolver                      &ps,
                const dealii::FullMatrix<double> &rigid_block,
                const dealii::IndexSet           &owned,
                MPI_Comm                          comm);

      /// z = P^-1 r (the symmetric two-level step).
      void
      apply(const PatchSolver                           &ps,
            dealii::TrilinosWrappers::MPI::Vector       &z,
            const dealii::TrilinosWrappers::MPI::Vector &r);
    } // namespace patch_step
  }   // namespace fluid_internal
} // namespace permeate
