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
#pragma once

#include <permeate/core/parameters.h>
#include <permeate/fluid/manufactured_solution.h>
#include <permeate/geometry/domain.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <memory>

namespace permeate
{
  using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;

  /// Counters of the work done, for the run summary and the benchmarks.
  struct SolverStatistics
  {
    unsigned int nonlinear_solves      = 0;
    unsigned int nonlinear_iterations  = 0;
    unsigned int linear_solves         = 0;
    unsigned int linear_iterations     = 0; // iterative solver only
    unsigned int matrix_assemblies     = 0;
    unsigned int preconditioner_builds = 0; // or factorisations
  };

  /// Integrals of the velocity field (non-dimensional, per unit depth).
  struct EnergyAndDivergence
  {
    double kinetic_energy = 0; ///< 1/2 int |u|^2
    /// 2 nu int eps(u) : eps(u), the physical dissipation (zero for a
    /// rigid motion, unlike nu int grad u : grad u).
    double dissipation   = 0;
    double divergence_l2 = 0; ///< ||div u||_L2 (Taylor-Hood: not zero)
    /// max_i |(psi_i, div u)| / (psi_i, 1) over the pressure basis: the
    /// residual of the discrete mass equation, zero to solver tolerance.
    double weak_divergence_max = 0;
  };

  /// A velocity forcing inside immersed bodies, for
  /// NavierStokesSolver::apply_forcing(): the velocity is driven toward
  /// target(x) with weight g(x) in [0, 1].
  template <int dim>
  class VelocityForcing
  {
  public:
    virtual ~VelocityForcing() = default;
    /// Whether the box (a cell's bounding box, non-dimensional) may meet
    /// the forcing region; cells for which this is false are skipped.
    virtual bool
    touches(const dealii::BoundingBox<dim> &box) const = 0;
    /// g(x), and the target velocity at x (non-dimensional).
    virtual double
    weight(const dealii::Point<dim> &x,
           dealii::Tensor<1, dim>   &target) const = 0;
    /// Exact (cut-cell) integration: rules on the unit cell for the parts
    /// of the cell inside each body, and the bodies' indices; returns false
    /// when the forcing is to be sampled by weight() instead.
    virtual bool
    cut_quadrature(const dealii::BoundingBox<dim>       &box,
                   std::vector<dealii::Quadrature<dim>> &rules,
                   std::vector<unsigned int>            &bodies) const
    {
      (void)box;
      (void)rules;
      (void)bodies;
      return false;
    }
    /// With cut-cell integration: the weight g inside a body and body b's
    /// target velocity at x.
    virtual double
    inside_weight() const
    {
      return 1;
    }
    virtual dealii::Tensor<1, dim>
    body_target(unsigned int b, const dealii::Point<dim> &x) const
    {
      (void)b;
      (void)x;
      return {};
    }
  };

  /// A body force density f(x) (non-dimensional acceleration) added to the
  /// momentum equation's right-hand side; known at the start of a step, so
  /// the flow operator does not change.
  template <int dim>
  class BodyForce
  {
  public:
    virtual ~BodyForce() = default;
    virtual bool
    touches(const dealii::BoundingBox<dim> &box) const = 0;
    virtual dealii::Tensor<1, dim>
    value(const dealii::Point<dim> &x) const = 0;
    /// Exact (cut-cell) integration, as VelocityForcing::cut_quadrature().
    virtual bool
    cut_quadrature(const dealii::BoundingBox<dim>       &box,
                   std::vector<dealii::Quadrature<dim>> &rules,
                   std::vector<unsigned int>            &bodies) const
    {
      (void)box;
      (void)rules;
      (void)bodies;
      return false;
    }
    /// With cut-cell integration: the force density of body b at x.
    virtual dealii::Tensor<1, dim>
    body_value(unsigned int b, const dealii::Point<dim> &x) const
    {
      (void)b;
      (void)x;
      return {};
    }
  };

  template <int dim>
  class NavierStokesSolver
  {
  public:
    NavierStokesSolver(const Parameters           &prm,
                       const Domain<dim>          &domain,
                       MPI_Comm                    comm,
                       dealii::TimerOutput        &timer,
                       dealii::ConditionalOStream &pcout);
    ~NavierStokesSolver();

    /// Coarse mesh plus the initial refinements, then the DoFs.
    void
    setup(unsigned int global_refinements);

    /// The steady solution at the current time (Newton, started from the
    /// current solution). Returns the number of Newton iterations.
    unsigned int
    solve_steady();

    /// Start the time stepping from the current solution at time t0.
    void
    start_time_stepping(double t0, double dt);

    /// Advance the solution by one time step.
    void
    advance();

    /// The fractional direct-forcing step of the immersed-boundary coupling:
    /// replaces the velocity u by the discretely divergence-free L2
    /// projection of u + g (w - u), and adds the pressure that this
    /// projection implies (lambda / dt). Its operator [M B^T; B 0] does not
    /// depend on the bodies' positions: it is factorised once per mesh.
    void
    apply_forcing(const VelocityForcing<dim> &forcing);

    /// An additional body force of the following steps (nullptr: none).
    void
    set_body_force(const BodyForce<dim> *f)
    {
      body_force = f;
    }

    /// The pressure (lambda / dt, pressure block; velocity block zero) that
    /// the last apply_forcing() added, with ghost entries; nullptr before
    /// the first forcing step or after re-meshing.
    const BlockVector *
    get_forcing_pressure() const
    {
      return forcing_pressure.n_blocks() > 0 && forcing_pressure.size() > 0
               ? &forcing_pressure
               : nullptr;
    }

    /// The solution before the last time step, with ghost entries.
    const BlockVector &
    get_old_solution() const
    {
      return old_solution;
    }
    double
    get_time_step() const
    {
      return dt;
    }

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

    /// The force exerted by the fluid on the boundary with id @p id
    /// (non-dimensional), from the residual of the discrete momentum
    /// equation tested with a field that is e_i on that boundary and zero
    /// on all others ("volume" form of the drag and lift, much more accurate
    /// than integrating the traction over the boundary).
    dealii::Tensor<1, dim>
    boundary_force(dealii::types::boundary_id id) const;

    /// L2 errors of velocity and pressure and the H1 semi-norm error of the
    /// velocity against the manufactured solution; zeros without one.
    std::array<double, 3>
    manufactured_errors() const;

    /// The energy budget and the divergence of the current velocity.
    EnergyAndDivergence
    energy_and_divergence() const;

    // Read-only access for postprocessing and output.
    const dealii::DoFHandler<dim> &
    get_dof_handler() const
    {
      return dof_handler;
    }
    const dealii::Mapping<dim> &
    get_mapping() const
    {
      return *mapping;
    }
    const dealii::parallel::distributed::Triangulation<dim> &
    get_triangulation() const
    {
      return triangulation;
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
    unsigned int
    get_step() const
    {
      return step_number;
    }
    double
    viscosity() const
    {
      return nu;
    }
    std::array<dealii::types::global_dof_index, 2>
    n_dofs() const
    {
      return {{n_velocity_dofs, n_pressure_dofs}};
    }
    const SolverStatistics &
    statistics() const
    {
      return stats;
    }
    std::string
    description() const;

  private:
    void
    setup_dofs();
    /// Hanging-node and periodicity constraints (not closed).
    void
    make_mesh_constraints(dealii::AffineConstraints<double> &c) const;
    void
    make_constraints(dealii::AffineConstraints<double> &c,
                     bool                               homogeneous) const;

    /// Assemble -R into system_rhs and, when @p with_matrix, the Jacobian.
    void
    assemble(bool with_matrix);
    /// Solve J du = -R for newton_update. Returns iterations (0: direct).
    unsigned int
    solve_linear_system(bool rebuild_preconditioner);
    /// Newton iterations from the current solution at the current time and
    /// step coefficients. Returns the number of iterations.
    unsigned int
    newton();
    bool
    jacobian_is_constant() const;
    ConvectionTreatment
    effective_convection() const;
    /// -R_K, the cell residual of the momentum and mass equations at the
    /// current solution, and optionally the cell Jacobian and the pressure
    /// matrices of the preconditioner. Shared by the assembly and the force
    /// functional, so that both see the same discrete equations.
    struct ScratchData;
    void
    local_assemble(
      const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
      ScratchData                                                  &scratch,
      dealii::FullMatrix<double> *local_matrix,
      dealii::FullMatrix<double> *local_pressure_mass,
      dealii::FullMatrix<double> *local_pressure_laplace,
      dealii::Vector<double>     &local_rhs) const;

    const Parameters           &prm;
    const Domain<dim>          &domain;
    MPI_Comm                    comm;
    dealii::TimerOutput        &timer;
    dealii::ConditionalOStream &pcout;

    const double                               nu; ///< 1 / Re
    std::unique_ptr<ManufacturedSolution<dim>> exact;

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    std::unique_ptr<dealii::FESystem<dim>>            fe;
    std::unique_ptr<dealii::MappingQ<dim>>            mapping;
    dealii::DoFHandler<dim>                           dof_handler;

    std::vector<dealii::IndexSet>   owned_partitioning, relevant_partitioning;
    dealii::IndexSet                locally_owned_dofs, locally_relevant_dofs;
    dealii::types::global_dof_index n_velocity_dofs = 0, n_pressure_dofs = 0;

    dealii::AffineConstraints<double> nonzero_constraints, zero_constraints;

    // The direct solver works on one monolithic matrix, the block
    // preconditioner on a block matrix: only the one in use is allocated.
    dealii::TrilinosWrappers::SparseMatrix      monolithic_matrix;
    dealii::TrilinosWrappers::BlockSparseMatrix block_matrix;
    dealii::TrilinosWrappers::BlockSparseMatrix pressure_mass_matrix;
    dealii::TrilinosWrappers::BlockSparseMatrix pressure_laplace_matrix;

    BlockVector solution, old_solution, older_solution; // ghosted
    BlockVector forcing_pressure; // ghosted; see get_forcing_pressure()
    BlockVector newton_update, system_rhs; // owned

    dealii::TrilinosWrappers::SparseMatrix                  projection_matrix;
    std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> projection_solver;
    std::unique_ptr<dealii::SolverControl>                  projection_control;
    std::unique_ptr<dealii::TrilinosWrappers::SparsityPattern>
                                                            monolithic_pattern;
    std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> direct_solver;
    std::unique_ptr<dealii::SolverControl>                  direct_control;
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionBase> velocity_amg;
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionILU>
      pressure_mass_ilu;
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG>
      pressure_laplace_amg;

    // Time discretisation: du/dt ~ (a0 u + a1 u_old + a2 u_older) / dt.
    bool         steady        = true;
    double       time          = 0;
    double       dt            = 0;
    double       bdf_a[3]      = {0, 0, 0};
    unsigned int current_order = 1; ///< BDF order of the current step
    unsigned int step_number   = 0;

    // Key of the assembled Jacobian, to reuse it when it cannot change.
    bool   matrix_valid      = false;
    double matrix_time_coeff = -1;

    SolverStatistics      stats;
    const BodyForce<dim> *body_force = nullptr;
  };
} // namespace permeate
