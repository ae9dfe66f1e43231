// The body-fitted particle reference: one disk cut out of the mesh of the
// membrane pore (or the plain channel) scene, its surface moving rigidly,
// u = V + omega e_z x (x - X) imposed strongly (Dirichlet data), and the
// steady Stokes (Fluid solver/Convection = off) or Navier-Stokes (implicit)
// flow around it. It is the reference against which the immersed-boundary
// particles are validated, and it gives the quasi-steady TMP signature of a
// particle at any position in seconds.
//
// Force and torque of the fluid on the particle (SI per unit depth: N/m and
// N m/m) in the volume ("residual") form of FlowIntegrals::
// boundary_force: F.e_x, F.e_y and T = -R(u_h, p_h; w) with the test fields
// w = e_x, e_y and e_z x (x - X) on the particle surface, zero elsewhere.
//
// Motions (Body-fitted particle/Motion):
//   held        V = omega = 0;
//   prescribed  the given V, omega;
//   free        F + F_ext = 0, T + T_ext = 0. Stokes is linear: with the
//               factorised operator, the base problem (the scene's inflow,
//               particle at rest; force F0) and the three unit motions
//               W = e_j (same matrix, only the boundary data change) give
//               the resistance matrix R_ij = F_i(e_j) - F0_i (3x3; symmetric
//               by the reciprocal theorem, checked), and W = -R^-1 (F0 +
//               F_ext); the final field is the solve with W. Navier-Stokes:
//               quasi-Newton on W with the Stokes R as the Jacobian,
//               W <- W - R^-1 (F(W) + F_ext).
// The Stokes resistance matrix is reported for every Stokes solve (SI:
// force per velocity [N s/m^2], force per spin and torque per velocity
// [N s/m], torque per spin [N s]); for the translating cylinder between
// walls, F/(mu U) = -R_xx / mu (Faxen's series, benchmarks.md).
#pragma once

#include <permeate/fluid/fluid_parameters.h>
#include <permeate/geometry/geometry_parameters.h>
#include <permeate/io/output_parameters.h>
#include <permeate/postprocess/flow_diagnostics.h>
#include <permeate/reference/body_fitted_parameters.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <array>
#include <string>

namespace permeate
{
  template <int dim>
  class FieldWriter;

  /// The result of one body-fitted solve, SI.
  /// What the body-fitted reference reads of a scene: its geometry, fluid
  /// and output entries, the particle's diameter (`Particles/Diameter') and
  /// its own subsection `Body-fitted particle'.
  struct BodyFittedScene : GeometryParameters, FluidParameters, OutputParameters
  {
    BodyFittedParameters    body_fitted;
    PostprocessorParameters postprocessing;
    double                  particle_diameter = 0; ///< [m]

    /// The gmsh mesh with the disk at body_fitted.positions[0] cut out
    /// (none when there is no position: the particle-free reference).
    MeshParticles
    mesh_particles() const;
  };

  struct BodyFittedResult
  {
    bool                  has_particle = false;
    double                x = 0, y = 0;         ///< centre [m]
    double                vx = 0, vy = 0;       ///< [m/s]
    double                omega = 0;            ///< [rad/s]
    double                drag = 0, lift = 0;   ///< F_x, F_y [N/m]
    double                torque         = 0;   ///< [N m/m]
    double                force_residual = 0;   ///< |F + F_ext| (free) [N/m]
    std::array<double, 9> resistance;           ///< row-major, NaN: none
    double                resistance_asymmetry; ///< max|R - R^T| / max|R|
    unsigned int          outer_iterations = 0; ///< Navier-Stokes free mode
    NamedValues           diagnostics;          ///< FlowDiagnostics
    unsigned long long    cells = 0, dofs = 0;
    double                wall_time = 0;

    /// The particle's values and then the flow diagnostics, as one list
    /// (for the convergence study).
    NamedValues
    values() const;
  };

  /// Mesh and steady solve of the scene @p prm with the disk at
  /// prm.body_fitted.positions[0] (none: the particle-free reference on a
  /// mesh of the same sizes). Writes the fields to @p fields if given, as
  /// the record of `time' @p field_time (the sweep: the position's index).
  template <int dim>
  BodyFittedResult
  solve_body_fitted_particle(const BodyFittedScene      &prm,
                             MPI_Comm                    comm,
                             dealii::TimerOutput        &timer,
                             dealii::ConditionalOStream &pcout,
                             FieldWriter<dim>           *fields     = nullptr,
                             double                      field_time = 0);

  /// Run mode `body-fitted particle': one mesh and solve per position,
  /// body_fitted.csv (the particle-free values first), run_summary.txt.
  template <int dim>
  void
  run_body_fitted_particle(const BodyFittedScene      &prm,
                           const std::string          &parameter_file,
                           MPI_Comm                    comm,
                           dealii::TimerOutput        &timer,
                           dealii::ConditionalOStream &pcout);
} // namespace permeate
