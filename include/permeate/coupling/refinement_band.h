// A band of refined cells that follows the particles (Mesh/Particle
// refinement region = moving band).
//
// The static mesh (global, pore and corner refinements) is recorded once as
// a list of cell boxes with their levels. The band's target level of an
// active cell K is
//   level(K) = static level at the centre of K + n_p   if dist(X_i, K) <
//              r_i + m for some particle i,
//              static level                             otherwise,
// with n_p = Mesh/Particle refinements and m = Mesh/Particle refinement
// margin. Cells below their target are refined, cells above it coarsened;
// NavierStokesSolver::remesh() transfers the current and old solutions.
//
// Adapting the mesh costs a new factorisation of the flow and forcing
// operators, so it is done only when some particle has moved a fraction f
// (Mesh/Band update fraction) of the margin since the last adaptation, or
// particles entered or left the domain. Between adaptations a particle
// stays inside its band with at least (1 - f) m to spare: the fluid around
// it is always resolved at the band level, and the newly refined cells in
// front of a particle are refined while the flow there is still smooth, so
// interpolating the coarse solution onto them loses little.
#pragma once

#include <permeate/dem/particle_system.h>
#include <permeate/fluid/navier_stokes.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/timer.h>

#include <map>
#include <vector>

namespace permeate
{
  template <int dim>
  class ParticleRefinementBand
  {
  public:
    /// Records the levels of the flow's current (static) mesh.
    ParticleRefinementBand(const GeometryParameters &prm,
                           const Domain<dim>        &domain,
                           NavierStokesSolver<dim>  &flow);

    /// Adapt the mesh to the particles if they have moved far enough since
    /// the last adaptation (always with @p force). Returns whether the mesh
    /// changed. Collective.
    bool
    update(const dem::ParticleSystem<dim> &particles, bool force = false);

    /// How many times the mesh was adapted, for the run summary.
    unsigned int
    n_adaptations() const
    {
      return adaptations;
    }

    /// Checkpoint: the particle positions at the last adaptation and the
    /// count. The static mesh is not stored: a resumed run builds the band
    /// from the scene's static mesh before it loads the checkpoint's mesh.
    void
    save_state(BinaryOut &out) const;
    void
    load_state(BinaryIn &in);

  private:
    /// The static mesh's level at x (non-dimensional): the finest static
    /// cell whose box contains x.
    unsigned int
    static_level(const dealii::Point<dim> &x) const;
    /// The bin of coordinate x along direction d (clamped to the grid).
    int
    bin_index(double x, unsigned int d) const;

    const GeometryParameters &prm;
    const Domain<dim>        &domain;
    NavierStokesSolver<dim>  &flow;

    /// The static mesh, binned on a uniform grid of the domain's box: the
    /// cells overlapping each bin (their boxes and levels).
    struct StaticCell
    {
      dealii::BoundingBox<dim> box;
      unsigned int             level;
    };
    std::vector<StaticCell>                static_cells;
    std::vector<std::vector<unsigned int>> bins;
    dealii::Point<dim>                     lower;
    double                                 bin_size = 1;
    std::array<unsigned int, dim>          n_bins;

    /// Particle positions (non-dimensional) at the last adaptation.
    std::map<dem::ParticleId, dealii::Point<dim>> last_positions;
    unsigned int                                  adaptations = 0;
  };
} // namespace permeate
