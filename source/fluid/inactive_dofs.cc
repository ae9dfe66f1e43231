// The degrees of freedom inside the immersed bodies; see
// source/fluid/inactive_dofs.h.
#include "inactive_dofs.h"

#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_tools.h>

#include <utility>

namespace permeate
{
  namespace fluid_internal
  {
    using namespace dealii;

    template <int dim>
    bool
    InactiveDofs<dim>::mark(const DoFHandler<dim>           &dof_handler,
                            const ImmersedBoundary<dim>     &geometry,
                            const AffineConstraints<double> &constraints,
                            const IndexSet                  &locally_owned_dofs,
                            const IndexSet &locally_relevant_dofs,
                            const MPI_Comm  comm)
    {
      const std::vector<types::global_dof_index> old = std::move(inactive);
      inactive.clear();
      std::vector<bool> reached(locally_relevant_dofs.n_elements(), false);
      std::vector<types::global_dof_index> indices(
        dof_handler.get_fe().n_dofs_per_cell());
      const auto reach = [&](const types::global_dof_index i)
      {
        if (locally_relevant_dofs.is_element(i))
          reached[locally_relevant_dofs.index_within_set(i)] = true;
      };
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial()
            && geometry.location(cell) != CellLocation::inactive)
        {
          cell->get_dof_indices(indices);
          for (const auto i : indices)
          {
            reach(i);
            // The masters of a constrained DoF of an active cell receive its
            // equation.
            if (const auto *entries = constraints.get_constraint_entries(i))
              for (const auto &e : *entries)
                reach(e.first);
          }
        }
      for (const auto i : locally_owned_dofs)
        if (!reached[locally_relevant_dofs.index_within_set(i)])
          inactive.push_back(i);
      return Utilities::MPI::logical_or(old != inactive, comm);
    }

    template <int dim>
    void
    InactiveDofs<dim>::set_to_rigid_motion(
      const Mapping<dim>          &mapping,
      const DoFHandler<dim>       &dof_handler,
      const ImmersedBoundary<dim> &geometry,
      const RigidUnknowns<dim>    &rigid,
      const IndexSet              &locally_relevant_dofs,
      const std::vector<IndexSet> &owned_partitioning,
      BlockVector                 &solution,
      const MPI_Comm               comm)
    {
      // Collective (vector compress and ghost update below): every rank
      // takes part if any has inactive DoFs.
      if (!Utilities::MPI::logical_or(!inactive.empty(), comm))
        return;
      const auto &fe = dof_handler.get_fe();
      if (support_points.empty())
      {
        DoFTools::map_dofs_to_support_points(mapping,
                                             dof_handler,
                                             support_points);
        relevant_component.assign(locally_relevant_dofs.n_elements(), dim);
        std::vector<types::global_dof_index> indices(
          dof_handler.get_fe().n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (!cell->is_artificial())
          {
            cell->get_dof_indices(indices);
            for (unsigned int i = 0; i < indices.size(); ++i)
              relevant_component[locally_relevant_dofs.index_within_set(
                indices[i])]
                = fe.system_to_component_index(i).first;
          }
      }
      const auto &bodies = geometry.bodies();
      const auto  disks  = geometry.disk_centres();
      BlockVector owned(owned_partitioning, comm);
      owned = solution;
      for (const auto i : inactive)
      {
        const unsigned int c
          = relevant_component[locally_relevant_dofs.index_within_set(i)];
        double value = 0;
        if (c < dim)
        {
          const Point<dim> &x = support_points[i];
          for (const auto &[b, centre] : disks)
            if (x.distance(centre) <= bodies[b].radius)
            {
              const auto [v, spin] = rigid.motion(bodies[b], b);
              value = v[c] + spin * rigid_mode<dim>(dim, x - centre)[c];
              break;
            }
        }
        owned(i) = value;
      }
      owned.compress(VectorOperation::insert);
      solution = owned;
    }

    template class InactiveDofs<2>;
    template class InactiveDofs<3>;
  } // namespace fluid_internal
} // namespace permeate
