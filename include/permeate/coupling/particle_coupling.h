// Rigid particles in the Taylor-Hood flow: the immersed-boundary coupling.
//
// One fluid step of the coupled problem, of size dt (doc/coupling.md):
//   1. fluid step, with the particles' hydrodynamic force of the previous
//      step F^n applied back to the fluid as a body force spread uniformly
//      over each particle (and the torque as a rigid-rotation density):
//        (u^n, p^n) -> (u^, p^)         [NavierStokesSolver::advance]
//      This "force memory" holds the fluid inside the particle as the
//      pressure of a predictor step does in the paper's SIMPLE scheme, so
//      the forcing below only corrects an increment.
//   2. the hydrodynamic force, with the particle velocity implicit: the
//      internal fluid of mass M_f = rho_f int chi has mean velocity
//      U^ = int chi u^ / int chi, and the direct-forcing reaction (paper eq
//      13) with u_p = V^{n+1},
//        F^{n+1} = F^n + M_f (U^ - V^{n+1}) / dt,   M (V^{n+1} - V^n) = dt
//        F^{n+1},
//      gives
//        F^{n+1} = M/(M+M_f) F^n + M M_f/(M+M_f) (U^ - V^n) / dt
//      (fixed particles: M -> infinity). Its weights are below 1 for every
//      density ratio: stable for neutrally buoyant and light particles,
//      where explicit coupling with the surface force alone is not. The
//      torque likewise with I and I_f = rho_f int chi |r|^2.
//   3. DEM: sub-cycled over dt with F^{n+1}, T^{n+1} held and the contact,
//      DLVO and gravity forces                [dem::ParticleSystem]
//   4. forcing step: u -> div-free L2 projection of u + g (u_p - u),
//        g = 1 - exp(-chi dt / eps)  (g = chi for eps -> 0, direct forcing),
//      u_p = V + omega x (x - X) at the new positions; its operator
//      [M B^T; B 0] is factorised once per mesh.  [apply_forcing]
// At the fixed point of a steady flow U^ = V: the force is what holds the
// internal fluid in rigid motion, whatever the projection does.
// Particles are replicated on every MPI rank (their state is small); the
// integrals of step 2 are summed over the ranks, and every rank advances
// the same DEM state, so the result does not depend on the partition.
#pragma once

#include <permeate/coupling/particle_parameters.h>
#include <permeate/dem/particle_system.h>
#include <permeate/fluid/navier_stokes.h>

#include <deal.II/fe/fe_update_flags.h>
#include <deal.II/lac/vector.h>

#include <fstream>
#include <map>
#include <memory>

namespace permeate
{
  template <int dim>
  class ParticleCoupling : public VelocityForcing<dim>, public BodyForce<dim>
  {
  public:
    ParticleCoupling(const Parameters        &prm,
                     const Domain<dim>       &domain,
                     NavierStokesSolver<dim> &flow,
                     dealii::TimerOutput     &timer);

    /// Tie the smoothed indicator's width to the smallest cell of the
    /// current mesh (done at construction; again once the initial moving
    /// band exists). Later mesh changes keep the width: the indicator
    /// must not jump during a run.
    void
    set_indicator_width_from_mesh();

    /// Impose the initial particle motion on the (initial) flow.
    void
    initialize();

    /// Steps 2-4 above, after the fluid step of size dt (SI).
    void
    step(double dt_si);

    /// The DEM state.
    const dem::ParticleSystem<dim> &
    particles() const
    {
      return *system;
    }

    /// Per cell: the mean of chi over the cell (for the field output).
    dealii::Vector<float>
    cell_fraction() const;

    /// The particles' part of the energy budget (SI, per unit depth):
    /// their kinetic energy sum M |V|^2/2 + I omega^2/2 [J/m], and the
    /// kinetic energy rho/2 int chi |u|^2 [J/m] and the dissipation
    /// 2 rho nu int chi eps(u) : eps(u) [W/m] of the fluid field inside them
    /// (which the fictitious-domain field carries but the physical system
    /// does not). Collective.
    std::array<double, 3>
    energy_terms() const;

    /// Header and rows of particles.csv (rank 0 writes).
    void
    write_particles(std::ostream &out, double time_si, bool header) const;

    /// The largest magnitude over the run of each force (hydrodynamic and
    /// each DEM model), for the force budget of the run summary.
    std::vector<std::pair<std::string, double>>
    force_budget() const;

    // VelocityForcing
    bool
    touches(const dealii::BoundingBox<dim> &box) const override;
    double
    weight(const dealii::Point<dim> &x,
           dealii::Tensor<1, dim>   &target) const override;
    // BodyForce: minus the hydrodynamic force and torque of the last step,
    // spread over each particle (non-dimensional).
    dealii::Tensor<1, dim>
    value(const dealii::Point<dim> &x) const override;
    // Cut-cell integration (Indicator = cut cell), for both interfaces.
    bool
    cut_quadrature(const dealii::BoundingBox<dim>       &box,
                   std::vector<dealii::Quadrature<dim>> &rules,
                   std::vector<unsigned int>            &bodies) const override;
    double
    inside_weight() const override;
    dealii::Tensor<1, dim>
    body_target(unsigned int b, const dealii::Point<dim> &x) const override;
    dealii::Tensor<1, dim>
    body_value(unsigned int b, const dealii::Point<dim> &x) const override;

  private:
    /// chi of a particle at signed surface distance d (non-dimensional).
    double
    indicator(double d) const;
    /// chi at x: the largest indicator over the particles.
    double
    chi(const dealii::Point<dim> &x) const;
    /// kernel(cell, fe_values, chi) on every locally owned cell the
    /// particles may touch: once per cut rule (chi = 1 on it) with cut-cell
    /// integration, else once with @p quadrature and chi = the indicator.
    template <typename Kernel>
    void
    integrate_over_particles(const dealii::Quadrature<dim> &quadrature,
                             dealii::UpdateFlags            flags,
                             const Kernel                  &kernel) const;
    /// Non-dimensional copies of the particle state for the flow side.
    void
    update_geometry();
    void
    compute_hydrodynamic_forces(double dt);

    const Parameters                         &prm;
    const Domain<dim>                        &domain;
    NavierStokesSolver<dim>                  &flow;
    dealii::TimerOutput                      &timer;
    std::unique_ptr<dem::ParticleSystem<dim>> system;

    double half_width = 0; ///< half the smoothing width (non-dimensional)
    /// A particle as the flow sees it. With periodic lateral sides a
    /// particle near one of them also has an image disk across it, so that
    /// the forcing, the force memory and the force integrals see the part
    /// of the particle beyond the period; the image's integrals count
    /// toward its owner.
    struct Disk
    {
      unsigned int           owner; ///< index of the particle
      dealii::Point<dim>     centre;
      double                 radius;
      dealii::Tensor<1, dim> velocity;
      double                 spin;
      // Non-dimensional force memory: -F / int chi and -T / int chi |r|^2.
      dealii::Tensor<1, dim> force_density;
      double                 torque_density = 0;
    };
    /// Hydrodynamic force and torque of the last step (SI), by particle id.
    std::map<dem::ParticleId,
             std::pair<dem::Vector<dim>, dem::AngularVector<dim>>>
      memory;
    /// int chi and int chi |r|^2 (non-dimensional), by particle id.
    std::map<dem::ParticleId, std::pair<double, double>> moments;
    std::vector<Disk>                                    disks;
    std::vector<std::pair<std::string, double>>          budget;
  };
} // namespace permeate
