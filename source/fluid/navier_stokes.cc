// Taylor-Hood Navier-Stokes solver; the equations and the choices are
// described in include/permeate/fluid/navier_stokes.h.
#include <permeate/fluid/navier_stokes.h>
#include <permeate/geometry/cell_box.h>

#include "solver_internals.h"

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/distributed/solution_transfer.h>

#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/numerics/error_estimator.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    /// Velocity data on the Dirichlet boundaries, as a (dim+1)-component
    /// function: the inflow profile (uniform, parabolic 6 y (H - y) / H^2,
    /// or shear 2 y / H - 1, also the moving walls' velocity,
    /// scaled by U_in / U, the mean inflow velocity in units of the
    /// velocity scale; 1 unless a reference velocity is set) times the time
    /// factor, or the manufactured solution.
    template <int dim>
    class BoundaryVelocity : public Function<dim>
    {
    public:
      BoundaryVelocity(const FluidParameters           &prm,
                       const Domain<dim>               &domain,
                       const ManufacturedSolution<dim> *exact,
                       const double                     t)
          : Function<dim>(dim + 1, t)
          , prm(prm)
          , domain(domain)
          , exact(exact)
      {
      }

      double
      value(const Point<dim> &p, const unsigned int c) const override
      {
        if (c == dim)
          return 0;
        const double t = this->get_time();
        if (exact)
          return exact->velocity(p, t)[c];
        if (c != 0)
          return 0;
        double factor = prm.mean_inflow_velocity / domain.scaling().velocity;
        if (prm.inflow_time_dependence == "sine")
          factor *= std::sin(2 * numbers::PI * t * domain.scaling().time()
                             / prm.inflow_period);
        if (prm.inflow_profile == InflowProfile::uniform)
          return factor;
        if (prm.inflow_profile == InflowProfile::shear)
          return factor * (2 * p[1] / domain.height - 1);
        const double H = domain.height, y = p[1];
        return factor * 6 * y * (H - y) / (H * H);
      }

    private:
      const FluidParameters           &prm;
      const Domain<dim>               &domain;
      const ManufacturedSolution<dim> *exact;
    };

    /// The manufactured solution as a (dim+1)-component function, for
    /// error norms.
    template <int dim>
    class ExactSolution : public Function<dim>
    {
    public:
      ExactSolution(const ManufacturedSolution<dim> &exact, const double t)
          : Function<dim>(dim + 1, t)
          , exact(exact)
      {
      }
      double
      value(const Point<dim> &p, const unsigned int c) const override
      {
        return c < dim ? exact.velocity(p, this->get_time())[c]
                       : exact.pressure(p, this->get_time());
      }
      Tensor<1, dim>
      gradient(const Point<dim> &p, const unsigned int c) const override
      {
        if (c == dim)
          return Tensor<1, dim>();
        return exact.velocity_gradient(p, this->get_time())[c];
      }

    private:
      const ManufacturedSolution<dim> &exact;
    };

    /// V + omega e_z x (x - X) as a (dim+1)-component function (2D).
    template <int dim>
    class RigidVelocity : public Function<dim>
    {
    public:
      explicit RigidVelocity(const RigidMotion<dim> &m)
          : Function<dim>(dim + 1)
          , m(m)
      {
      }
      double
      value(const Point<dim> &p, const unsigned int c) const override
      {
        if (c >= 2)
          return 0;
        const Tensor<1, dim> r = p - m.centre;
        return m.velocity[c] + (c == 0 ? -m.spin * r[1] : m.spin * r[0]);
      }

    private:
      const RigidMotion<dim> m;
    };

    /// Upper block-triangular preconditioner for the Jacobian
    ///   [ A  B^T ]        P = [ A  B^T ]
    ///   [ B   0  ],           [ 0   S  ],  S = -B A^-1 B^T.
    /// A^-1 is one AMG V-cycle. S^-1 is the Cahouet-Chabard approximation
    ///   S^-1 ~ -(nu + gamma) M_p^-1 - (a0/dt) L_p^-1,
    /// with M_p the pressure mass matrix and L_p the pressure Laplacian
    /// (Dirichlet at the outlet); the second term is absent in steady runs.
    /// Used inside FGMRES, so the inexact inner solves are allowed.
    class BlockSchurPreconditioner : public Subscriptor
    {
    public:
      BlockSchurPreconditioner(
        const TrilinosWrappers::BlockSparseMatrix &jacobian,
        const TrilinosWrappers::PreconditionBase  &velocity_amg,
        const TrilinosWrappers::PreconditionILU   &mass_ilu,
        const TrilinosWrappers::PreconditionAMG   *laplace_amg,
        const double                               viscous_coefficient,
        const double                               time_coefficient)
          : jacobian(jacobian)
          , velocity_amg(velocity_amg)
          , mass_ilu(mass_ilu)
          , laplace_amg(laplace_amg)
          , viscous_coefficient(viscous_coefficient)
          , time_coefficient(time_coefficient)
      {
      }

      void
      vmult(BlockVector &dst, const BlockVector &src) const
      {
        mass_ilu.vmult(dst.block(1), src.block(1));
        dst.block(1) *= -viscous_coefficient;
        if (laplace_amg)
        {
          pressure_tmp.reinit(src.block(1), true);
          laplace_amg->vmult(pressure_tmp, src.block(1));
          dst.block(1).add(-time_coefficient, pressure_tmp);
        }
        velocity_tmp.reinit(src.block(0), true);
        jacobian.block(0, 1).vmult(velocity_tmp, dst.block(1));
        velocity_tmp.sadd(-1., src.block(0));
        velocity_amg.vmult(dst.block(0), velocity_tmp);
      }

    private:
      const TrilinosWrappers::BlockSparseMatrix &jacobian;
      const TrilinosWrappers::PreconditionBase  &velocity_amg;
      const TrilinosWrappers::PreconditionILU   &mass_ilu;
      const TrilinosWrappers::PreconditionAMG   *laplace_amg;
      const double                               viscous_coefficient;
      const double                               time_coefficient;
      mutable TrilinosWrappers::MPI::Vector      velocity_tmp, pressure_tmp;
    };
  } // namespace

  template <int dim>
  NavierStokesSolver<dim>::NavierStokesSolver(const FluidParameters &prm,
                                              const Domain<dim>     &domain,
                                              MPI_Comm               comm,
                                              TimerOutput           &timer,
                                              ConditionalOStream    &pcout)
      : prm(prm)
      , domain(domain)
      , comm(comm)
      , timer(timer)
      , pcout(pcout)
      , nu(1. / domain.scaling().reynolds_number())
      , exact(create_manufactured_solution<dim>(prm.manufactured_solution))
      , triangulation(comm,
                      typename Triangulation<dim>::MeshSmoothing(
                        Triangulation<dim>::smoothing_on_refinement
                        | Triangulation<dim>::smoothing_on_coarsening))
      , dof_handler(triangulation)
  {
  }

  template <int dim>
  NavierStokesSolver<dim>::~NavierStokesSolver()
  {
    dof_handler.clear();
  }

  template <int dim>
  std::string
  NavierStokesSolver<dim>::description() const
  {
    std::ostringstream s;
    s << "Taylor-Hood Q" << fe->degree << "/Q" << fe->degree - 1
      << ", mapping degree " << mapping->get_degree() << ", "
      << triangulation.n_global_active_cells() << " cells, "
      << dof_handler.n_dofs() << " DOFs (velocity " << n_velocity_dofs
      << ", pressure " << n_pressure_dofs << "), "
      << (prm.linear_solver == LinearSolverType::direct
            ? "direct solver " + prm.direct_solver_package
            : std::string("FGMRES + block Schur preconditioner"));
    return s.str();
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::setup(const unsigned int global_refinements)
  {
    TimerOutput::Scope t(timer, "setup");
    const unsigned int k = prm.pressure_degree;
    fe
      = std::make_unique<FESystem<dim>>(FE_Q<dim>(k + 1), dim, FE_Q<dim>(k), 1);
    // Curved boundaries (the cylinder) need a mapping of the velocity
    // degree to keep the element's order; straight-sided meshes are
    // represented exactly by the cheaper bilinear mapping.
    const bool curved = domain.type() == GeometryType::cylinder_in_channel
                        || domain.has_particle();
    mapping = std::make_unique<MappingQ<dim>>(
      prm.mapping_degree != 0 ? prm.mapping_degree : (curved ? k + 1 : 1));

    triangulation.clear();
    domain.create_coarse_mesh(triangulation);
    domain.refine_initial(triangulation, global_refinements);
    setup_dofs();

    BlockVector zero(owned_partitioning, comm);
    nonzero_constraints.distribute(zero);
    solution = zero;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::setup_dofs()
  {
    dof_handler.distribute_dofs(*fe);
    DoFRenumbering::Cuthill_McKee(dof_handler);
    std::vector<unsigned int> block_component(dim + 1, 0);
    block_component[dim] = 1;
    DoFRenumbering::component_wise(dof_handler, block_component);
    const std::vector<types::global_dof_index> dofs_per_block
      = DoFTools::count_dofs_per_fe_block(dof_handler, block_component);
    n_velocity_dofs = dofs_per_block[0];
    n_pressure_dofs = dofs_per_block[1];

    locally_owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant_dofs);
    const auto n_u        = n_velocity_dofs;
    const auto n_total    = n_velocity_dofs + n_pressure_dofs;
    owned_partitioning    = {locally_owned_dofs.get_view(0, n_u),
                             locally_owned_dofs.get_view(n_u, n_total)};
    relevant_partitioning = {locally_relevant_dofs.get_view(0, n_u),
                             locally_relevant_dofs.get_view(n_u, n_total)};

    make_constraints(nonzero_constraints, false);
    make_constraints(zero_constraints, true);

    Table<2, DoFTools::Coupling> coupling(dim + 1, dim + 1);
    for (unsigned int c = 0; c < dim + 1; ++c)
      for (unsigned int d = 0; d < dim + 1; ++d)
        coupling[c][d]
          = (c == dim && d == dim) ? DoFTools::none : DoFTools::always;
    const auto rank = Utilities::MPI::this_mpi_process(comm);

    // The factorisations refer to the matrices: release them first.
    direct_solver.reset();
    patch.reset();
    monolithic_matrix.clear();
    monolithic_pattern.reset();
    block_matrix.clear();
    pressure_mass_matrix.clear();
    pressure_laplace_matrix.clear();
    if (prm.linear_solver == LinearSolverType::direct)
    {
      monolithic_pattern = std::make_unique<TrilinosWrappers::SparsityPattern>(
        locally_owned_dofs, locally_owned_dofs, locally_relevant_dofs, comm);
      DoFTools::make_sparsity_pattern(dof_handler,
                                      coupling,
                                      *monolithic_pattern,
                                      zero_constraints,
                                      false,
                                      rank);
      monolithic_pattern->compress();
      monolithic_matrix.reinit(*monolithic_pattern);
    }
    else
    {
      TrilinosWrappers::BlockSparsityPattern bsp(owned_partitioning,
                                                 owned_partitioning,
                                                 relevant_partitioning,
                                                 comm);
      DoFTools::make_sparsity_pattern(
        dof_handler, coupling, bsp, zero_constraints, false, rank);
      bsp.compress();
      block_matrix.reinit(bsp);

      Table<2, DoFTools::Coupling> pressure_coupling(dim + 1, dim + 1);
      for (unsigned int c = 0; c < dim + 1; ++c)
        for (unsigned int d = 0; d < dim + 1; ++d)
          pressure_coupling[c][d]
            = (c == dim && d == dim) ? DoFTools::always : DoFTools::none;
      TrilinosWrappers::BlockSparsityPattern psp(owned_partitioning,
                                                 owned_partitioning,
                                                 relevant_partitioning,
                                                 comm);
      DoFTools::make_sparsity_pattern(
        dof_handler, pressure_coupling, psp, zero_constraints, false, rank);
      psp.compress();
      pressure_mass_matrix.reinit(psp);
      pressure_laplace_matrix.reinit(psp);
    }

    solution.reinit(owned_partitioning, relevant_partitioning, comm);
    old_solution.reinit(owned_partitioning, relevant_partitioning, comm);
    older_solution.reinit(owned_partitioning, relevant_partitioning, comm);
    newton_update.reinit(owned_partitioning, comm);
    system_rhs.reinit(owned_partitioning, comm);

    matrix_valid = false;
    direct_solver.reset();
    velocity_amg.reset();
    // A new mesh: the immersed operator's DoF data start afresh.
    patch.reset();
    matrix_generation = std::numeric_limits<unsigned long>::max();
    support_points.clear();
    ghost_faces.clear();
    pattern_faces.clear();
    inactive_dofs.clear();
    rigid_schur_valid = false;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::make_mesh_constraints(
    AffineConstraints<double> &c) const
  {
    c.clear();
    c.reinit(locally_relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, c);
    if (domain.parameters().lateral_boundary == LateralBoundary::periodic)
      DoFTools::make_periodicity_constraints(dof_handler,
                                             BoundaryIds::lateral_bottom,
                                             BoundaryIds::lateral_top,
                                             1,
                                             c);
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::make_constraints(AffineConstraints<double> &c,
                                            const bool homogeneous) const
  {
    make_mesh_constraints(c);

    const FEValuesExtractors::Vector velocities(0);
    const ComponentMask velocity_mask = fe->component_mask(velocities);
    const Functions::ZeroFunction<dim> zero(dim + 1);
    const BoundaryVelocity<dim>        data(prm, domain, exact.get(), time);
    const Function<dim>               &g
      = homogeneous ? static_cast<const Function<dim> &>(zero) : data;

    VectorTools::interpolate_boundary_values(
      *mapping, dof_handler, BoundaryIds::inlet, g, c, velocity_mask);
    for (const auto id : {BoundaryIds::membrane, BoundaryIds::obstacle})
      VectorTools::interpolate_boundary_values(
        *mapping, dof_handler, id, zero, c, velocity_mask);
    for (const auto id :
         {BoundaryIds::lateral_bottom, BoundaryIds::lateral_top})
    {
      if (exact)
        VectorTools::interpolate_boundary_values(
          *mapping, dof_handler, id, g, c, velocity_mask);
      else if (domain.parameters().lateral_boundary == LateralBoundary::no_slip)
        // Walls at rest, or moving with the shear profile's -U and +U.
        VectorTools::interpolate_boundary_values(
          *mapping,
          dof_handler,
          id,
          prm.inflow_profile == InflowProfile::shear ? g : zero,
          c,
          velocity_mask);
      else if (domain.parameters().lateral_boundary == LateralBoundary::slip)
        // The lateral sides are the lines y = const: slip means v_y = 0
        // there, with the tangential stress free (natural).
        VectorTools::interpolate_boundary_values(
          *mapping,
          dof_handler,
          id,
          zero,
          c,
          fe->component_mask(FEValuesExtractors::Scalar(1)));
    }
    // A body-fitted particle's surface moves rigidly (at rest by default).
    const RigidVelocity<dim> rigid(particle_motion);
    VectorTools::interpolate_boundary_values(
      *mapping,
      dof_handler,
      BoundaryIds::particle,
      homogeneous ? static_cast<const Function<dim> &>(zero) : rigid,
      c,
      velocity_mask);
    c.close();
  }

  template <int dim>
  ConvectionTreatment
  NavierStokesSolver<dim>::effective_convection() const
  {
    // A steady problem with convection is solved by Newton's method,
    // whatever treatment the time stepping will use (and the first stage
    // of the Reynolds-number continuation without convection).
    if (steady && stokes_stage)
      return ConvectionTreatment::off;
    if (steady && prm.convection != ConvectionTreatment::off)
      return ConvectionTreatment::implicit;
    return prm.convection;
  }

  template <int dim>
  bool
  NavierStokesSolver<dim>::jacobian_is_constant() const
  {
    const ConvectionTreatment c = effective_convection();
    return c == ConvectionTreatment::off || c == ConvectionTreatment::explicit_;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::local_assemble(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    ScratchData                                          &s,
    FullMatrix<double>                                   *local_matrix,
    FullMatrix<double>                                   *local_mass,
    FullMatrix<double>                                   *local_laplace,
    Vector<double>                                       &local_rhs,
    const bool                                            ignore_bodies) const
  {
    local_rhs = 0;
    if (local_matrix)
      *local_matrix = 0;
    if (local_mass)
      *local_mass = 0;
    if (local_laplace)
      *local_laplace = 0;

    const CellLocation location = immersed && !ignore_bodies
                                    ? immersed->location(cell)
                                    : CellLocation::fluid;
    if (location == CellLocation::fluid)
    {
      s.fe_values.reinit(cell);
      assemble_volume_terms(
        s.fe_values, s, local_matrix, local_mass, local_laplace, local_rhs);
    }
    else if (location == CellLocation::cut)
    {
      // Only the fluid part of a cut cell carries the flow equations.
      FEValues<dim> fluid_part(s.fe_values.get_mapping(),
                               s.fe_values.get_fe(),
                               immersed->cut_cell(cell).fluid,
                               s.fe_values.get_update_flags());
      fluid_part.reinit(cell);
      assemble_volume_terms(
        fluid_part, s, local_matrix, local_mass, local_laplace, local_rhs);
    }
    // Extension and inactive cells: no fluid, no volume terms.
    if (cell->at_boundary())
    {
      assemble_outlet_terms(cell, s, local_matrix, local_laplace, local_rhs);
      assemble_outlet_backflow(cell, s, local_matrix, local_rhs);
    }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_volume_terms(
    const FEValues<dim> &fv,
    ScratchData         &s,
    FullMatrix<double>  *local_matrix,
    FullMatrix<double>  *local_mass,
    FullMatrix<double>  *local_laplace,
    Vector<double>      &local_rhs) const
  {
    const FEValuesExtractors::Vector velocities(0);
    const FEValuesExtractors::Scalar pressure(dim);
    const unsigned int               nq = fv.n_quadrature_points;
    const unsigned int               nd = fv.dofs_per_cell;
    s.resize(nq);

    fv[velocities].get_function_values(solution, s.u);
    fv[velocities].get_function_gradients(solution, s.grad_u);
    fv[velocities].get_function_divergences(solution, s.div_u);
    fv[pressure].get_function_values(solution, s.p);
    const ConvectionTreatment conv = effective_convection();
    if (!steady)
    {
      fv[velocities].get_function_values(old_solution, s.u_old);
      fv[velocities].get_function_values(older_solution, s.u_older);
      if (conv == ConvectionTreatment::explicit_)
      {
        fv[velocities].get_function_gradients(old_solution, s.grad_u_old);
        fv[velocities].get_function_gradients(older_solution, s.grad_u_older);
      }
    }
    // Extrapolation of the convecting velocity u* to the new time level:
    // second order (2 u^n - u^{n-1}) for BDF2, first order (u^n) for BDF1.
    const double e0 = current_order == 2 ? 2. : 1.;
    const double e1 = current_order == 2 ? -1. : 0.;
    const double a0 = steady ? 0. : bdf_a[0] / dt;

    // The Taylor-Hood element is primitive: every shape function has one
    // non-zero component, component[i], with scalar value phi[i] and
    // gradient grad_phi[i]. Working with these skips the many zero
    // products of the vector-valued form.
    const std::vector<unsigned int> &component = s.component;
    const bool implicit_jacobian = conv == ConvectionTreatment::implicit;
    const bool advective_jacobian
      = implicit_jacobian || conv == ConvectionTreatment::semi_implicit;
    const double gamma  = prm.grad_div;
    const bool   stress = stress_form();

    for (unsigned int q = 0; q < nq; ++q)
    {
      const double JxW = fv.JxW(q);
      for (unsigned int i = 0; i < nd; ++i)
      {
        s.phi[i]      = fv.shape_value(i, q);
        s.grad_phi[i] = fv.shape_grad(i, q);
      }

      // Momentum residual terms tested with phi_u, apart from the
      // viscous, pressure and grad-div terms.
      Tensor<1, dim> r;
      Tensor<1, dim> u_star;
      if (!steady)
      {
        r += (bdf_a[0] * s.u[q] + bdf_a[1] * s.u_old[q]
              + bdf_a[2] * s.u_older[q])
             / dt;
        u_star = e0 * s.u_old[q] + e1 * s.u_older[q];
      }
      // The convecting velocity of the (linearised) advection operator.
      const Tensor<1, dim> w
        = conv == ConvectionTreatment::semi_implicit && !steady ? u_star
                                                                : s.u[q];
      switch (conv)
      {
        case ConvectionTreatment::implicit:
        case ConvectionTreatment::semi_implicit:
          r += s.grad_u[q] * w;
          break;
        case ConvectionTreatment::explicit_:
          r += (e0 * s.grad_u_old[q] + e1 * s.grad_u_older[q]) * u_star;
          break;
        case ConvectionTreatment::off:
          break;
      }
      if (exact)
        r -= exact->body_force(fv.quadrature_point(q),
                               time,
                               nu,
                               conv != ConvectionTreatment::off);

      // Viscous flux tested with grad phi_i: nu grad u (gradient form) or
      // nu (grad u + grad u^T) (stress form, 2 nu eps(u) : eps(v)).
      const Tensor<2, dim> viscous_flux
        = stress ? nu * (s.grad_u[q] + transpose(s.grad_u[q]))
                 : nu * s.grad_u[q];
      const double gd = gamma * s.div_u[q] - s.p[q];
      for (unsigned int i = 0; i < nd; ++i)
      {
        const unsigned int ci = component[i];
        if (ci < dim)
          local_rhs(i) -= (r[ci] * s.phi[i] + viscous_flux[ci] * s.grad_phi[i]
                           + gd * s.grad_phi[i][ci])
                          * JxW;
        else
          local_rhs(i) += s.phi[i] * s.div_u[q] * JxW;

        if (local_matrix)
        {
          for (unsigned int j = 0; j < nd; ++j)
          {
            const unsigned int cj = component[j];
            double             a  = 0;
            if (ci < dim)
            {
              if (cj < dim)
              {
                a = gamma * s.grad_phi[i][ci] * s.grad_phi[j][cj];
                if (stress)
                  a += nu * s.grad_phi[j][ci] * s.grad_phi[i][cj];
                if (ci == cj)
                {
                  a += nu * (s.grad_phi[i] * s.grad_phi[j])
                       + a0 * s.phi[i] * s.phi[j];
                  if (advective_jacobian)
                    a += s.phi[i] * (w * s.grad_phi[j]);
                }
                if (implicit_jacobian)
                  a += s.grad_u[q][ci][cj] * s.phi[j] * s.phi[i];
              }
              else
                a = -s.grad_phi[i][ci] * s.phi[j];
            }
            else if (cj < dim)
              a = -s.phi[i] * s.grad_phi[j][cj];
            else
              continue;
            (*local_matrix)(i, j) += a * JxW;
          }
        }
        if (ci == dim && (local_mass || local_laplace))
          for (unsigned int j = 0; j < nd; ++j)
            if (component[j] == dim)
            {
              if (local_mass)
                (*local_mass)(i, j) += s.phi[i] * s.phi[j] * JxW;
              if (local_laplace)
                (*local_laplace)(i, j) += s.grad_phi[i] * s.grad_phi[j] * JxW;
            }
      }
    }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_outlet_backflow(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    ScratchData                                          &s,
    FullMatrix<double>                                   *local_matrix,
    Vector<double>                                       &local_rhs) const
  {
    // Backflow stabilisation of the do-nothing outlet (the "directional
    // do-nothing" condition of Braack & Mucha 2014, J. Comput. Math.
    // 32:507; Bruneau & Fabrie 1996): on the outlet
    //   nu du/dn - p n = 1/2 (u.n)_- u,   (u.n)_- = min(u.n, 0),
    // i.e. the residual gets -1/2 int_out (u.n)_- u.v ds. Why: tested with
    // v = u, the convection term contributes 1/2 int_out (u.n) |u|^2 ds to
    // the energy balance; where fluid enters through the outlet (u.n < 0)
    // that is energy flowing in without bound, and a jet whose
    // recirculation reaches the outlet blows up (the pore scene at Re = 50
    // on the coarse mesh: inflow of -160 m/s at the outlet and a diverging
    // Newton iteration within 100 steps). With the term the outlet adds
    // 1/2 int_out (u.n)_+ |u|^2 ds >= 0: energy only leaves. Where the
    // flow leaves (u.n >= 0) the term is zero, and the condition is the
    // do-nothing one as before (at Re = 1 nothing changes). The convecting
    // velocity w in (w.n)_- follows the scene's convection treatment
    // (Newton: u, linearised exactly; semi-implicit: u*; explicit: u* on
    // the right-hand side with u*), so that the steady states of all
    // treatments solve the same equations.
    const ConvectionTreatment conv = effective_convection();
    if (conv == ConvectionTreatment::off || exact
        || !prm.outlet_backflow_stabilization)
      return;
    const FEValuesExtractors::Vector velocities(0);
    const unsigned int               nd   = s.fe_values.dofs_per_cell;
    const double                     beta = 0.5;
    const double                     e0   = current_order == 2 ? 2. : 1.;
    const double                     e1   = current_order == 2 ? -1. : 0.;
    const bool extrapolate = !steady && conv != ConvectionTreatment::implicit;
    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary()
          && cell->face(f)->boundary_id() == BoundaryIds::outlet)
      {
        auto &ff = s.fe_face_values;
        ff.reinit(cell, f);
        const unsigned int          nq = ff.n_quadrature_points;
        std::vector<Tensor<1, dim>> u(nq), u_old(nq), u_older(nq);
        ff[velocities].get_function_values(solution, u);
        if (extrapolate)
        {
          ff[velocities].get_function_values(old_solution, u_old);
          ff[velocities].get_function_values(older_solution, u_older);
        }
        for (unsigned int q = 0; q < nq; ++q)
        {
          const Tensor<1, dim> &n = ff.normal_vector(q);
          const Tensor<1, dim>  w
            = extrapolate ? e0 * u_old[q] + e1 * u_older[q] : u[q];
          const double wn = w * n;
          if (wn >= 0)
            continue;
          // The stabilised velocity: u (implicit, semi-implicit) or u*.
          const Tensor<1, dim> v
            = conv == ConvectionTreatment::explicit_ && !steady ? w : u[q];
          const double JxW = ff.JxW(q);
          for (unsigned int i = 0; i < nd; ++i)
          {
            const unsigned int ci = s.component[i];
            if (ci >= dim)
              continue;
            const double phi_i = ff.shape_value(i, q);
            local_rhs(i) += beta * wn * v[ci] * phi_i * JxW;
            if (!local_matrix || conv == ConvectionTreatment::explicit_)
              continue;
            for (unsigned int j = 0; j < nd; ++j)
            {
              const unsigned int cj = s.component[j];
              if (cj >= dim)
                continue;
              const double phi_j = ff.shape_value(j, q);
              // d/du_j of -beta (w.n) u.phi_i; for Newton also of w = u.
              double a = ci == cj ? wn * phi_j : 0.;
              if (conv == ConvectionTreatment::implicit)
                a += phi_j * n[cj] * u[q][ci];
              (*local_matrix)(i, j) -= beta * a * phi_i * JxW;
            }
          }
        }
      }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble_outlet_terms(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    ScratchData                                          &s,
    FullMatrix<double>                                   *local_matrix,
    FullMatrix<double>                                   *local_laplace,
    Vector<double>                                       &local_rhs) const
  {
    // Outlet faces: the traction of the manufactured solution; in the
    // stress form the term -nu int (grad u)^T n . v, which makes the
    // natural condition the gradient form's do-nothing condition
    // nu du/dn - p n = 0 again (2 nu eps(u) n - nu (grad u)^T n = nu grad u
    // n), so that both forms describe the same outflow; and the Dirichlet
    // condition of the pressure Laplacian of the preconditioner (the
    // do-nothing outlet fixes the pressure there), by a penalty.
    const bool stress = stress_form();
    if (!exact && !local_laplace && !stress)
      return;
    const FEValuesExtractors::Vector velocities(0);
    const FEValuesExtractors::Scalar pressure(dim);
    const unsigned int               nd = s.fe_values.dofs_per_cell;
    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary()
          && cell->face(f)->boundary_id() == BoundaryIds::outlet)
      {
        auto &ff = s.fe_face_values;
        ff.reinit(cell, f);
        if (stress)
          ff[velocities].get_function_gradients(solution, s.face_grad_u);
        const double penalty = 10. / cell->diameter();
        for (unsigned int q = 0; q < ff.n_quadrature_points; ++q)
        {
          const Tensor<1, dim> &n = ff.normal_vector(q);
          Tensor<1, dim>        traction;
          if (exact)
          {
            const auto &x = ff.quadrature_point(q);
            traction      = nu * (exact->velocity_gradient(x, time) * n)
                       - exact->pressure(x, time) * n;
          }
          if (stress)
            // -R gets + nu (grad u)^T n . v.
            traction += nu * (transpose(s.face_grad_u[q]) * n);
          for (unsigned int i = 0; i < nd; ++i)
          {
            const unsigned int ci = s.component[i];
            if (ci < dim)
            {
              const double phi_i = ff.shape_value(i, q);
              local_rhs(i) += traction[ci] * phi_i * ff.JxW(q);
              if (stress && local_matrix)
                for (unsigned int j = 0; j < nd; ++j)
                  if (s.component[j] < dim)
                    (*local_matrix)(i, j) -= nu * ff.shape_grad(j, q)[ci]
                                             * n[s.component[j]] * phi_i
                                             * ff.JxW(q);
            }
            if (local_laplace)
              for (unsigned int j = 0; j < nd; ++j)
                (*local_laplace)(i, j) += penalty * ff[pressure].value(i, q)
                                          * ff[pressure].value(j, q)
                                          * ff.JxW(q);
          }
        }
      }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::assemble(const bool with_matrix)
  {
    if (immersed && prm.particle_operator_update)
    {
      assemble_with_local_update(with_matrix);
      return;
    }
    if (with_matrix)
      factorization_current = false;
    TimerOutput::Scope t(timer,
                         with_matrix ? "assembly (matrix + rhs)"
                                     : "assembly (rhs)");
    const bool         direct  = prm.linear_solver == LinearSolverType::direct;
    const bool         precond = with_matrix && !direct;
    const bool         laplace = precond && !steady;
    if (with_matrix)
    {
      if (direct)
        monolithic_matrix = 0;
      else
      {
        block_matrix            = 0;
        pressure_mass_matrix    = 0;
        pressure_laplace_matrix = 0;
      }
    }
    system_rhs = 0;
    if (immersed)
      start_rigid_assembly(with_matrix);

    ScratchData        scratch(*mapping, *fe);
    const unsigned int nd = fe->n_dofs_per_cell();
    FullMatrix<double> local_matrix(nd, nd), local_mass(nd, nd),
      local_laplace(nd, nd);
    Vector<double>                       local_rhs(nd);
    std::vector<types::global_dof_index> indices(nd);

    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const CellLocation location
          = immersed ? immersed->location(cell) : CellLocation::fluid;
        if (location == CellLocation::inactive
            || location == CellLocation::extension)
          continue;
        local_assemble(cell,
                       scratch,
                       with_matrix ? &local_matrix : nullptr,
                       precond ? &local_mass : nullptr,
                       laplace ? &local_laplace : nullptr,
                       local_rhs);
        cell->get_dof_indices(indices);
        if (location == CellLocation::cut)
          assemble_immersed_surface(cell,
                                    immersed->cut_cell(cell),
                                    indices,
                                    with_matrix ? &local_matrix : nullptr,
                                    local_rhs);
        zero_constraints.distribute_local_to_global(local_rhs,
                                                    indices,
                                                    system_rhs);
        if (with_matrix)
        {
          if (direct)
            zero_constraints.distribute_local_to_global(local_matrix,
                                                        indices,
                                                        monolithic_matrix);
          else
          {
            zero_constraints.distribute_local_to_global(local_matrix,
                                                        indices,
                                                        block_matrix);
            zero_constraints.distribute_local_to_global(local_mass,
                                                        indices,
                                                        pressure_mass_matrix);
            if (laplace)
              zero_constraints.distribute_local_to_global(
                local_laplace, indices, pressure_laplace_matrix);
          }
        }
      }
    if (immersed)
    {
      assemble_ghost_penalty(with_matrix ? &monolithic_matrix : nullptr);
      // DoFs no equation reaches: identity rows (their residual is zero).
      if (with_matrix)
        for (const auto i : inactive_dofs)
          monolithic_matrix.add(i, i, 1.);
    }
    system_rhs.compress(VectorOperation::add);
    if (immersed)
      finish_rigid_rows(with_matrix);
    if (with_matrix)
    {
      if (direct)
        monolithic_matrix.compress(VectorOperation::add);
      else
      {
        block_matrix.compress(VectorOperation::add);
        pressure_mass_matrix.compress(VectorOperation::add);
        if (laplace)
          pressure_laplace_matrix.compress(VectorOperation::add);
      }
      ++stats.matrix_assemblies;
    }
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::update_immersed_operator()
  {
    // A new geometry: new inactive DoFs and ghost faces, and with them
    // (when they changed) a new sparsity pattern.
    if (!immersed || immersed->generation() == matrix_generation)
      return;
    TimerOutput::Scope t(timer, "immersed geometry");
    const auto         old_inactive = inactive_dofs;
    mark_inactive_dofs();
    const bool faces_changed = find_ghost_faces();
    const bool dofs_changed
      = Utilities::MPI::logical_or(old_inactive != inactive_dofs, comm);
    // The local-update solver keeps the particle-free pattern of A0.
    if (!prm.particle_operator_update
        && (faces_changed || dofs_changed || !monolithic_pattern))
      make_monolithic_pattern();
    matrix_generation = immersed->generation();
    matrix_valid      = false;
  }

  template <int dim>
  unsigned int
  NavierStokesSolver<dim>::solve_linear_system(const bool rebuild)
  {
    TimerOutput::Scope t(timer, "linear solve");
    ++stats.linear_solves;
    if (immersed && prm.particle_operator_update)
      return solve_with_local_update();
    if (prm.linear_solver == LinearSolverType::direct)
    {
      if (rebuild || !direct_solver || !factorization_current)
      {
        factorization_current = true;
        direct_control        = std::make_unique<SolverControl>(1, 0);
        direct_solver = std::make_unique<TrilinosWrappers::SolverDirect>(
          *direct_control,
          TrilinosWrappers::SolverDirect::AdditionalData(
            false, prm.direct_solver_package));
        direct_solver->initialize(monolithic_matrix);
        ++stats.preconditioner_builds;
        rigid_schur_valid = false;
      }
      // The direct solver sees one vector in the numbering of the DoF
      // handler: block 0 is [0, n_u), block 1 is [n_u, n_u + n_p).
      TrilinosWrappers::MPI::Vector b(locally_owned_dofs, comm),
        x(locally_owned_dofs, comm);
      for (const auto i : owned_partitioning[0])
        b[i] = system_rhs.block(0)[i];
      for (const auto i : owned_partitioning[1])
        b[n_velocity_dofs + i] = system_rhs.block(1)[i];
      b.compress(VectorOperation::insert);
      direct_solver->solve(x, b);
      if (!rigid_solution.empty())
        eliminate_rigid_unknowns(x);
      for (const auto i : owned_partitioning[0])
        newton_update.block(0)[i] = x[i];
      for (const auto i : owned_partitioning[1])
        newton_update.block(1)[i] = x[n_velocity_dofs + i];
      newton_update.compress(VectorOperation::insert);
      zero_constraints.distribute(newton_update);
      return 0;
    }

    if (rebuild || !velocity_amg || !factorization_current)
    {
      factorization_current = true;
      TimerOutput::Scope             t2(timer, "preconditioner setup");
      std::vector<std::vector<bool>> constant_modes;
      DoFTools::extract_constant_modes(dof_handler,
                                       fe->component_mask(
                                         FEValuesExtractors::Vector(0)),
                                       constant_modes);
      TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
      amg_data.constant_modes        = constant_modes;
      amg_data.elliptic              = jacobian_is_constant();
      amg_data.higher_order_elements = true;
      amg_data.smoother_sweeps       = 2;
      amg_data.aggregation_threshold = 0.02;
      // AMG suits the (symmetric, elliptic) velocity block of Stokes or
      // explicit convection; the non-symmetric Newton/Oseen block, in
      // particular with grad-div, defeats ML's smoothers (measured: see
      // doc/fluid.md), and an incomplete LU factorisation is the robust
      // choice there for 2D problems.
      const bool use_ilu
        = prm.velocity_preconditioner == "ILU"
          || (prm.velocity_preconditioner == "auto" && !jacobian_is_constant());
      if (use_ilu)
      {
        auto ilu = std::make_unique<TrilinosWrappers::PreconditionILU>();
        ilu->initialize(block_matrix.block(0, 0),
                        TrilinosWrappers::PreconditionILU::AdditionalData(
                          prm.ilu_fill));
        velocity_amg = std::move(ilu);
      }
      else
      {
        auto amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
        amg->initialize(block_matrix.block(0, 0), amg_data);
        velocity_amg = std::move(amg);
      }
      pressure_mass_ilu = std::make_unique<TrilinosWrappers::PreconditionILU>();
      pressure_mass_ilu->initialize(pressure_mass_matrix.block(1, 1));
      if (!steady)
      {
        TrilinosWrappers::PreconditionAMG::AdditionalData lp_data;
        lp_data.elliptic = true;
        pressure_laplace_amg
          = std::make_unique<TrilinosWrappers::PreconditionAMG>();
        pressure_laplace_amg->initialize(pressure_laplace_matrix.block(1, 1),
                                         lp_data);
      }
      else
        pressure_laplace_amg.reset();
      ++stats.preconditioner_builds;
    }
    const BlockSchurPreconditioner preconditioner(block_matrix,
                                                  *velocity_amg,
                                                  *pressure_mass_ilu,
                                                  pressure_laplace_amg.get(),
                                                  nu + prm.grad_div,
                                                  steady ? 0. : bdf_a[0] / dt);
    SolverControl                  control(prm.linear_max_iterations,
                          prm.linear_tolerance * system_rhs.l2_norm(),
                          false,
                          false);
    SolverFGMRES<BlockVector>      solver(
      control, SolverFGMRES<BlockVector>::AdditionalData(100));
    newton_update = 0;
    try
    {
      solver.solve(block_matrix, newton_update, system_rhs, preconditioner);
    }
    catch (const SolverControl::NoConvergence &e)
    {
      std::ostringstream s;
      s << "the linear solver (FGMRES) did not converge in " << e.last_step
        << " iterations (residual " << e.last_residual
        << "); raise `Fluid solver/Linear max iterations' or use "
           "`Linear solver = direct'";
      throw std::runtime_error(s.str());
    }
    zero_constraints.distribute(newton_update);
    stats.linear_iterations += control.last_step();
    return control.last_step();
  }

  template <int dim>
  unsigned int
  NavierStokesSolver<dim>::newton(const bool stop_on_failure)
  {
    ++stats.nonlinear_solves;
    {
      // Impose the boundary data of the current time on the iterate, so
      // that all updates satisfy homogeneous constraints.
      BlockVector owned(owned_partitioning, comm);
      owned = solution;
      nonzero_constraints.distribute(owned);
      solution = owned;
    }
    if (immersed)
    {
      update_immersed_operator();
      init_rigid_unknowns();
      set_inactive_dofs_to_rigid_motion();
    }
    const double time_coefficient = steady ? 0. : bdf_a[0] / dt;
    // With implicit convection the problem is nonlinear; otherwise one
    // iteration solves it (to the accuracy of the linear solver).
    const bool nonlinear
      = effective_convection() == ConvectionTreatment::implicit;
    // Modified Newton: with `Jacobian reuse', the factorised (or
    // preconditioned) Jacobian of an earlier iteration -- or time step --
    // is kept while the residual falls by at least a factor 4 per
    // iteration; a slower reduction rebuilds it. At the low Reynolds
    // numbers of microfiltration this replaces most factorisations by
    // back-substitutions.
    const bool may_reuse = nonlinear && prm.jacobian_reuse;
    double     residual  = 0;
    double     previous  = std::numeric_limits<double>::max();
    double     first     = 0;
    for (unsigned int it = 0; it <= prm.nonlinear_max_iterations; ++it)
    {
      const bool time_coefficient_changed
        = std::abs(matrix_time_coeff - time_coefficient)
          > 1e-14 * std::abs(time_coefficient);
      bool rebuild = !matrix_valid || time_coefficient_changed
                     || (!jacobian_is_constant() && !may_reuse);
      if (!jacobian_is_constant() && !may_reuse)
        jacobian_stale = true;
      assemble(rebuild);
      if (rebuild)
      {
        matrix_valid      = true;
        matrix_time_coeff = time_coefficient;
      }
      residual = system_rhs.l2_norm();
      for (const double r : rigid_residual)
        residual = std::sqrt(residual * residual + r * r);
      if (it == 0)
        first = residual;
      last_residual = residual;
      if (!stop_on_failure
          && (!std::isfinite(residual) || residual > 1e3 * first))
        return numbers::invalid_unsigned_int;
      if (!std::isfinite(residual))
      {
        std::ostringstream s;
        s << std::setprecision(10)
          << "the flow residual is not finite (NaN or Inf) at t = "
          << time * domain.scaling().time()
          << " s; reduce `Time stepping/Time step' or use implicit "
             "convection";
        throw std::runtime_error(s.str());
      }
      if (nonlinear && residual < prm.nonlinear_tolerance)
      {
        stats.nonlinear_iterations += it;
        compute_body_states();
        return it;
      }
      if (it == prm.nonlinear_max_iterations)
        break;
      if (may_reuse && !rebuild && it > 0 && residual > 0.25 * previous)
      {
        jacobian_stale = true;
        assemble(true);
        rebuild = true;
      }
      previous = residual;
      solve_linear_system(rebuild);
      BlockVector owned(owned_partitioning, comm);
      owned = solution;
      owned.add(1., newton_update);
      solution = owned;
      for (unsigned int k = 0; k < rigid_update.size(); ++k)
        rigid_solution[k] += rigid_update[k];
      if (!nonlinear)
      {
        stats.nonlinear_iterations += 1;
        compute_body_states();
        return 1;
      }
    }
    if (!stop_on_failure)
      return numbers::invalid_unsigned_int;
    std::ostringstream s;
    s << "Newton's method did not converge in " << prm.nonlinear_max_iterations
      << " iterations (residual " << residual << " > "
      << prm.nonlinear_tolerance
      << "); raise `Fluid solver/Nonlinear max iterations' or reduce the "
         "time step";
    throw std::runtime_error(s.str());
  }

  template <int dim>
  unsigned int
  NavierStokesSolver<dim>::solve_steady()
  {
    steady = true;
    make_constraints(nonzero_constraints, false);
    if (effective_convection() != ConvectionTreatment::implicit)
      return newton();
    // Newton from the current solution (u = 0 with the boundary data, or
    // the last solution): enough at the low Reynolds numbers of
    // microfiltration. When it does not converge, the continuation below.
    const BlockVector         start       = solution;
    const std::vector<double> rigid_start = rigid_solution;
    const unsigned int        it          = newton(false);
    if (it != numbers::invalid_unsigned_int)
      return it;
    solution       = start;
    rigid_solution = rigid_start;
    return solve_steady_by_continuation();
  }

  template <int dim>
  unsigned int
  NavierStokesSolver<dim>::solve_steady_by_continuation()
  {
    // Continuation in the Reynolds number (natural-parameter continuation,
    // e.g. Keller 1977; Elman, Silvester & Wathen 2014, section 8.4):
    // the steady equations
    //   (u.grad) u - (1/Re) lap u + grad p = 0,  div u = 0
    // are solved at a sequence Re_1 < Re_2 < ... < Re_N = Re, each by
    // Newton's method started from the solution at the previous Re. Newton
    // converges quadratically only from close enough to the solution, and
    // the distance grows with Re (at Re = 0 the problem is the linear
    // Stokes problem, solved exactly in one step); the solution branch
    // u(Re) is smooth where the Jacobian is regular, so a small enough
    // step in Re always gives Newton a start inside its basin. Here: the
    // Stokes solution, then Re_1 = min(1, Re), and Re_{k+1} = f Re_k
    // (capped at the scene's Re), with f = 2 at first, squared (up to 16)
    // after a step that converged in at most 5 iterations; a step that
    // does not converge is repeated from the last solution with f
    // replaced by sqrt(f). Below f = 1.01 the steady problem is taken to
    // have no solution reachable from Stokes on this mesh (a turning point
    // of the branch, or an under-resolved flow), and the run stops; so it
    // does, naming the tolerance, when already the first step (Re <= 1)
    // fails.
    const double       nu_scene = nu;
    const double       re_scene = 1. / nu_scene;
    unsigned int       total    = 0;
    std::ostringstream log;
    log << std::setprecision(4);

    stokes_stage = true;
    matrix_valid = false;
    total += newton();
    stokes_stage = false;
    log << "Stokes";

    double re     = 0; // the Re of the current solution (Stokes: 0)
    double factor = 2;
    double next   = std::min(1., re_scene);
    while (re < re_scene)
    {
      const BlockVector         last       = solution;
      const std::vector<double> rigid_last = rigid_solution;

      nu                    = 1. / next;
      matrix_valid          = false; // the Jacobian depends on nu
      jacobian_stale        = true;
      const unsigned int it = newton(false);
      if (it != numbers::invalid_unsigned_int)
      {
        total += it;
        re = next;
        log << ", " << re;
        if (it <= 5)
          factor = std::min(factor * factor, 16.);
        next = std::min(re_scene, re * factor);
        continue;
      }
      // No convergence: back to the last solution, a smaller step.
      log << ", " << next << " (no convergence)";
      solution       = last;
      rigid_solution = rigid_last;
      nu             = nu_scene;
      matrix_valid   = false;
      jacobian_stale = true;
      if (re == 0)
      {
        // Not even the first step from the Stokes solution, at Re <= 1
        // where convection is a small perturbation: the cause is not the
        // Reynolds number (e.g. a residual that stagnates above the
        // tolerance at round-off), and smaller steps would not help.
        std::ostringstream s;
        s << "Newton's method did not converge in "
          << prm.nonlinear_max_iterations << " iterations (residual "
          << last_residual << " > " << prm.nonlinear_tolerance
          << "), neither from the initial state at Re = " << re_scene
          << " nor from the Stokes solution at Re = " << next
          << "; raise `Fluid solver/Nonlinear max iterations' or `Fluid "
             "solver/Nonlinear tolerance'";
        throw std::runtime_error(s.str());
      }
      factor = std::sqrt(factor);
      next   = std::min(re_scene, re * factor);
      if (factor < 1.01)
      {
        std::ostringstream s;
        s << std::setprecision(6) << "the steady flow at Re = " << re_scene
          << " (reference scales) could not be reached: Newton's method "
             "with Reynolds-number continuation from the Stokes solution "
             "stalled at Re = "
          << re
          << " (no convergence in `Fluid solver/Nonlinear max iterations' "
             "= "
          << prm.nonlinear_max_iterations
          << " however small the step in Re; steps: " << log.str()
          << "). Refine the mesh (`Mesh/Global refinements') or start the "
             "time stepping from rest (`Time stepping/Initial condition = "
             "rest') with `Fluid solver/Convection = implicit'";
        throw std::runtime_error(s.str());
      }
    }
    nu             = nu_scene;
    matrix_valid   = false;
    jacobian_stale = true;
    pcout << "  steady solve: Newton from the initial state did not "
             "converge at Re = "
          << re_scene << "; continuation in Re: " << log.str() << std::endl;
    return total;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::start_time_stepping(const double t0,
                                               const double time_step)
  {
    steady         = false;
    time           = t0;
    dt             = time_step;
    step_number    = 0;
    matrix_valid   = false;
    old_solution   = solution;
    older_solution = solution;
    // The reference of check_velocity_bounded(): U = 1, the initial flow
    // and boundary data, and the immersed bodies' initial velocities.
    BlockVector owned(owned_partitioning, comm);
    owned        = solution;
    double u_ref = std::max(1., owned.block(0).linfty_norm());
    if (immersed)
      for (const auto &b : immersed->bodies())
        u_ref = std::max(u_ref, b.velocity.norm());
    velocity_limit = 1e3 * u_ref;
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::advance()
  {
    ++step_number;
    // BDF2 starts with one BDF1 step.
    current_order = (prm.bdf_order == 2 && step_number >= 2) ? 2 : 1;
    if (current_order == 1)
    {
      bdf_a[0] = 1;
      bdf_a[1] = -1;
      bdf_a[2] = 0;
    }
    else
    {
      bdf_a[0] = 1.5;
      bdf_a[1] = -2;
      bdf_a[2] = 0.5;
    }
    older_solution = old_solution;
    old_solution   = solution;
    time += dt;
    if (exact || prm.inflow_time_dependence != "constant")
      make_constraints(nonzero_constraints, false);
    newton();
    check_velocity_bounded();
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::check_velocity_bounded() const
  {
    // An unstable time discretisation (explicit convection beyond its
    // stability limit: the pore scene at Re = 50 reached |u| ~ 1e140 U in
    // 20 steps of the paper's time step, and still blew up at 1/100 of
    // it) grows the velocity geometrically while every value stays
    // finite: without this check such a run ended "successfully" with a
    // blown-up time series. The limit is 1e3 times the largest velocity at
    // the start (the initial flow, the boundary data, the bodies'
    // velocities; at least the scale U): no stable flow of these scenes
    // exceeds its boundary and initial velocities by more than the
    // contraction of the flux (U H / D = 3..7.5 for the pore scenes; a
    // piston-like particle moves at Q / D), and 1e3 is still long before
    // the blow-up loses all digits.
    BlockVector owned(owned_partitioning, comm);
    owned              = solution;
    const double u_max = owned.block(0).linfty_norm();
    if (u_max <= velocity_limit)
      return;
    const Scaling     &sc = domain.scaling();
    std::ostringstream s;
    s << std::setprecision(10) << "the flow blew up at t = " << time * sc.time()
      << " s (time step " << step_number << "): the largest velocity is "
      << std::setprecision(4) << u_max * sc.velocity
      << " m/s, more than 1000 times the largest at the start (or the "
         "velocity scale), "
      << velocity_limit / 1e3 * sc.velocity
      << " m/s, far above any stable flow of the scene. ";
    if (effective_convection() == ConvectionTreatment::explicit_)
      s << "Explicit convection is stable only for time steps well below "
           "the convective time h/|u| of the mesh; use `Fluid solver/"
           "Convection = implicit' (or semi-implicit), or reduce `Time "
           "stepping/Time step'";
    else
      s << "Reduce `Time stepping/Time step' or refine the mesh";
    throw std::runtime_error(s.str());
  }

  template <int dim>
  void
  NavierStokesSolver<dim>::refine_adaptively()
  {
    remesh(
      [&](parallel::distributed::Triangulation<dim> &tria)
      {
        Vector<float> indicator(tria.n_active_cells());
        KellyErrorEstimator<dim>::estimate(*mapping,
                                           dof_handler,
                                           QGauss<dim - 1>(fe->degree + 1),
                                           {},
                                           solution,
                                           indicator,
                                           fe->component_mask(
                                             FEValuesExtractors::Vector(0)),
                                           nullptr,
                                           numbers::invalid_unsigned_int,
                                           tria.locally_owned_subdomain());
        parallel::distributed::GridRefinement::refine_and_coarsen_fixed_number(
          tria,
          indicator,
          domain.parameters().adaptive_refine_fraction,
          domain.parameters().adaptive_coarsen_fraction,
          domain.parameters().adaptive_max_cells);
      });
  }

  template <int dim>
  bool
  NavierStokesSolver<dim>::remesh(
    const std::function<void(parallel::distributed::Triangulation<dim> &)>
      &mark)
  {
    TimerOutput::Scope t(timer, "remeshing");
    mark(triangulation);
    triangulation.prepare_coarsening_and_refinement();
    unsigned int flagged = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned()
          && (cell->refine_flag_set() || cell->coarsen_flag_set()))
        ++flagged;
    if (Utilities::MPI::sum(flagged, comm) == 0)
      return false;

    parallel::distributed::SolutionTransfer<dim, BlockVector> transfer(
      dof_handler);
    const std::vector<const BlockVector *> in
      = {&solution, &old_solution, &older_solution};
    transfer.prepare_for_coarsening_and_refinement(in);
    triangulation.execute_coarsening_and_refinement();
    setup_dofs();
    std::vector<BlockVector>   out(3, BlockVector(owned_partitioning, comm));
    std::vector<BlockVector *> out_pointers = {&out[0], &out[1], &out[2]};
    transfer.interpolate(out_pointers);
    // The current solution takes this time's boundary values; the old ones
    // only consistent hanging-node (and periodic) values, so that their
    // boundary values stay those of their own times.
    AffineConstraints<double> hanging;
    make_mesh_constraints(hanging);
    hanging.close();
    nonzero_constraints.distribute(out[0]);
    hanging.distribute(out[1]);
    hanging.distribute(out[2]);
    solution       = out[0];
    old_solution   = out[1];
    older_solution = out[2];
    return true;
  }

  template <int dim>
  Tensor<1, dim>
  NavierStokesSolver<dim>::boundary_force(const types::boundary_id id) const
  {
    // Test fields w_d = e_d on the boundary, zero elsewhere; kept
    // conforming across hanging nodes.
    AffineConstraints<double> hanging;
    hanging.reinit(locally_relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, hanging);
    hanging.close();
    std::array<BlockVector, dim> w;
    for (unsigned int d = 0; d < dim; ++d)
    {
      std::map<types::global_dof_index, double> values;
      Vector<double>                            e(dim + 1);
      e[d] = 1;
      VectorTools::interpolate_boundary_values(
        *mapping,
        dof_handler,
        id,
        Functions::ConstantFunction<dim>(e),
        values,
        fe->component_mask(FEValuesExtractors::Vector(0)));
      BlockVector owned(owned_partitioning, comm);
      for (const auto &[i, v] : values)
        if (locally_owned_dofs.is_element(i))
          owned(i) = v;
      owned.compress(VectorOperation::insert);
      hanging.distribute(owned);
      w[d].reinit(owned_partitioning, relevant_partitioning, comm);
      w[d] = owned;
    }

    ScratchData        scratch(*mapping, *fe);
    const unsigned int nd = fe->n_dofs_per_cell();
    Vector<double>     local_rhs(nd), local_w(nd);
    Tensor<1, dim>     force;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        bool assembled = false;
        for (unsigned int d = 0; d < dim; ++d)
        {
          cell->get_dof_values(w[d], local_w);
          if (local_w.linfty_norm() == 0)
            continue;
          if (!assembled)
          {
            local_assemble(cell, scratch, nullptr, nullptr, nullptr, local_rhs);
            assembled = true;
          }
          // local_rhs = -R_K, and F.e_d = -R(u; w_d).
          force[d] += local_rhs * local_w;
        }
      }
    for (unsigned int d = 0; d < dim; ++d)
      force[d] = Utilities::MPI::sum(force[d], comm);
    return force;
  }

  template <int dim>
  double
  NavierStokesSolver<dim>::rigid_motion_functional(
    const types::boundary_id id,
    const RigidMotion<dim>  &motion) const
  {
    // As boundary_force(), with the rigid motion as the boundary values of
    // the test field.
    AffineConstraints<double> hanging;
    hanging.reinit(locally_relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, hanging);
    hanging.close();
    std::map<types::global_dof_index, double> values;
    VectorTools::interpolate_boundary_values(*mapping,
                                             dof_handler,
                                             id,
                                             RigidVelocity<dim>(motion),
                                             values,
                                             fe->component_mask(
                                               FEValuesExtractors::Vector(0)));
    BlockVector owned(owned_partitioning, comm);
    for (const auto &[i, v] : values)
      if (locally_owned_dofs.is_element(i))
        owned(i) = v;
    owned.compress(VectorOperation::insert);
    hanging.distribute(owned);
    BlockVector w(owned_partitioning, relevant_partitioning, comm);
    w = owned;

    ScratchData        scratch(*mapping, *fe);
    const unsigned int nd = fe->n_dofs_per_cell();
    Vector<double>     local_rhs(nd), local_w(nd);
    double             result = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        cell->get_dof_values(w, local_w);
        if (local_w.linfty_norm() == 0)
          continue;
        local_assemble(cell, scratch, nullptr, nullptr, nullptr, local_rhs);
        result += local_rhs * local_w; // local_rhs = -R_K
      }
    return Utilities::MPI::sum(result, comm);
  }

  template <int dim>
  std::array<double, 3>
  NavierStokesSolver<dim>::manufactured_errors() const
  {
    if (!exact)
      return {{0, 0, 0}};
    const ExactSolution<dim>           exact_function(*exact, time);
    const QGauss<dim>                  quadrature(fe->degree + 3);
    const ComponentSelectFunction<dim> velocity_mask(std::make_pair(0u, dim),
                                                     dim + 1);
    const ComponentSelectFunction<dim> pressure_mask(dim, dim + 1);
    Vector<float>                      cellwise(triangulation.n_active_cells());
    const auto norm = [&](const ComponentSelectFunction<dim> &mask,
                          const VectorTools::NormType         type)
    {
      VectorTools::integrate_difference(*mapping,
                                        dof_handler,
                                        solution,
                                        exact_function,
                                        cellwise,
                                        quadrature,
                                        type,
                                        &mask);
      return VectorTools::compute_global_error(triangulation, cellwise, type);
    };
    const std::array<double, 3> errors
      = {{norm(velocity_mask, VectorTools::L2_norm),
          norm(pressure_mask, VectorTools::L2_norm),
          norm(velocity_mask, VectorTools::H1_seminorm)}};
    return errors;
  }

  template <int dim>
  EnergyAndDivergence
  NavierStokesSolver<dim>::energy_and_divergence() const
  {
    // Kinetic energy, dissipation and ||div u|| by quadrature; the weak
    // divergence r_i = (psi_i, div u) and the lumped mass m_i = (psi_i, 1)
    // of the pressure basis functions, assembled with the hanging-node
    // constraints so that r_i is the residual of the discrete mass
    // equation the solver satisfies.
    const QGauss<dim>                    quadrature(fe->degree + 1);
    FEValues<dim>                        fv(*mapping,
                     *fe,
                     quadrature,
                     update_values | update_gradients | update_JxW_values);
    const FEValuesExtractors::Vector     velocities(0);
    const FEValuesExtractors::Scalar     pressure(dim);
    const unsigned int                   nd = fe->n_dofs_per_cell();
    std::vector<Tensor<1, dim>>          u;
    std::vector<Tensor<2, dim>>          grad_u;
    std::vector<double>                  div_u;
    std::vector<types::global_dof_index> indices(nd);
    Vector<double>                       local_r(nd), local_m(nd);
    BlockVector r(owned_partitioning, comm), m(owned_partitioning, comm),
      near_body(owned_partitioning, comm);
    double sums[3] = {0, 0, 0};
    // With immersed bodies: over the fluid only (the field in extension
    // and inactive cells is not part of the physical system).
    std::unique_ptr<FEValues<dim>> cut_values;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const CellLocation location
          = immersed ? immersed->location(cell) : CellLocation::fluid;
        if (location != CellLocation::fluid)
        {
          // Pressure rows near a body also hold the Nitsche and ghost
          // penalty terms: (psi_i, div u) alone is not their residual.
          cell->get_dof_indices(indices);
          for (const auto i : indices)
            if (locally_owned_dofs.is_element(i))
              near_body(i) = 1;
        }
        if (location == CellLocation::extension
            || location == CellLocation::inactive)
          continue;
        FEValues<dim> *f = &fv;
        if (location == CellLocation::cut)
        {
          cut_values
            = std::make_unique<FEValues<dim>>(*mapping,
                                              *fe,
                                              immersed->cut_cell(cell).fluid,
                                              update_values | update_gradients
                                                | update_JxW_values);
          f = cut_values.get();
        }
        f->reinit(cell);
        const unsigned int nq = f->n_quadrature_points;
        u.resize(nq);
        grad_u.resize(nq);
        div_u.resize(nq);
        (*f)[velocities].get_function_values(solution, u);
        (*f)[velocities].get_function_gradients(solution, grad_u);
        (*f)[velocities].get_function_divergences(solution, div_u);
        local_r = 0;
        local_m = 0;
        for (unsigned int q = 0; q < nq; ++q)
        {
          const double w = f->JxW(q);
          sums[0] += 0.5 * u[q].norm_square() * w;
          const SymmetricTensor<2, dim> e = symmetrize(grad_u[q]);
          sums[1] += 2 * nu * (e * e) * w;
          sums[2] += div_u[q] * div_u[q] * w;
          for (unsigned int i = 0; i < nd; ++i)
            if (fe->system_to_component_index(i).first == dim)
            {
              const double psi = (*f)[pressure].value(i, q);
              local_r[i] += psi * div_u[q] * w;
              local_m[i] += psi * w;
            }
        }
        cell->get_dof_indices(indices);
        zero_constraints.distribute_local_to_global(local_r, indices, r);
        zero_constraints.distribute_local_to_global(local_m, indices, m);
      }
    // ... and so do those of the ghost-penalty faces' cells.
    for (const auto &g : ghost_faces)
      for (const auto &c : {g.cell, g.neighbor})
      {
        c->get_dof_indices(indices);
        for (const auto i : indices)
          if (locally_owned_dofs.is_element(i))
            near_body(i) = 1;
      }
    r.compress(VectorOperation::add);
    m.compress(VectorOperation::add);
    near_body.compress(VectorOperation::insert);
    double weak = 0;
    for (const auto i : r.block(1).locally_owned_elements())
      if (m.block(1)[i] > 0 && near_body.block(1)[i] == 0)
        weak = std::max(weak, std::abs(r.block(1)[i]) / m.block(1)[i]);
    Utilities::MPI::sum(sums, comm, sums);
    EnergyAndDivergence e;
    e.kinetic_energy      = sums[0];
    e.dissipation         = sums[1];
    e.divergence_l2       = std::sqrt(sums[2]);
    e.weak_divergence_max = Utilities::MPI::max(weak, comm);
    return e;
  }

  template class NavierStokesSolver<2>;
} // namespace permeate
