// The flow solver's cell terms: momentum and continuity of the
// Navier-Stokes equations on a cell or on the fluid part of a cut cell, with
// the convection treatment of the solve, the BDF time derivative, grad-div
// and the manufactured body force, and the pressure mass matrix and
// Laplacian of the block preconditioner (the weak form is written out in
// include/permeate/fluid/navier_stokes.h). Every scene has them.
#pragma once

#include <permeate/fluid/flow_space.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_values.h>

#include "cell_scratch.h"
#include "term_input.h"

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    class CellTerms
    {
    public:
      using CellIterator = FlowCell<dim>;

      /// -R_K on the quadrature of @p fv (the cell's, or the fluid part of a
      /// cut cell, already reinit'ed on @p cell) into @p local, and the
      /// matrices @p local asks for.
      static void
      assemble(const CellIterator          &cell,
               const TermInput<dim>        &in,
               const dealii::FEValues<dim> &fv,
               CellScratch<dim>            &scratch,
               LocalSystem                 &local);

    private:
      /// The solution's values and gradients at the quadrature points (and
      /// the older levels the convection treatment needs) into @p s.
      static void
      evaluate_solution(const CellIterator          &cell,
                        const TermInput<dim>        &in,
                        const dealii::FEValues<dim> &fv,
                        CellScratch<dim>            &s);
    };
  } // namespace fluid_internal
} // namespace permeate
