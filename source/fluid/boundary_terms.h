// The flow solver's terms on the domain's boundary, one class per term, each
// built only when the scene needs it (make_boundary_terms()) and named in
// the run summary: the outlet's traction terms, the outlet's backflow
// stabilisation, the inlet pressure of constant-pressure filtration
// (source/fluid/boundary_terms.cc, where each term is defined).
#pragma once

#include <permeate/fluid/flow_space.h>
#include <permeate/fluid/fluid_parameters.h>
#include <permeate/fluid/manufactured_solution.h>
#include <permeate/fluid/time_derivative.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/vector.h>

#include "cell_scratch.h"
#include "term_input.h"

#include <memory>
#include <string>
#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    class BoundaryTerm
    {
    public:
      using CellIterator      = FlowCell<dim>;
      virtual ~BoundaryTerm() = default;
      /// The term's name in the run summary.
      virtual std::string
      name() const = 0;
      /// The term on the faces of @p cell (a cell at the boundary).
      virtual void
      assemble(const CellIterator   &cell,
               const TermInput<dim> &in,
               CellScratch<dim>     &scratch,
               LocalSystem          &local) const = 0;
    };

    /// The boundary terms of a scene, in the order they are assembled:
    /// the outlet's traction terms when there is a manufactured solution,
    /// the stress form or a pressure Laplacian (iterative solver); the
    /// backflow stabilisation with convection; the inlet pressure
    /// (@p inlet_pressure, in units of rho U^2) with `Inflow/Driving =
    /// pressure'.
    template <int dim>
    std::vector<std::unique_ptr<BoundaryTerm<dim>>>
    make_boundary_terms(const FluidParameters &prm,
                        bool                   manufactured,
                        bool                   stress_form,
                        double                 inlet_pressure);
  } // namespace fluid_internal
} // namespace permeate
