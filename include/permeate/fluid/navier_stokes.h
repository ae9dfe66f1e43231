// Taylor-Hood finite element solver for the incompressible Navier-Stokes
// equations on a distributed mesh.
//
// Non-dimensional equations (see core/scaling.h), nu = 1/Re:
//   du/dt + c(u) - nu lap u + grad p = f,   div u = 0,
// with c(u) the convection term treated as the scene asks:
//   implicit       c = (u.grad)u            Newton, full Jacobian
//   semi-implicit  c = (u*.grad)u           Oseen, u* extrapolated
//   explicit       c = (u*.grad)u*          right-hand side only
//   off            c = 0                    Stokes
// and du/dt by BDF1 or BDF2. Weak form, for all (v, q):
//   (du/dt + c(u) - f, v) + nu (grad u, grad v) - (p, div v)
//     - (q, div u) + gamma (div u, div v) = (t_N, v)_outlet
// The viscous term in the gradient ("Laplace") form makes the natural outlet
// condition the do-nothing condition nu du/dn - p n = 0 of the DFG benchmark
// (t_N = 0), which also fixes the pressure level. Every solve is a Newton
// iteration on the residual R(u,p): for the linear treatments a single
// iteration solves the step exactly, and when the Jacobian does not change
// (Stokes, explicit convection) it is assembled and factorised once.
//
// Spaces: Q(k+1)^dim x Q(k) (FESystem), a MappingQ of the velocity degree
// that follows curved manifolds, parallel::distributed::Triangulation,
// Trilinos block vectors; a distributed direct solver (MUMPS via Amesos) or
// FGMRES with a block-triangular Schur complement preconditioner.
//
// This class is the core: the time levels, the BDF step, Newton and the
// steady solve, the boundary data and the mesh changes. Each other job is a
// class of its own (source/fluid/; the internal ones read the core as
// friends, as ASPECT's plugins read the simulator through SimulatorAccess),
// and what a scene does not need is not built (run_summary.txt, `flow
// terms:', lists the terms):
//   space            FlowSpace (flow_space.h: mesh, element, mapping, DoFs)
//   equations        fluid_internal::FlowAssembler (flow_assembler.h: the
//                    global loop, the cell terms fluid_internal::CellTerms
//                    and the boundary terms fluid_internal::BoundaryTerm,
//                    the convection and viscous forms of the solve)
//   immersed bodies  fluid_internal::ImmersedTerms (immersed_terms.h:
//                    Nitsche surface, ghost penalty, inactive DoFs, the
//                    bodies' forces; only with bodies), RigidUnknowns
//                    (rigid_unknowns.h: rows, contacts, elimination)
//   linear solvers   fluid_internal::FlowLinearSolver (flow_linear_solver.h:
//                    DirectFactorization, fluid_internal::BlockSchurSolver,
//                    and fluid_internal::LocalUpdateSolver only with bodies)
//   integrals        FlowIntegrals (flow_integrals.h: forces, errors,
//                    energy)
#pragma once

#include <permeate/core/binary_stream.h>
#include <permeate/core/clock.h>
#include <permeate/fluid/flow_space.h>
#include <permeate/fluid/fluid_parameters.h>
#include <permeate/fluid/immersed_boundary.h>
#include <permeate/fluid/manufactured_solution.h>
#include <permeate/fluid/rigid_unknowns.h>
#include <permeate/fluid/time_derivative.h>
#include <permeate/geometry/domain.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <functional>
#include <map>
#include <memory>

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    class ImmersedTerms;
    template <int dim>
    class LocalUpdateSolver;
    template <int dim>
    class FlowAssembler;
    template <int dim>
    class FlowLinearSolver;
  } // namespace fluid_internal

  /// Counters of the work done, for the run summary and the benchmarks.
  struct SolverStatistics
  {
    unsigned int nonlinear_solves      = 0;
    unsigned int nonlinear_iterations  = 0;
    unsigned int linear_solves         = 0;
    unsigned int linear_iterations     = 0; // iterative solver only
    unsigned int matrix_assemblies     = 0;
    unsigned int preconditioner_builds = 0; // or factorisations
    /// Local-update solves that did not converge and were redone with a
    /// new factorisation of the whole operator.
    unsigned int local_update_fallbacks = 0;
    /// Modified-Newton steps undone because the reused Jacobian made the
    /// iterate worse than the time step's start (redone with a fresh one).
    unsigned int newton_backtracks = 0;
  };

  /// Constants of the immersed-boundary terms (CutFEM, see
  /// source/fluid/nitsche_surface.cc); non-dimensional.
  struct ImmersedParameters
  {
    /// Nitsche penalty gamma_N in gamma_N nu / h: above the constant of
    /// the inverse inequality of the velocity space (deal.II step-85 uses
    /// 5 k (k + 1) for degree k), so that the Nitsche form is coercive on
    /// the ghost-penalty-stabilised space whatever the cut.
    double nitsche_penalty = 30;
    /// Ghost penalty of the velocity (gamma_u) and of the pressure
    /// (gamma_p) on the faces of cut and extension cells. The scene sets
    /// all three from `Particles/Coupling' (ParticleParameters, whose
    /// initialisers are the parameter file's defaults, repeated here).
    double ghost_velocity = 0.3;
    double ghost_pressure = 0.3;
  };

  /// A rigid-body velocity V + omega e_z x (x - X) (non-dimensional), the
  /// Dirichlet data of a body-fitted particle's surface
  /// (BoundaryIds::particle) and the test fields of its force and torque.
  template <int dim>
  struct RigidMotion
  {
    dealii::Point<dim>     centre;
    dealii::Tensor<1, dim> velocity;
    double                 spin = 0;
  };

  template <int dim>
  class FlowIntegrals;

  template <int dim>
  class NavierStokesSolver
  {
  public:
    NavierStokesSolver(const FluidParameters      &prm,
                       const Domain<dim>          &domain,
                       MPI_Comm                    comm,
                       dealii::TimerOutput        &timer,
                       dealii::ConditionalOStream &pcout);

    /// The entries the solver was made from.
    const FluidParameters &
    parameters() const
    {
      return prm;
    }
    ~NavierStokesSolver();
    NavierStokesSolver(const NavierStokesSolver &) = delete;

    /// Coarse mesh plus the initial refinements, then the DoFs.
    void
    setup(unsigned int global_refinements);

    /// The steady solution at the current time (Newton, started from the
    /// current solution; when that does not converge, continuation in the
    /// Reynolds number from the Stokes solution, see
    /// solve_steady_by_continuation()). Returns the number of Newton
    /// iterations.
    unsigned int
    solve_steady();

    /// Start the time stepping from the current solution at the
    /// (non-dimensional) time t0.
    void
    start_time_stepping(double t0);

    /// Advance the solution by the step @p clock has begun (its size in SI,
    /// its BDF coefficients and extrapolation).
    void
    advance(const Clock &clock);

    /// The estimated local error of the step just taken (Clock: Milne's
    /// device on the velocity DoFs), relative to the velocity scale: the
    /// root mean square of c (u^{n+1} - p) over the velocity DoFs divided by
    /// max(rms(u^{n+1}), 1). Zero when the clock has no estimate.
    double
    step_error(const Clock &clock) const;

    /// The solution and its time levels, to redo a rejected step (on the
    /// same mesh).
    struct StepState
    {
      BlockVector  solution, old_solution, older_solution, oldest_solution;
      double       time        = 0;
      unsigned int step_number = 0;
    };
    StepState
    save_step() const;
    void
    restore_step(const StepState &state);

    /// Immersed rigid bodies (nullptr: none). From now on every solve
    /// is on the fluid part of the mesh the geometry describes, with the
    /// bodies' rigid motion imposed on their surfaces and free bodies'
    /// velocities solved for (source/fluid/nitsche_surface.cc). The
    /// geometry is read at each assembly; when its generation() changes,
    /// the operator is rebuilt.
    void
    set_immersed_boundary(const ImmersedBoundary<dim> *ib,
                          const ImmersedParameters    &parameters);

    /// The immersed geometry (nullptr: none).
    const ImmersedBoundary<dim> *
    get_immersed_boundary() const;

    /// Velocity, spin, force and torque of every immersed body after the
    /// last solve (non-dimensional; see ImmersedBodyState); empty without
    /// bodies.
    const std::vector<ImmersedBodyState<dim>> &
    immersed_body_states() const;

    /// Checkpoint (source/fluid/checkpoint.cc): the mesh with the solution
    /// and its two older time levels into @p mesh_file (collective; any
    /// rank count can read it), the time-stepping state into @p state.
    void
    save_checkpoint(const std::string &mesh_file, BinaryOut &state) const;

    /// Replaces mesh, solution and time-stepping state by those of a
    /// checkpoint. The next advance() continues the time stepping; the
    /// operators are rebuilt on first use.
    void
    load_checkpoint(const std::string &mesh_file, BinaryIn &state);

    /// Adaptive refinement by the Kelly indicator of the velocity; the
    /// solution is transferred to the new mesh (steady runs).
    void
    refine_adaptively();

    /// Re-meshing during time stepping: @p mark sets refine and coarsen
    /// flags on locally owned active cells; if any remain after p4est's
    /// 2:1 balance, the mesh is adapted and the current and the two old
    /// solutions (BDF) are transferred to it, and the operators are rebuilt
    /// at their next use. Returns whether the mesh changed. Collective.
    bool
    remesh(const std::function<
           void(dealii::parallel::distributed::Triangulation<dim> &)> &mark);

    /// Body-fitted particle: the rigid motion imposed on
    /// BoundaryIds::particle by the next solve (default: at rest).
    void
    set_particle_motion(const RigidMotion<dim> &m)
    {
      particle_motion = m;
    }
    /// The mesh, the element, the mapping and the DoFs (read-only; the
    /// solver rebuilds the DoFs after every mesh change).
    const FlowSpace<dim> &
    get_space() const
    {
      return space;
    }
    /// The current solution, with ghost entries.
    const BlockVector &
    get_solution() const
    {
      return solution;
    }
    double
    get_time() const
    {
      return time;
    }
    const SolverStatistics &
    statistics() const
    {
      return stats;
    }
    std::string
    description() const;
    /// The terms this solver assembles, by name, in assembly order (the
    /// run summary lists them): the cell terms, the boundary terms the
    /// scene needs and, with immersed bodies, theirs.
    std::vector<std::string>
    term_names() const;

  private:
    void
    setup_dofs();
    void
    make_constraints(dealii::AffineConstraints<double> &c,
                     bool                               homogeneous) const;

    /// Newton iterations from the current solution at the current time and
    /// step coefficients. Returns the number of iterations. When Newton
    /// does not converge (or its residual is not finite) it throws, or,
    /// with @p stop_on_failure false, returns numbers::invalid_unsigned_int
    /// (and gives up early once the residual has grown a factor 1e3 above
    /// its first value).
    unsigned int
    newton(bool stop_on_failure = true);
    /// Before Newton: the boundary data of the current time imposed on the
    /// iterate; with immersed bodies their operator, rigid unknowns and
    /// the DoFs inside them.
    void
    prepare_newton();
    /// After a time step: stops the run (throws) when the velocity has
    /// grown beyond any value a stable run of the scene reaches (see the
    /// definition), instead of writing a blown-up solution.
    void
    check_velocity_bounded() const;
    /// The steady Navier-Stokes solution by continuation in the Reynolds
    /// number: Stokes, then Newton at increasing Re up to the scene's.
    unsigned int
    solve_steady_by_continuation();

    const FluidParameters      &prm;
    const Domain<dim>          &domain;
    MPI_Comm                    comm;
    dealii::TimerOutput        &timer;
    dealii::ConditionalOStream &pcout;

    /// 1 / Re of the scene; larger (a lower Re) only while
    /// solve_steady_by_continuation() works its way up to the scene's Re.
    double nu;
    /// The residual of the last Newton iteration (for messages).
    double last_residual = 0;
    /// check_velocity_bounded(): 1e3 times the largest velocity at the
    /// start of the time stepping (at least the scale U = 1).
    double velocity_limit = 0;
    /// solve_steady_by_continuation() solves the Stokes problem first.
    bool                                       stokes_stage = false;
    std::unique_ptr<ManufacturedSolution<dim>> exact;

    /// Mesh, element, mapping, DoFs.
    FlowSpace<dim> space;

    dealii::AffineConstraints<double> nonzero_constraints, zero_constraints;

    // The direct solver works on one monolithic matrix, the block
    // preconditioner on a block matrix: only the one in use is allocated.
    dealii::TrilinosWrappers::SparseMatrix      monolithic_matrix;
    dealii::TrilinosWrappers::BlockSparseMatrix block_matrix;
    dealii::TrilinosWrappers::BlockSparseMatrix pressure_mass_matrix;
    dealii::TrilinosWrappers::BlockSparseMatrix pressure_laplace_matrix;

    // u^{n}, u^{n-1}, u^{n-2} (the last for the error estimate), ghosted.
    BlockVector solution, old_solution, older_solution, oldest_solution;
    // The BDF2 history level u~ at t^n - dt after a change of the step
    // (include/permeate/core/clock.h), ghosted; FlowAssembler::history_level()
    // is older_solution itself for constant steps.
    BlockVector history_solution;
    bool        interpolated_history = false;
    BlockVector newton_update, system_rhs; // owned

    std::unique_ptr<dealii::TrilinosWrappers::SparsityPattern>
      monolithic_pattern;
    /// The linear solver of the Newton step (source/fluid/
    /// flow_linear_solver.h: direct, iterative or the local update).
    std::unique_ptr<fluid_internal::FlowLinearSolver<dim>> linear_solver;

    // Time discretisation: du/dt ~ (a0 u + a1 u_old + a2 u_older) / dt.
    bool         steady        = true;
    double       time          = 0;
    double       dt            = 0;
    double       bdf_a[3]      = {0, 0, 0};
    unsigned int current_order = 1; ///< BDF order of the current step
    unsigned int step_number   = 0;
    /// u* = extrapolation[0] u^n + extrapolation[1] u^{n-1}.
    double extrapolation[2] = {1, 0};

    // Key of the assembled Jacobian, to reuse it when it cannot change.
    bool matrix_valid = false;
    /// Whether the factorisation (or preconditioner) was built from the
    /// matrix as it is now (an assembly may come without a solve).
    bool   factorization_current = false;
    double matrix_time_coeff     = -1;

    SolverStatistics stats;

    /// What immersed bodies add to the equations (source/fluid/
    /// immersed_terms.h): built by set_immersed_boundary() for a scene with
    /// bodies, nullptr (none of it constructed) for a particle-free one.
    std::unique_ptr<fluid_internal::ImmersedTerms<dim>> immersed;
    /// The free bodies' rigid unknowns, their rows and columns of the
    /// bordered system (empty without free bodies).
    RigidUnknowns<dim> rigid;
    /// The discrete equations (source/fluid/flow_assembler.h).
    std::unique_ptr<fluid_internal::FlowAssembler<dim>> assembler;
    /// Newton wants a fresh Jacobian (the local-update solver's A0).
    bool             jacobian_stale = false;
    RigidMotion<dim> particle_motion; ///< on BoundaryIds::particle

    // The solver's other jobs read its state as friends, as ASPECT's
    // plugins read the simulator through SimulatorAccess
    // (doc/architecture.md, "The flow solver's classes").
    friend class fluid_internal::FlowAssembler<dim>;
    friend class fluid_internal::FlowLinearSolver<dim>;
    friend class fluid_internal::LocalUpdateSolver<dim>;
    friend class FlowIntegrals<dim>;
  };
} // namespace permeate
