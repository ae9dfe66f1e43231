// Exact solutions of the incompressible Navier-Stokes equations used to
// verify the flow solver (method of manufactured solutions).
//
// A manufactured solution (u, p) defines the body force
//   f = du/dt + (u.grad)u - nu lap u + grad p
// that makes it an exact solution, the Dirichlet data on the inlet and the
// lateral sides, and the traction t = nu (grad u) n - p n on the outlet, where
// the solver's natural ("do-nothing") condition is imposed. All quantities
// are non-dimensional; nu = 1/Re.
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>

namespace permeate
{
  template <int dim>
  class ManufacturedSolution
  {
  public:
    virtual ~ManufacturedSolution() = default;

    virtual dealii::Tensor<1, dim>
    velocity(const dealii::Point<dim> &x, double t) const = 0;

    /// (grad u)_ij = d u_i / d x_j
    virtual dealii::Tensor<2, dim>
    velocity_gradient(const dealii::Point<dim> &x, double t) const = 0;

    virtual double
    pressure(const dealii::Point<dim> &x, double t) const = 0;

    /// f for viscosity nu, with or without the convection term.
    virtual dealii::Tensor<1, dim>
    body_force(const dealii::Point<dim> &x,
               double                    t,
               double                    nu,
               bool                      with_convection) const = 0;
  };

  /// "stokes trig", "navier-stokes trig", "unsteady quadratic"; nullptr for
  /// "none".
  template <int dim>
  std::unique_ptr<ManufacturedSolution<dim>>
  create_manufactured_solution(const std::string &name);
} // namespace permeate
