// The flow solver's part of a checkpoint (Simulation control/Checkpoint
// interval; doc/reliability.md): the mesh with the solution and its BDF
// history, and the time-stepping state.
//
// The mesh is stored by p4est (Triangulation::save) with the three vectors
// attached cell by cell (parallel::distributed::SolutionTransfer::
// prepare_for_serialization), as ASPECT and Lethe do: it can be read on any
// number of ranks. The vectors carry the degrees of freedom of each cell
// exactly, so on the same mesh the solution is restored bit for bit.
#include <permeate/fluid/navier_stokes.h>

#include <deal.II/distributed/solution_transfer.h>

namespace permeate
{
  using namespace dealii;

  template <int dim>
  void
  NavierStokesSolver<dim>::save_checkpoint(const std::string &mesh_file,
                                           BinaryOut         &state) const
  {
    parallel::distributed::SolutionTransfer<dim, BlockVector> transfer(
      space.dof_handler);
    transfer.prepare_for_serialization(std::vector<const BlockVector *>{
      &solution, &old_solution, &older_solution, &oldest_solution});
    space.triangulation.save(mesh_file);

    state.put(steady);
    state.put(time);
    state.put(dt);
    state.put(step_number);
    state.put(extrapolation);
    state.put(stats);
    state.put(velocity_limit);
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::load_checkpoint(const std::string &mesh_file,
                                           BinaryIn          &state)
  {
    // The time first: the boundary values of the constraints depend on it.
    state.get(steady);
    state.get(time);
    state.get(dt);
    state.get(step_number);
    state.get(extrapolation);
    state.get(stats);
    state.get(velocity_limit);

    space.triangulation.clear();
    domain.create_coarse_mesh(space.triangulation);
    space.triangulation.load(mesh_file);
    setup_dofs();
    std::vector<BlockVector> v(4, BlockVector(space.owned_partitioning, comm));
    std::vector<BlockVector *> pointers = {&v[0], &v[1], &v[2], &v[3]};
    parallel::distributed::SolutionTransfer<dim, BlockVector> transfer(
      space.dof_handler);
    transfer.deserialize(pointers);
    solution        = v[0];
    old_solution    = v[1];
    older_solution  = v[2];
    oldest_solution = v[3];
    matrix_valid    = false;
  }

  // The members defined here, for each dimension the solver is built for
  // (the class is instantiated in navier_stokes.cc).
#define PERMEATE_INSTANTIATE(dim)                                             \
  template void NavierStokesSolver<dim>::save_checkpoint(const std::string &, \
                                                         BinaryOut &) const;  \
  template void NavierStokesSolver<dim>::load_checkpoint(const std::string &, \
                                                         BinaryIn &);

  PERMEATE_INSTANTIATE(2)
  PERMEATE_INSTANTIATE(3)
#undef PERMEATE_INSTANTIATE
} // namespace permeate
