// Rigid particles in the Taylor-Hood flow: the coupling of the DEM and the
// flow solver through a sharp (cut-cell) immersed boundary.
//
// One coupled time step n -> n+1 of size dt (doc/coupling.md), as
// FlowRun::advance (source/simulator/flow_run.h) runs it:
//   1. predict_positions: the DEM advances the particles over dt, sub-cycled
//      for the stiff contacts, with the hydrodynamic force and torque of the
//      last solve held; this gives X^{n+1} (to O(dt^2) in the change of the
//      hydrodynamic force) and the mean DEM force over the step (its
//      impulse / dt).                                    [dem::ParticleSystem]
//   2. update_geometry: the cut cells of the particles at X^{n+1}
//      (coupling/cut_cells.h).
//   3. the flow solve on the fluid domain at t^{n+1}, with the no-slip
//      condition on each particle surface (Nitsche) and the free particles'
//      velocity and spin as unknowns of the same system, whose equations
//      are the particles' momentum balance (BDF as the fluid),
//        M (a0 V^{n+1} + a1 V^n + a2 V^{n-1}) / dt = F_h^{n+1} + F_DEM,
//      with F_h the consistent surface flux of the solution. [NavierStokes
//      Solver::advance, fluid/immersed_terms.h]
//   4. correct: the particles take V^{n+1}, omega^{n+1} and F_h^{n+1}.
// Rigidity, pressure and force come from one solve; there is no
// sub-iteration and no explicit added-mass term, so the scheme is stable at
// any density ratio.
// Particles are replicated on every MPI rank (their state is small); the
// flow solve and the surface integrals are distributed, and every rank
// advances the same DEM state, so the result does not depend on the
// partition.
#pragma once

#include <permeate/core/clock.h>
#include <permeate/coupling/cut_cells.h>
#include <permeate/coupling/particle_parameters.h>
#include <permeate/dem/particle_system.h>
#include <permeate/fluid/navier_stokes.h>

#include <deal.II/lac/vector.h>

#include <map>
#include <memory>

namespace permeate
{
  template <int dim>
  class ParticleCoupling
  {
  public:
    ParticleCoupling(const ParticleParameters &prm,
                     const Domain<dim>        &domain,
                     NavierStokesSolver<dim>  &flow,
                     dealii::TimerOutput      &timer);

    /// Step 1: the DEM over the step the clock has begun, with the last
    /// hydrodynamic forces.
    void
    predict_positions(const Clock &clock);

    /// Step 2: the cut-cell geometry at the particles' current positions
    /// (also after every re-meshing). Collective.
    void
    update_geometry(bool mesh_changed = false);

    /// Step 4: velocities, spins and hydrodynamic forces from the flow
    /// solve.
    void
    correct();

    /// From now on the free particles are free. Before (the steady start)
    /// every particle moves with its given initial velocity.
    void
    release();

    /// The DEM state.
    const dem::ParticleSystem<dim> &
    particles() const
    {
      return *system;
    }

    const CutCellGeometry<dim> &
    geometry() const
    {
      return cut_cells;
    }

    /// Per cell: the part covered by particles (for the field output).
    dealii::Vector<float>
    cell_fraction() const;

    /// The particles' kinetic energy sum M |V|^2/2 + I omega^2/2 [J/m].
    double
    kinetic_energy() const;

    /// Header and rows of particles.csv (rank 0 writes).
    void
    write_particles(std::ostream &out, double time_si, bool header) const;

    /// The largest magnitude over the run of each force (hydrodynamic and
    /// each DEM model), for the force budget of the run summary.
    std::vector<std::pair<std::string, double>>
    force_budget() const;

    /// The estimated local error of the particles' velocities in the step
    /// just solved (before correct()): the largest over the free particles
    /// of |c (V^{n+1} - p)| (the surface velocity of the spin included),
    /// with the clock's predictor p and factor c, relative to max(|V^{n+1}|,
    /// U). Zero when the clock has no estimate.
    double
    step_error(const Clock &clock) const;

    /// The largest step the particles allow [s]: a free particle moves at
    /// most @p courant cut-cell sizes per step, and two particles (or a
    /// particle and a wall) approaching each other close at most half
    /// their gap (not below the DEM's contact duration). Infinite without
    /// free particles.
    double
    step_limit(double courant) const;

    /// Checkpoint: the DEM state (dem::ParticleSystem::save_state) and the
    /// coupling's own: whether the particles are released, the last fluid
    /// step, the particles' velocity history of the BDF momentum balance,
    /// the force budget.
    void
    save_state(BinaryOut &out) const;

    /// Restores save_state() into a coupling built from the same scene on
    /// the checkpoint's mesh, and recomputes the cut cells there.
    void
    load_state(BinaryIn &in);

  private:
    /// The contact constraints of free particle @p k with the walls it
    /// overlaps at the end of the DEM's step (fluid/immersed_boundary.h,
    /// ContactConstraint).
    void
    add_wall_contacts(unsigned int k, ImmersedBody<dim> &body) const;
    /// The contact constraints of overlapping particle pairs.
    void
    add_pair_contacts(std::vector<ImmersedBody<dim>> &bodies) const;
    /// Records in @p sealed_by[k] the id of the particle when it overlaps
    /// both walls of pore k (that slit is then closed).
    void
    mark_sealed_pores(const dealii::Point<dim>  &centre,
                      double                     radius,
                      unsigned int               id,
                      std::vector<unsigned int> &sealed_by) const;
    /// Throws (a run-time error naming the cause) when every pore is
    /// closed at constant flux: the flow problem then has no solution.
    void
    check_not_sealed(const std::vector<unsigned int> &sealed_by) const;

    const ParticleParameters                 &prm;
    const Domain<dim>                        &domain;
    NavierStokesSolver<dim>                  &flow;
    dealii::TimerOutput                      &timer;
    std::unique_ptr<dem::ParticleSystem<dim>> system;
    CutCellGeometry<dim>                      cut_cells;
    bool                                      released = false;
    double                                    dt_si    = 0;
    /// The clock's BDF2 history weights of the step (Clock::history()).
    std::array<double, 3> history_weights{{0, 1, 0}};

    /// Velocity and spin of each particle at the three previous time levels
    /// (SI), by id: the BDF history of its momentum balance and the error
    /// estimate's.
    struct History
    {
      dem::Vector<dim>        velocity_old, velocity_older, velocity_oldest;
      dem::AngularVector<dim> spin_old, spin_older, spin_oldest;
    };
    std::map<dem::ParticleId, History>          history;
    std::vector<std::pair<std::string, double>> budget;
  };
} // namespace permeate
