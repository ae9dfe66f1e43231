// The discrete equations of the flow: the residual -R and the Jacobian of
// the Navier-Stokes terms, cell by cell and over the mesh (the weak form is
// at the top of include/permeate/fluid/navier_stokes.h).
//
// One job of the flow solver, in its own class: the terms are objects of
// their own, built only when the scene needs them (the run summary lists
// them, `flow terms:'):
//   cell terms        CellTerms (cell_terms.cc; always)
//   boundary terms    BoundaryTerm (boundary_terms.cc; the outlet, an inlet
//                     pressure, ...)
//   immersed bodies   ImmersedTerms (immersed_terms.h: the Nitsche surface,
//                     the ghost penalty, the inactive DoFs), the rigid rows
//                     and columns (RigidUnknowns)
// Like ASPECT's assemblers with SimulatorAccess, it reads the space, the
// time levels and the scheme's choices through the flow solver (a friend),
// and writes into the operator the solver's linear solver uses.
#pragma once

#include <permeate/fluid/navier_stokes.h>

#include "boundary_terms.h"
#include "cell_scratch.h"
#include "replicated_sparse.h"

#include <memory>
#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    class FlowAssembler
    {
    public:
      using CellIterator = FlowCell<dim>;

      explicit FlowAssembler(NavierStokesSolver<dim> &flow)
          : flow(flow)
      {
      }

      /// -R into the flow's system_rhs and, when @p with_matrix, the
      /// Jacobian into its operator (the local update assembles its own
      /// pass, LocalUpdateSolver::assemble()).
      void
      assemble(bool with_matrix);

      /// -R_K, the cell residual of the momentum and mass equations at the
      /// current solution, and optionally the cell Jacobian and the
      /// pressure matrices of the preconditioner. Shared by the assembly,
      /// the local update and the force functional, so that all see the
      /// same discrete equations. On a cut cell only its fluid part is
      /// integrated; @p ignore_bodies assembles the particle-free A0.
      void
      local_assemble(const CellIterator         &cell,
                     CellScratch<dim>           &scratch,
                     dealii::FullMatrix<double> *local_matrix,
                     dealii::FullMatrix<double> *local_pressure_mass,
                     dealii::FullMatrix<double> *local_pressure_laplace,
                     dealii::Vector<double>     &local_rhs,
                     bool                        ignore_bodies = false) const;

      /// local_assemble() on a fluid or cut cell, and on a cut cell the
      /// terms of its immersed surface; the cell's DoF indices into
      /// @p indices.
      void
      assemble_cell_and_surface(
        const CellIterator                           &cell,
        CellLocation                                  location,
        CellScratch<dim>                             &scratch,
        dealii::FullMatrix<double>                   *local_matrix,
        dealii::FullMatrix<double>                   *local_pressure_mass,
        dealii::FullMatrix<double>                   *local_pressure_laplace,
        dealii::Vector<double>                       &local_rhs,
        std::vector<dealii::types::global_dof_index> &indices);

      /// The ghost penalty (GhostPenalty) at the current iterate, into the
      /// residual and the global matrix (if @p matrix) or the local
      /// update's operator change (if @p change).
      void
      assemble_ghost_penalty(dealii::TrilinosWrappers::SparseMatrix *matrix,
                             ReplicatedSparseMatrix *change = nullptr);

      /// Before an assembly with immersed bodies: the rigid rows' and
      /// columns' accumulators (RigidUnknowns, or the local update's sparse
      /// columns) sized and zeroed.
      void
      start_rigid_assembly(bool with_matrix);
      /// After it: the rigid rows completed (RigidUnknowns::finish_rows())
      /// and, on the refactorising path, the columns.
      void
      finish_rigid_rows(bool with_matrix);

      /// The boundary terms the scene needs (make_boundary_terms() of
      /// boundary_terms.h), again when the viscous form may change.
      void
      make_boundary_terms();

      /// The time derivative of the step being solved, for the terms that
      /// have one (the cell terms, rigid inertia, the ghost penalty's mass
      /// part).
      TimeDerivative
      time_derivative() const;

      /// The convection treatment of the solve being done: the scene's,
      /// except that a steady problem with convection is solved by
      /// Newton's method (implicit), and the first stage of the Reynolds-
      /// number continuation has none.
      ConvectionTreatment
      effective_convection() const;
      /// Whether the Jacobian is the same in every iteration and step of
      /// the same Δt (no convection, or explicit convection): assembled and
      /// factorised once.
      bool
      jacobian_is_constant() const;

      /// Whether the viscous term is in the stress form
      /// 2 nu eps(u) : eps(v) (with a particle, immersed or body-fitted:
      /// the torque on a rotating body needs the physical traction; the
      /// gradient form's traction nu du/dn - p n gives half the torque of
      /// a rotating disk), else the gradient form nu grad u : grad v. Both
      /// have the same do-nothing outlet condition nu du/dn - p n = 0.
      bool
      stress_form() const;

      /// The boundary terms, in assembly order.
      std::vector<std::unique_ptr<BoundaryTerm<dim>>> boundary_terms;

    private:
      /// The BDF2 history level u~ (include/permeate/core/clock.h): the
      /// interpolated one after a change of the step, else u^{n-1}.
      const BlockVector &
      history_level() const;

      /// A cut cell's coupling column of rigid unknown @p k into B_k (the
      /// refactorising path's vector, or the local update's sparse column).
      void
      add_rigid_column(
        unsigned int                                        k,
        const dealii::Vector<double>                       &local_column,
        const std::vector<dealii::types::global_dof_index> &indices);

      NavierStokesSolver<dim> &flow;
    };
  } // namespace fluid_internal
} // namespace permeate
