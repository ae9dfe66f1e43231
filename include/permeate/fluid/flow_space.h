// The discrete space of the flow: the distributed mesh, the Taylor-Hood
// element Q(k+1)^dim x Q(k), the mapping, the DoFs in their block numbering
// and their parallel partitioning.
//
// One concept, shared by everyone who reads the flow field: the solver
// (NavierStokesSolver) builds it and rebuilds its DoFs after every mesh
// change; the coupling, the postprocessors and the output only read it
// (NavierStokesSolver::get_space()).
#pragma once

#include <permeate/fluid/fluid_parameters.h>
#include <permeate/geometry/domain.h>

#include <deal.II/base/index_set.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace permeate
{
  using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;

  /// An active cell of the flow's DoF handler, the cell every term is
  /// assembled on.
  template <int dim>
  using FlowCell = typename dealii::DoFHandler<dim>::active_cell_iterator;

  template <int dim>
  class FlowSpace
  {
  public:
    explicit FlowSpace(MPI_Comm comm);
    ~FlowSpace();
    FlowSpace(const FlowSpace &) = delete;

    /// The element of pressure degree k = `Fluid solver/Pressure degree',
    /// the mapping (of the velocity degree where the boundary is curved:
    /// the cylinder, a body-fitted particle; bilinear on straight-sided
    /// meshes, which it represents exactly; `Mapping degree' overrides),
    /// and the coarse mesh with its initial refinements.
    void
    create(const FluidParameters &prm,
           const Domain<dim>     &domain,
           unsigned int           global_refinements);

    /// The DoFs on the current mesh: Cuthill-McKee, then velocity before
    /// pressure (block 0, block 1), and the owned and relevant index sets.
    void
    distribute_dofs();

    /// Hanging-node and (with periodic lateral boundaries) periodicity
    /// constraints, not closed.
    void
    make_mesh_constraints(const Domain<dim>                 &domain,
                          dealii::AffineConstraints<double> &c) const;

    /// @p v in the numbering of the DoF handler, as one vector (the direct
    /// solver's): block 0 is [0, n_u), block 1 is [n_u, n_u + n_p).
    void
    to_monolithic(const BlockVector                     &v,
                  dealii::TrilinosWrappers::MPI::Vector &x) const;
    /// The inverse of to_monolithic().
    void
    from_monolithic(const dealii::TrilinosWrappers::MPI::Vector &x,
                    BlockVector                                 &v) const;

    const dealii::Mapping<dim> &
    get_mapping() const
    {
      return *mapping;
    }
    /// Velocity and pressure DoFs.
    std::array<dealii::types::global_dof_index, 2>
    n_dofs() const
    {
      return {{n_velocity_dofs, n_pressure_dofs}};
    }
    /// "Taylor-Hood Q2/Q1, mapping degree m, N cells, M DOFs (...)".
    std::string
    description() const;

    MPI_Comm                                          comm;
    dealii::parallel::distributed::Triangulation<dim> triangulation;
    std::unique_ptr<dealii::FESystem<dim>>            fe;
    std::unique_ptr<dealii::MappingQ<dim>>            mapping;
    dealii::DoFHandler<dim>                           dof_handler;

    /// Owned and relevant DoFs, whole and per block (velocity, pressure).
    std::vector<dealii::IndexSet>   owned_partitioning, relevant_partitioning;
    dealii::IndexSet                locally_owned_dofs, locally_relevant_dofs;
    dealii::types::global_dof_index n_velocity_dofs = 0, n_pressure_dofs = 0;
  };
} // namespace permeate
