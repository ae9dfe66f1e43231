// The local-update solver of the flow with immersed bodies (`Fluid solver/
// Particle operator = local update'; the method is described at the top of
// source/fluid/local_update_solver.cc): the particle-free operator A0
// factorised once, the bodies' change dA = A - A0 assembled on the cells they
// modify, and FGMRES preconditioned around A0 (PatchSolver).
//
// One job of the flow solver, in its own class: built only for a scene with
// immersed bodies and the local update (NavierStokesSolver::
// set_immersed_boundary()). Like ASPECT's plugins with SimulatorAccess, it
// reads the flow solver's space, constraints, time levels and residual
// through the solver itself (a friend), and owns what only it needs: the
// factorised A0, the change, the patch and their preconditioner.
#pragma once

#include <permeate/fluid/navier_stokes.h>

#include "solver_internals.h"

#include <memory>
#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    class LocalUpdateSolver
    {
    public:
      explicit LocalUpdateSolver(NavierStokesSolver<dim> &flow)
          : flow(flow)
      {
      }

      /// The assembly pass: the residual and rigid rows everywhere and,
      /// with @p with_matrix, A0 when it is out of date, the change
      /// dA = A - A0 on the cells the bodies modify and the preconditioner
      /// (PatchSolver::build()).
      void
      assemble(bool with_matrix);

      /// The solve (PatchSolver::solve()) of the current residual into the
      /// flow's Newton update and the rigid update. Throws
      /// LocalUpdateFailure when FGMRES does not converge.
      unsigned int
      solve();

      /// The state of the solver (created on first use).
      PatchSolver &
      state()
      {
        if (!patch)
          patch = std::make_unique<PatchSolver>();
        return *patch;
      }

      /// A new mesh: A0, the change and the patch start afresh.
      void
      clear()
      {
        patch.reset();
      }

    private:
      /// A0 on the whole mesh (same form and time coefficient), assembled
      /// and factorised when it is out of date.
      void
      assemble_base_operator();
      /// The patch's DoFs (sorted, the same on every process): the cells
      /// near the bodies' surfaces and every DoF the operator change
      /// reaches.
      std::vector<dealii::types::global_dof_index>
      patch_dofs() const;
      /// Whether the capacitance preconditioner is used (`Particle
      /// preconditioner = capacitance', MUMPS; with auto only where MUMPS
      /// runs on one process: one rank, or the default `Direct solver
      /// processes = first'. Its inverse entries of a factorisation
      /// distributed over two ranks (`all') cost about ten times as much,
      /// 75 against 8 ms a call on the single passage, and made the
      /// capacitance path slower than the patch there (2026-12-24: the
      /// fig12 run at phi = 0.15, 183 s against 168 s; the single passage,
      /// 70.3 against 60.5 ms a coupled step).
      bool
      use_capacitance() const;

      NavierStokesSolver<dim>     &flow;
      std::unique_ptr<PatchSolver> patch;
    };
  } // namespace fluid_internal
} // namespace permeate
