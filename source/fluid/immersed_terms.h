// What immersed rigid bodies add to the flow equations (CutFEM): the Nitsche
// terms of their surfaces, the ghost penalty on the faces of cut and
// extension cells, identity rows for the DoFs inside them, and the bodies'
// hydrodynamic forces and torques after a solve.
//
// The flow solver builds one only for a scene with immersed bodies
// (NavierStokesSolver::set_immersed_boundary()); a particle-free scene
// constructs none of these terms and its assembly never asks for them.
// The terms themselves are written out in nitsche_surface.cc,
// ghost_penalty.cc and inactive_dofs.cc; this class holds them together with
// the geometry they were made for.
#pragma once

#include <permeate/fluid/flow_space.h>
#include <permeate/fluid/immersed_boundary.h>
#include <permeate/fluid/navier_stokes.h>

#include "ghost_penalty.h"
#include "inactive_dofs.h"
#include "nitsche_surface.h"

#include <deal.II/base/timer.h>

#include <limits>
#include <memory>
#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    class ImmersedTerms
    {
    public:
      using CellIterator = FlowCell<dim>;

      ImmersedTerms(const ImmersedBoundary<dim> &geometry,
                    const ImmersedParameters    &parameters)
          : geometry(geometry)
          , parameters(parameters)
      {
      }

      /// A new mesh: no ghost faces, no inactive DoFs, and the geometry to
      /// be marked again at the next update().
      void
      clear()
      {
        ghost_penalty.clear();
        inactive_dofs.clear();
        marked_generation = std::numeric_limits<unsigned long>::max();
      }

      /// Whether the inactive DoFs and the ghost faces are those of the
      /// geometry as it is now.
      bool
      current() const
      {
        return geometry.generation() == marked_generation;
      }

      /// After the geometry changed: the inactive DoFs and the ghost faces
      /// marked again. Returns whether either changed on any rank (then the
      /// sparsity pattern of a refactorised operator must change).
      /// Collective.
      bool
      update(const FlowSpace<dim>                    &space,
             const dealii::AffineConstraints<double> &zero_constraints)
      {
        const bool dofs_changed
          = inactive_dofs.mark(space.dof_handler,
                               geometry,
                               zero_constraints,
                               space.locally_owned_dofs,
                               space.locally_relevant_dofs,
                               space.comm);
        const bool faces_changed
          = ghost_penalty.find_faces(space.dof_handler, geometry, space.comm);
        marked_generation = geometry.generation();
        return dofs_changed || faces_changed;
      }

      /// The couplings the bodies add to the operator's sparsity: the ghost
      /// faces' cell pairs and the identity rows of the inactive DoFs.
      void
      add_to_pattern(const dealii::AffineConstraints<double>   &constraints,
                     dealii::TrilinosWrappers::SparsityPattern &pattern,
                     const unsigned int dofs_per_cell) const
      {
        ghost_penalty.add_to_pattern(constraints, pattern, dofs_per_cell);
        for (const auto i : inactive_dofs.dofs())
          pattern.add(i, i);
      }

      /// The Nitsche terms of the cut cell @p cell's surface pieces
      /// (NitscheSurface::assemble()).
      void
      assemble_surface(
        const FlowSpace<dim>                          &space,
        const double                                   nu,
        const BlockVector                             &solution,
        const CellIterator                            &cell,
        RigidUnknowns<dim>                            &rigid,
        dealii::FullMatrix<double>                    *local_matrix,
        dealii::Vector<double>                        &local_rhs,
        const typename NitscheSurface<dim>::AddColumn &column) const
      {
        NitscheSurface<dim>::assemble({*space.mapping,
                                       *space.fe,
                                       nu,
                                       parameters.nitsche_penalty,
                                       solution,
                                       geometry.bodies()},
                                      cell,
                                      geometry.cut_cell(cell),
                                      rigid,
                                      local_matrix,
                                      local_rhs,
                                      column);
      }

      /// The identity rows e_i of the inactive DoFs (no equation reaches
      /// them; their residual is zero) into @p matrix.
      template <typename Matrix>
      void
      add_identity_rows(Matrix &matrix) const
      {
        for (const auto i : inactive_dofs.dofs())
          matrix.add(i, i, 1.);
      }

      /// The bodies' velocity, spin, force and torque from @p solution and
      /// the rigid unknowns (NitscheSurface::forces(): the traction of the
      /// Nitsche form). Collective.
      void
      compute_body_states(const FlowSpace<dim>     &space,
                          const double              nu,
                          const BlockVector        &solution,
                          const RigidUnknowns<dim> &rigid);

      /// The geometry the terms are made for (the coupling owns it).
      const ImmersedBoundary<dim> &geometry;
      /// gamma_N, gamma_u, gamma_p.
      const ImmersedParameters parameters;
      GhostPenalty<dim>        ghost_penalty;
      /// The DoFs no equation reaches (inside the bodies).
      InactiveDofs<dim> inactive_dofs;
      /// After the last solve (compute_body_states()).
      std::vector<ImmersedBodyState<dim>> body_states;

    private:
      /// ImmersedBoundary::generation() at the last update().
      unsigned long marked_generation
        = std::numeric_limits<unsigned long>::max();
    };
  } // namespace fluid_internal
} // namespace permeate
