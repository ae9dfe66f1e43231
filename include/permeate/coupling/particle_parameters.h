// Parameters of the particles of a scene (subsection `Particles'): the
// initial particles or the feed, the immersed-boundary coupling, and the DEM
// (force models, material, integrator), all SI. A scene that names no
// particle and no feed constructs no particle code at all.
#pragma once

#include <permeate/dem/parameter_entries.h>
#include <permeate/dem/parameters.h>

#include <array>
#include <string>
#include <vector>

namespace permeate
{
  struct ParticleParameters
  {
    /// Initial particles: x, y, vx, vy [m, m/s].
    std::vector<std::array<double, 4>> initial;
    std::string                        initial_file;
    bool                               fixed      = false;
    bool                               prescribed = false;
    /// Distance [m] from the outlet at which particles are removed; < 0:
    /// one diameter (resolved into dem.feed.outlet_x by Parameters).
    double outlet_removal_distance = -1;

    // The cut-cell immersed boundary (fluid/nitsche_surface.cc).
    double nitsche_penalty        = 30;
    double ghost_penalty_velocity = 0.3;
    double ghost_penalty_pressure = 0.3;
    double extension_factor       = 3;
    /// Extension region = body: every cell inside a body stays active.
    bool   extend_whole_body  = false;
    double ghost_penalty_band = 0; ///< [cells] (CutCellGeometry)

    dem::Parameters dem;

    bool
    active() const
    {
      return !initial.empty() || !initial_file.empty() || dem.feed.enabled;
    }

    /// The entries of `Particles', with those of the DEM's table
    /// (core/parameter_table.h), from the top level.
    static const ParameterTable<ParticleParameters> &
    parameter_table();

    /// Refuses an entry of `Particles' outside the range its documentation
    /// states (InputError naming the entry). The checks against the rest
    /// of the scene (a particle inside the fluid, its size against the
    /// domain, its density against the fluid's) are the scene's
    /// (simulator/parameter_checks.cc).
    void
    validate() const;
  };
} // namespace permeate
