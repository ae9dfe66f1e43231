// The flow solver with immersed rigid bodies: the immersed boundary handed
// to the solver, the sparsity pattern with the ghost faces, the rigid rows'
// assembly around the cell loop, and the cut cells' surface terms
// (source/fluid/nitsche_surface.cc defines them, source/fluid/ghost_penalty.cc
// the ghost penalty, include/permeate/fluid/rigid_unknowns.h the free
// bodies' unknowns and their elimination).
#include <permeate/fluid/navier_stokes.h>

#include "flow_assembler.h"
#include "immersed_terms.h"
#include "local_update_solver.h"
#include "solver_internals.h"

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_interface_values.h>

#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <cmath>

namespace permeate
{
  using namespace dealii;



  template <int dim>
  void
  NavierStokesSolver<dim>::set_immersed_boundary(
    const ImmersedBoundary<dim> *ib,
    const ImmersedParameters    &parameters)
  {
    if (ib && prm.linear_solver != LinearSolverType::direct)
      throw std::runtime_error(
        "immersed particles need `Fluid solver/Linear solver = direct' (the "
        "rigid-body unknowns are eliminated with the factorised operator)");
    matrix_valid = false;
    // The immersed terms and the local update exist only with bodies.
    immersed.reset();
    local_update.reset();
    if (ib)
      immersed
        = std::make_unique<fluid_internal::ImmersedTerms<dim>>(*ib, parameters);
    if (ib && prm.particle_operator_update)
      local_update
        = std::make_unique<fluid_internal::LocalUpdateSolver<dim>>(*this);
    // The viscous form follows the bodies (stress_form()).
    assembler->make_boundary_terms();
  }



  template <int dim>
  void
  NavierStokesSolver<dim>::make_monolithic_pattern()
  {
    // The factorisation refers to the old matrix: release it first.
    direct_solver.reset();
    rigid.invalidate_schur();
    const auto coupling = fluid_internal::flow_coupling<dim>();
    monolithic_pattern  = std::make_unique<TrilinosWrappers::SparsityPattern>(
      space.locally_owned_dofs,
      space.locally_owned_dofs,
      space.locally_relevant_dofs,
      comm);
    DoFTools::make_sparsity_pattern(space.dof_handler,
                                    coupling,
                                    *monolithic_pattern,
                                    zero_constraints,
                                    false,
                                    Utilities::MPI::this_mpi_process(comm));
    if (immersed)
      immersed->add_to_pattern(zero_constraints,
                               *monolithic_pattern,
                               space.fe->n_dofs_per_cell());
    monolithic_pattern->compress();
    monolithic_matrix.reinit(*monolithic_pattern);
  }



  template <int dim>
  const ImmersedBoundary<dim> *
  NavierStokesSolver<dim>::get_immersed_boundary() const
  {
    return immersed ? &immersed->geometry : nullptr;
  }

  template <int dim>
  const std::vector<ImmersedBodyState<dim>> &
  NavierStokesSolver<dim>::immersed_body_states() const
  {
    static const std::vector<ImmersedBodyState<dim>> none;
    return immersed ? immersed->body_states : none;
  }

  namespace fluid_internal
  {
    template <int dim>
    void
    ImmersedTerms<dim>::compute_body_states(const FlowSpace<dim>     &space,
                                            const double              nu,
                                            const BlockVector        &solution,
                                            const RigidUnknowns<dim> &rigid)
    {
      const auto        &bodies = geometry.bodies();
      const unsigned int nb     = bodies.size();
      // Per body: F (dim), T.
      std::vector<double> sums
        = NitscheSurface<dim>::forces({*space.mapping,
                                       *space.fe,
                                       nu,
                                       parameters.nitsche_penalty,
                                       solution,
                                       bodies},
                                      space.dof_handler,
                                      geometry,
                                      rigid);
      Utilities::MPI::sum(sums, space.comm, sums);
      body_states.assign(nb, ImmersedBodyState<dim>());
      for (unsigned int b = 0; b < nb; ++b)
      {
        auto &st                       = body_states[b];
        std::tie(st.velocity, st.spin) = rigid.motion(bodies[b], b);
        for (unsigned int d = 0; d < dim; ++d)
          st.force[d] = sums[b * (dim + 1) + d];
        st.torque = sums[b * (dim + 1) + dim];
      }
    }

    template class ImmersedTerms<2>;
  } // namespace fluid_internal


  template const ImmersedBoundary<2> *
  NavierStokesSolver<2>::get_immersed_boundary() const;
  template const std::vector<ImmersedBodyState<2>> &
  NavierStokesSolver<2>::immersed_body_states() const;
  template void
  NavierStokesSolver<2>::set_immersed_boundary(const ImmersedBoundary<2> *,
                                               const ImmersedParameters &);
  template void
  NavierStokesSolver<2>::make_monolithic_pattern();
} // namespace permeate
