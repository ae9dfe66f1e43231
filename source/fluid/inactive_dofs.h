// The degrees of freedom no equation reaches: those of cells entirely
// inside an immersed body (CellLocation::inactive) that no active cell
// shares. They get identity rows in the flow operator and the rigid motion
// of their body as their value, so that the field is defined everywhere
// (for output and for the solution transfer of a moving mesh).
#pragma once

#include <permeate/fluid/immersed_boundary.h>
#include <permeate/fluid/rigid_unknowns.h>

#include <deal.II/base/index_set.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>

#include <map>
#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    class InactiveDofs
    {
    public:
      using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;

      /// The locally owned DoFs no active cell of @p geometry reaches
      /// (directly, or as the master of a constrained DoF of an active
      /// cell). Returns whether the set changed on any process
      /// (collective).
      bool
      mark(const dealii::DoFHandler<dim>           &dof_handler,
           const ImmersedBoundary<dim>             &geometry,
           const dealii::AffineConstraints<double> &constraints,
           const dealii::IndexSet                  &locally_owned_dofs,
           const dealii::IndexSet                  &locally_relevant_dofs,
           MPI_Comm                                 comm);

      /// The owned inactive DoFs (sorted).
      const std::vector<dealii::types::global_dof_index> &
      dofs() const
      {
        return inactive;
      }

      /// Set the inactive DoFs of @p solution (ghosted, on
      /// @p owned_partitioning) to the rigid motion of the body they lie
      /// in (the pressure to 0). Collective.
      void
      set_to_rigid_motion(
        const dealii::Mapping<dim>          &mapping,
        const dealii::DoFHandler<dim>       &dof_handler,
        const ImmersedBoundary<dim>         &geometry,
        const RigidUnknowns<dim>            &rigid,
        const dealii::IndexSet              &locally_relevant_dofs,
        const std::vector<dealii::IndexSet> &owned_partitioning,
        BlockVector                         &solution,
        MPI_Comm                             comm);

      /// A new mesh: none, and the support points to be found again.
      void
      clear()
      {
        inactive.clear();
        support_points.clear();
      }

    private:
      std::vector<dealii::types::global_dof_index> inactive;
      /// Support points and components of the locally relevant DoFs,
      /// found on first use after clear().
      std::map<dealii::types::global_dof_index, dealii::Point<dim>>
                                support_points;
      std::vector<unsigned int> relevant_component; // by relevant index
    };
  } // namespace fluid_internal
} // namespace permeate
