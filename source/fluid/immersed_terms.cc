// What immersed bodies add to the flow equations (source/fluid/
// immersed_terms.h): the bodies' forces and torques after a solve. The
// terms themselves are in nitsche_surface.cc, ghost_penalty.cc and
// inactive_dofs.cc; include/permeate/fluid/rigid_unknowns.h has the free
// bodies' unknowns and their elimination.
#include <permeate/fluid/navier_stokes.h>

#include "flow_assembler.h"
#include "flow_linear_solver.h"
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
    template class ImmersedTerms<3>;
  } // namespace fluid_internal


} // namespace permeate
