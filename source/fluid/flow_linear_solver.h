// The linear solvers of the flow's Newton step J du = -R: one interface for
// the three the scene may choose (`Fluid solver/Linear solver',
// `Particle operator'):
//   direct        MUMPS (or another Amesos package) on the monolithic
//                 operator, the free bodies' rigid unknowns eliminated by
//                 their Schur complement (RigidUnknowns::eliminate());
//   iterative     FGMRES with a block-triangular Schur complement
//                 preconditioner (BlockSchurSolver; particle-free scenes);
//   local update  the particle-free operator factorised once and the
//                 bodies' change handled by FGMRES around it
//                 (LocalUpdateSolver; built only with immersed bodies),
//                 falling back to the direct solve when it fails.
// Like the assembler it reads the operator, the residual and the space
// through the flow solver (a friend) and writes its update.
#pragma once

#include <permeate/fluid/direct_factorization.h>
#include <permeate/fluid/navier_stokes.h>

#include "block_schur_solver.h"

#include <memory>

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    class LocalUpdateSolver;

    template <int dim>
    class FlowLinearSolver
    {
    public:
      explicit FlowLinearSolver(NavierStokesSolver<dim> &flow);
      ~FlowLinearSolver();

      /// Solve J du = -R into the flow's Newton update (and the rigid
      /// update). Returns the iterations (0: direct).
      unsigned int
      solve(bool rebuild_preconditioner);

      /// The monolithic operator's sparsity: the cell couplings plus those
      /// of the ghost faces and the inactive DoFs' identity rows.
      void
      make_monolithic_pattern();

      /// After the immersed geometry changed: the immersed terms marked
      /// again, the sparsity pattern (when they changed); marks the
      /// operator for rebuilding.
      void
      update_immersed_operator();

      /// Whether this solve uses the local update (immersed bodies,
      /// `Particle operator = local update', and not falling back).
      bool
      local_update_active() const;

      /// A new mesh, or new matrices: the factorisations and
      /// preconditioners, which refer to the old ones, released.
      void
      clear();

      /// The local-update solver; with immersed bodies and `Particle
      /// operator = local update' only (NavierStokesSolver::
      /// set_immersed_boundary()).
      std::unique_ptr<LocalUpdateSolver<dim>> local_update;

    private:
      /// The direct solve of J du = -R (factorised when @p rebuild or
      /// stale; the rigid unknowns eliminated).
      void
      solve_direct(bool rebuild);

      NavierStokesSolver<dim>             &flow;
      std::unique_ptr<DirectFactorization> direct_solver;
      /// `Linear solver = iterative', built on first use.
      std::unique_ptr<BlockSchurSolver> iterative_solver;
      /// The local update failed on this solve: it is redone with the
      /// whole operator factorised.
      bool force_refactorise = false;
    };
  } // namespace fluid_internal
} // namespace permeate
