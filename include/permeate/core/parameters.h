// The parameters of a permeate scene, as read from a deal.II parameter file.
//
// All user-facing values are SI (m, s, kg, Pa). Each entry is declared once,
// with its unit and allowed range in its documentation string, in
// source/core/parameters.cc. Checks that involve several entries (a pore
// wider than the channel, a membrane outside the domain, ...) live in
// Parameters::validate(), which runs before any work or output starts.
#pragma once

#include <permeate/coupling/particle_parameters.h>
#include <permeate/reference/body_fitted_parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <string>
#include <vector>

namespace permeate
{
  /// Thrown for input that cannot describe a valid scene. The message names
  /// the entry (subsection/entry) and what is allowed.
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  enum class RunMode
  {
    steady,
    unsteady,
    convergence_study,
    body_fitted_particle ///< reference/body_fitted_particle.h
  };

  enum class GeometryType
  {
    membrane_pore,
    channel,
    cylinder_in_channel
  };

  enum class LateralBoundary
  {
    slip,
    no_slip,
    periodic
  };

  enum class InflowProfile
  {
    uniform,
    parabolic,
    shear ///< u = U (2y/H - 1), lateral walls moving at -U and +U
  };

  enum class ConvectionTreatment
  {
    implicit,      ///< Newton on the full convection term
    semi_implicit, ///< Oseen: extrapolated convecting velocity
    explicit_,     ///< extrapolated, on the right-hand side
    off            ///< Stokes
  };

  enum class LinearSolverType
  {
    direct,
    iterative
  };

  enum class ConvergenceParameter
  {
    refinement,
    degree,
    time_step
  };

  struct Parameters
  {
    unsigned int dimension = 2;

    // Simulation control
    RunMode      run_mode = RunMode::steady;
    std::string  output_directory;
    std::string  progress;                // auto | on | off
    unsigned int checkpoint_interval = 0; // steps; 0: none
    bool         resume              = false;
    /// Hash of every entry except those a resumed run may change
    /// (Resume, Checkpoint interval, Progress, Output directory, End time):
    /// a checkpoint is
    /// only resumed by the scene that wrote it.
    std::string scene_fingerprint;

    // Physical properties
    double fluid_density       = 1000.;
    double kinematic_viscosity = 1e-6;

    // Geometry
    GeometryType    geometry_type = GeometryType::membrane_pore;
    double          length        = 21e-6;
    double          height        = 6e-6;
    double          membrane_position;
    double          membrane_thickness;
    double          pore_width;
    double          pore_centre;
    LateralBoundary lateral_boundary = LateralBoundary::slip;
    double          reference_length = 0; // 0: chosen by the geometry

    // Mesh
    double       coarse_cell_size = 0; // 0: automatic
    unsigned int global_refinements;
    unsigned int corner_refinements;
    double       corner_refinement_radius;
    unsigned int pore_refinements;
    double       pore_refinement_margin;
    unsigned int obstacle_refinements;
    unsigned int particle_refinements;
    double       particle_refinement_margin;
    /// false: the particle refinements are a static region around the
    /// initial particles; true: a band that follows every particle.
    bool         particle_band        = false;
    double       particle_band_update = 0.5; ///< fraction of the margin
    unsigned int adaptive_cycles;
    double       adaptive_refine_fraction;
    double       adaptive_coarsen_fraction;
    unsigned int adaptive_max_cells;

    // Inflow
    InflowProfile inflow_profile = InflowProfile::uniform;
    double        mean_inflow_velocity;
    double        reference_velocity = 0; // 0: the mean inflow velocity
    std::string   inflow_time_dependence; // constant | sine
    double        inflow_period;

    // Fluid solver
    unsigned int        pressure_degree = 1;
    unsigned int        mapping_degree  = 0; // 0: velocity degree
    ConvectionTreatment convection      = ConvectionTreatment::implicit;
    double              grad_div        = 0;
    LinearSolverType    linear_solver   = LinearSolverType::direct;
    std::string         direct_solver_package;
    /// Particles: update the particle-free factorisation locally (FGMRES
    /// with a patch preconditioner) rather than refactorise every step.
    bool         particle_operator_update = true;
    unsigned int particle_patch_layers    = 2;
    double       linear_tolerance;
    unsigned int linear_max_iterations;
    double       nonlinear_tolerance;
    unsigned int nonlinear_max_iterations;
    bool         jacobian_reuse = true;
    /// Directional do-nothing outlet (Outlet backflow stabilization).
    bool         outlet_backflow_stabilization = true;
    std::string  velocity_preconditioner; // auto | AMG | ILU
    unsigned int ilu_fill = 1;

    // Time stepping
    unsigned int bdf_order = 2;
    double       time_step;
    double       end_time;
    bool         start_from_steady_state = true;

    // Output
    unsigned int time_series_interval;
    bool         energy_diagnostics = false;
    unsigned int field_interval;
    std::string  field_format; // vtu | hdf5 | none
    double       corner_probe_distance;

    // Convergence study
    ConvergenceParameter          convergence_parameter;
    unsigned int                  convergence_first;
    unsigned int                  convergence_last;
    std::map<std::string, double> reference_values;

    // Manufactured solution (replaces boundary data and body force)
    std::string manufactured_solution; // none | ...

    // Particles (subsection `Particles'); inactive unless the scene names
    // particles or a feed.
    ParticleParameters particles;

    // The body-fitted particle reference (subsection `Body-fitted
    // particle').
    BodyFittedParameters body_fitted;

    /// Declare every entry, with its documentation, unit and allowed range.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Read the entries from @p prm (after parsing) and run validate().
    void
    parse(dealii::ParameterHandler &prm);

    /// Checks that involve several entries; throws InputError.
    void
    validate() const;

    /// Whether the scene has a membrane with a pore.
    bool
    has_membrane() const
    {
      return geometry_type == GeometryType::membrane_pore;
    }
  };

  /// Names used in the parameter file and in output, for the enums.
  std::string
  to_string(ConvectionTreatment c);
  std::string
  to_string(GeometryType g);
  std::string
  to_string(RunMode m);
} // namespace permeate
