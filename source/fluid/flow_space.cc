// The discrete space of the flow (include/permeate/fluid/flow_space.h).
#include <permeate/fluid/flow_space.h>

#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>

#include <sstream>

namespace permeate
{
  using namespace dealii;

  template <int dim>
  FlowSpace<dim>::FlowSpace(MPI_Comm comm)
      : comm(comm)
      , triangulation(comm,
                      typename Triangulation<dim>::MeshSmoothing(
                        Triangulation<dim>::smoothing_on_refinement
                        | Triangulation<dim>::smoothing_on_coarsening))
      , dof_handler(triangulation)
  {
  }

  template <int dim>
  FlowSpace<dim>::~FlowSpace()
  {
    dof_handler.clear();
  }

  template <int dim>
  void
  FlowSpace<dim>::create(const FluidParameters &prm,
                         const Domain<dim>     &domain,
                         const unsigned int     global_refinements)
  {
    const unsigned int k = prm.pressure_degree;
    fe
      = std::make_unique<FESystem<dim>>(FE_Q<dim>(k + 1), dim, FE_Q<dim>(k), 1);
    // Curved boundaries (the cylinder, the round tube) need a mapping of
    // the velocity degree to keep the element's order; straight-sided
    // meshes are represented exactly by the cheaper bilinear mapping.
    const bool curved
      = domain.type() == GeometryType::cylinder_in_channel
        || domain.has_particle()
        || (dim == 3
            && domain.parameters().cross_section == CrossSection::round);
    mapping = std::make_unique<MappingQ<dim>>(
      prm.mapping_degree != 0 ? prm.mapping_degree : (curved ? k + 1 : 1));

    triangulation.clear();
    domain.create_coarse_mesh(triangulation);
    domain.refine_initial(triangulation, global_refinements);
  }

  template <int dim>
  void
  FlowSpace<dim>::distribute_dofs()
  {
    dof_handler.distribute_dofs(*fe);
    DoFRenumbering::Cuthill_McKee(dof_handler);
    std::vector<unsigned int> block_component(dim + 1, 0);
    block_component[dim] = 1;
    DoFRenumbering::component_wise(dof_handler, block_component);
    const std::vector<types::global_dof_index> dofs_per_block
      = DoFTools::count_dofs_per_fe_block(dof_handler, block_component);
    n_velocity_dofs = dofs_per_block[0];
    n_pressure_dofs = dofs_per_block[1];

    locally_owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant_dofs);
    const auto n_u        = n_velocity_dofs;
    const auto n_total    = n_velocity_dofs + n_pressure_dofs;
    owned_partitioning    = {locally_owned_dofs.get_view(0, n_u),
                             locally_owned_dofs.get_view(n_u, n_total)};
    relevant_partitioning = {locally_relevant_dofs.get_view(0, n_u),
                             locally_relevant_dofs.get_view(n_u, n_total)};
  }

  template <int dim>
  void
  FlowSpace<dim>::make_mesh_constraints(const Domain<dim>         &domain,
                                        AffineConstraints<double> &c) const
  {
    c.clear();
    c.reinit(locally_relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, c);
    if (domain.parameters().lateral_boundary == LateralBoundary::periodic)
      DoFTools::make_periodicity_constraints(dof_handler,
                                             BoundaryIds::lateral_bottom,
                                             BoundaryIds::lateral_top,
                                             1,
                                             c);
    if (dim == 3 && domain.parameters().cross_section == CrossSection::rectangle
        && domain.parameters().depth_boundary == LateralBoundary::periodic)
      DoFTools::make_periodicity_constraints(dof_handler,
                                             BoundaryIds::lateral_front,
                                             BoundaryIds::lateral_back,
                                             2,
                                             c);
  }

  template <int dim>
  void
  FlowSpace<dim>::to_monolithic(const BlockVector             &v,
                                TrilinosWrappers::MPI::Vector &x) const
  {
    for (const auto i : owned_partitioning[0])
      x[i] = v.block(0)[i];
    for (const auto i : owned_partitioning[1])
      x[n_velocity_dofs + i] = v.block(1)[i];
    x.compress(VectorOperation::insert);
  }

  template <int dim>
  void
  FlowSpace<dim>::from_monolithic(const TrilinosWrappers::MPI::Vector &x,
                                  BlockVector                         &v) const
  {
    for (const auto i : owned_partitioning[0])
      v.block(0)[i] = x[i];
    for (const auto i : owned_partitioning[1])
      v.block(1)[i] = x[n_velocity_dofs + i];
    v.compress(VectorOperation::insert);
  }

  template <int dim>
  std::string
  FlowSpace<dim>::description() const
  {
    std::ostringstream s;
    s << "Taylor-Hood Q" << fe->degree << "/Q" << fe->degree - 1
      << ", mapping degree " << mapping->get_degree() << ", "
      << triangulation.n_global_active_cells() << " cells, "
      << dof_handler.n_dofs() << " DOFs (velocity " << n_velocity_dofs
      << ", pressure " << n_pressure_dofs << ")";
    return s.str();
  }

  template class FlowSpace<2>;
  template class FlowSpace<3>;
} // namespace permeate
