// What the flow solver's terms read of the step being solved, and the
// cell's share of the system they add to (source/fluid/cell_terms.cc,
// source/fluid/boundary_terms.cc).
#pragma once

#include <permeate/fluid/fluid_parameters.h>
#include <permeate/fluid/manufactured_solution.h>
#include <permeate/fluid/time_derivative.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/vector.h>

namespace permeate
{
  namespace fluid_internal
  {
    /// What a term reads of the step being solved (non-dimensional).
    template <int dim>
    struct TermInput
    {
      double         nu;
      double         time;
      TimeDerivative derivative;
      /// u* = e[0] u^n + e[1] u~, the extrapolated convecting velocity.
      double extrapolation[2];
      /// The treatment of this solve (FlowAssembler::
      /// effective_convection()).
      ConvectionTreatment convection;
      bool                stress_form;
      /// gamma of the grad-div term gamma (div u, div v).
      double                                            grad_div;
      const ManufacturedSolution<dim>                  *exact;
      const dealii::TrilinosWrappers::MPI::BlockVector &solution, &old_solution,
        &history;
    };

    /// The cell's share of the system: residual -R, and the Jacobian and
    /// the preconditioner's pressure mass matrix and Laplacian when not
    /// null.
    struct LocalSystem
    {
      dealii::FullMatrix<double> *matrix;
      dealii::FullMatrix<double> *pressure_mass;
      dealii::FullMatrix<double> *pressure_laplace;
      dealii::Vector<double>     &rhs;
    };
  } // namespace fluid_internal
} // namespace permeate
