// Parameters of the body-fitted particle reference (subsection `Body-fitted
// particle'; run mode `body-fitted particle', or a convergence study of one
// position): where the disk is cut out of the mesh, how it moves, and the
// sizes of its gmsh mesh. All SI (m, m/s, rad/s, N/m, N m/m).
#pragma once

#include <permeate/core/enum_names.h>
#include <permeate/core/parameter_table.h>
#include <permeate/geometry/geometry_parameters.h>

#include <array>
#include <vector>

namespace permeate
{
  enum class BodyFittedMotion
  {
    held,       ///< V = omega = 0: drag, lift and torque on a fixed disk
    prescribed, ///< the given V and omega
    free        ///< force- and torque-free (with the external load)
  };

  /// `Body-fitted particle/Motion'.
  inline const EnumNames<BodyFittedMotion> &
  enum_names(BodyFittedMotion)
  {
    static const EnumNames<BodyFittedMotion> names{
      {BodyFittedMotion::held, "held"},
      {BodyFittedMotion::prescribed, "prescribed"},
      {BodyFittedMotion::free, "free"}};
    return names;
  }

  /// The mesh sizes (ParticleMeshSizes) are entries of this subsection too.
  struct BodyFittedParameters : ParticleMeshSizes
  {
    /// Particle centres [m]; one mesh and one solve per position.
    std::vector<std::array<double, 2>> positions;
    BodyFittedMotion                   motion = BodyFittedMotion::held;
    std::array<double, 2>              velocity{{0, 0}};       ///< [m/s]
    double                             spin = 0;               ///< [rad/s]
    std::array<double, 2>              external_force{{0, 0}}; ///< [N/m]
    double                             external_torque = 0;    ///< [N m/m]


    /// Also solve the particle-free problem on a mesh with the same sizes,
    /// for the rise of the pressure drops caused by the particle.
    bool particle_free_reference = true;

    /// Navier-Stokes free mode: the outer quasi-Newton iteration on the
    /// particle velocity (Stokes resistance matrix as the Jacobian).
    unsigned int free_max_iterations = 20;
    double       free_tolerance      = 1e-9;

    /// The entries (core/parameter_table.h), from the top level.
    static const ParameterTable<BodyFittedParameters> &
    parameter_table();
  };
} // namespace permeate
