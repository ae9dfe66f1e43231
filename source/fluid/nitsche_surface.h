// The Nitsche terms of the immersed bodies' surfaces (the cut cells' surface
// pieces) and the hydrodynamic force and torque they define; the terms are
// written out in source/fluid/nitsche_surface.cc. Used by the flow solver
// only when the scene has immersed bodies.
#pragma once

#include <permeate/fluid/flow_space.h>
#include <permeate/fluid/immersed_boundary.h>
#include <permeate/fluid/rigid_unknowns.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/vector.h>

#include <functional>
#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    class NitscheSurface
    {
    public:
      using CellIterator = FlowCell<dim>;
      /// A cut cell's coupling column of rigid unknown k (the cell's DoFs).
      using AddColumn
        = std::function<void(unsigned int k, const dealii::Vector<double> &)>;

      /// What the terms read (non-dimensional).
      struct Input
      {
        const dealii::Mapping<dim>  &mapping;
        const dealii::FESystem<dim> &fe;
        double                       nu;
        /// gamma_N of the penalty gamma_N nu / h.
        double                                nitsche_penalty;
        const BlockVector                    &solution;
        const std::vector<ImmersedBody<dim>> &bodies;
      };

      /// The terms of the surface pieces of the cut cell @p cell into its
      /// residual -R (@p local_rhs) and, when @p local_matrix is not null,
      /// its matrix; for a free body, its rows into @p rigid (residual and
      /// block) and its coupling columns through @p add_column.
      static void
      assemble(const Input                &in,
               const CellIterator         &cell,
               const CutCell<dim>         &cut,
               RigidUnknowns<dim>         &rigid,
               dealii::FullMatrix<double> *local_matrix,
               dealii::Vector<double>     &local_rhs,
               const AddColumn            &add_column);

      /// F = int_Gamma (-sigma(u, p) n + gamma_N nu / h (u - w)) ds and the
      /// torque of F about the body's centre, per body (F_x, F_y, T), from
      /// the locally owned cut cells of @p geometry (not summed over the
      /// processes).
      static std::vector<double>
      forces(const Input                   &in,
             const dealii::DoFHandler<dim> &dof_handler,
             const ImmersedBoundary<dim>   &geometry,
             const RigidUnknowns<dim>      &rigid);
    };
  } // namespace fluid_internal
} // namespace permeate
