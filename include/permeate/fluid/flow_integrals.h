// Integrals of the flow solution: the force on a boundary and the rigid
// motion functional in their volume (residual) form, the errors against a
// manufactured solution, and the energy budget with the divergence of the
// discrete velocity.
//
// A reader of the flow solver (NavierStokesSolver, whose residual and
// constraints it uses, as a friend), for the postprocessors and the
// body-fitted reference: FlowIntegrals<dim>(solver).boundary_force(id).
#pragma once

#include <permeate/fluid/navier_stokes.h>

#include <deal.II/base/tensor.h>

#include <array>

namespace permeate
{
  /// Integrals of the velocity field (non-dimensional, per unit depth).
  struct EnergyAndDivergence
  {
    double kinetic_energy = 0; ///< 1/2 int |u|^2
    /// 2 nu int eps(u) : eps(u), the physical dissipation (zero for a
    /// rigid motion, unlike nu int grad u : grad u).
    double dissipation   = 0;
    double divergence_l2 = 0; ///< ||div u||_L2 (Taylor-Hood: not zero)
    /// max_i |(psi_i, div u)| / (psi_i, 1) over the pressure basis: the
    /// residual of the discrete mass equation, zero to solver tolerance
    /// (away from immersed bodies, whose cells add Nitsche and ghost
    /// penalty terms to the equation).
    double weak_divergence_max = 0;
  };

  template <int dim>
  class FlowIntegrals
  {
  public:
    explicit FlowIntegrals(const NavierStokesSolver<dim> &flow)
        : flow(flow)
    {
    }

    /// The force exerted by the fluid on the boundary with id @p id
    /// (non-dimensional), from the residual of the discrete momentum
    /// equation tested with a field that is e_i on that boundary and zero
    /// on all others ("volume" form of the drag and lift, much more accurate
    /// than integrating the traction over the boundary).
    dealii::Tensor<1, dim>
    boundary_force(dealii::types::boundary_id id) const;

    /// -R(u_h; w) for the test field w = the rigid motion @p w on the
    /// velocity DOFs of boundary @p id and zero elsewhere: F.V + T omega,
    /// with F and T (about w.centre) the force and torque of the fluid on
    /// that boundary (non-dimensional), in the volume form of
    /// boundary_force().
    double
    rigid_motion_functional(dealii::types::boundary_id id,
                            const RigidMotion<dim>    &w) const;

    /// L2 errors of velocity and pressure and the H1 semi-norm error of the
    /// velocity against the manufactured solution; zeros without one.
    std::array<double, 3>
    manufactured_errors() const;

    /// The energy budget and the divergence of the current velocity.
    EnergyAndDivergence
    energy_and_divergence() const;

  private:
    const NavierStokesSolver<dim> &flow;
  };
} // namespace permeate
