// The flow solver's boundary terms; see source/fluid/boundary_terms.h.
#include "boundary_terms.h"

#include <permeate/geometry/domain.h>

#include <deal.II/fe/fe_values_extractors.h>

namespace permeate
{
  namespace fluid_internal
  {
    using namespace dealii;

    namespace
    {
      /// Penalty factor (times 1/h) of the pressure Laplacian's Dirichlet
      /// condition at the outlet (preconditioner only: it does not change
      /// the solution, only how well the Schur approximation fits).
      constexpr double outlet_laplace_penalty = 10.;

      template <int dim>
      class OutletTraction : public BoundaryTerm<dim>
      {
      public:
        using typename BoundaryTerm<dim>::CellIterator;
        std::string
        name() const override
        {
          return "outlet traction";
        }
        void
        assemble(const CellIterator   &cell,
                 const TermInput<dim> &in,
                 CellScratch<dim>     &s,
                 LocalSystem          &local) const override
        {
          // Outlet faces: the traction of the manufactured solution; in the
          // stress form the term -nu int (grad u)^T n . v, which makes the
          // natural condition the gradient form's do-nothing condition
          // nu du/dn - p n = 0 again (2 nu eps(u) n - nu (grad u)^T n =
          // nu grad u n), so that both forms describe the same outflow; and the
          // Dirichlet condition of the pressure Laplacian of the preconditioner
          // (the do-nothing outlet fixes the pressure there), by a penalty.
          const bool stress = in.stress_form;
          if (!in.exact && !local.pressure_laplace && !stress)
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
                ff[velocities].get_function_gradients(in.solution,
                                                      s.face_grad_u);
              const double penalty = outlet_laplace_penalty / cell->diameter();
              for (unsigned int q = 0; q < ff.n_quadrature_points; ++q)
              {
                const Tensor<1, dim> &n = ff.normal_vector(q);
                Tensor<1, dim>        traction;
                if (in.exact)
                {
                  const auto &x = ff.quadrature_point(q);
                  traction
                    = in.nu * (in.exact->velocity_gradient(x, in.time) * n)
                      - in.exact->pressure(x, in.time) * n;
                }
                if (stress)
                  // -R gets + nu (grad u)^T n . v.
                  traction += in.nu * (transpose(s.face_grad_u[q]) * n);
                for (unsigned int i = 0; i < nd; ++i)
                {
                  const unsigned int ci = s.component[i];
                  if (ci < dim)
                  {
                    const double phi_i = ff.shape_value(i, q);
                    local.rhs(i) += traction[ci] * phi_i * ff.JxW(q);
                    if (stress && local.matrix)
                      for (unsigned int j = 0; j < nd; ++j)
                        if (s.component[j] < dim)
                          (*local.matrix)(i, j)
                            -= in.nu * ff.shape_grad(j, q)[ci]
                               * n[s.component[j]] * phi_i * ff.JxW(q);
                  }
                  if (local.pressure_laplace)
                    for (unsigned int j = 0; j < nd; ++j)
                      (*local.pressure_laplace)(i, j)
                        += penalty * ff[pressure].value(i, q)
                           * ff[pressure].value(j, q) * ff.JxW(q);
                }
              }
            }
        }
      };

      template <int dim>
      class OutletBackflow : public BoundaryTerm<dim>
      {
      public:
        using typename BoundaryTerm<dim>::CellIterator;
        std::string
        name() const override
        {
          return "outlet backflow stabilisation";
        }
        void
        assemble(const CellIterator   &cell,
                 const TermInput<dim> &in,
                 CellScratch<dim>     &s,
                 LocalSystem          &local) const override
        {
          // Backflow stabilisation of the do-nothing outlet (the "directional
          // do-nothing" condition of Braack & Mucha 2014, J. Comput. Math.
          // 32:507; Bruneau & Fabrie 1996): on the outlet
          //   nu du/dn - p n = 1/2 (u.n)_- u,   (u.n)_- = min(u.n, 0),
          // i.e. the residual gets -1/2 int_out (u.n)_- u.v ds. Why: tested
          // with v = u, the convection term contributes 1/2 int_out (u.n) |u|^2
          // ds to the energy balance; where fluid enters through the outlet
          // (u.n < 0) that is energy flowing in without bound, and a jet whose
          // recirculation reaches the outlet blows up (the pore scene at Re =
          // 50 on the coarse mesh: inflow of -160 m/s at the outlet and a
          // diverging Newton iteration within 100 steps). With the term the
          // outlet adds 1/2 int_out (u.n)_+ |u|^2 ds >= 0: energy only leaves.
          // Where the flow leaves (u.n >= 0) the term is zero, and the
          // condition is the do-nothing one as before (at Re = 1 nothing
          // changes). The convecting velocity w in (w.n)_- follows the scene's
          // convection treatment (Newton: u, linearised exactly; semi-implicit:
          // u*; explicit: u* on the right-hand side with u*), so that the
          // steady states of all treatments solve the same equations.
          const ConvectionTreatment conv = in.convection;
          if (conv == ConvectionTreatment::off)
            return;
          const FEValuesExtractors::Vector velocities(0);
          const unsigned int               nd   = s.fe_values.dofs_per_cell;
          const double                     beta = 0.5;
          const double                     e0   = in.extrapolation[0];
          const double                     e1   = in.extrapolation[1];
          const bool                       extrapolate
            = !in.derivative.steady && conv != ConvectionTreatment::implicit;
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary()
                && cell->face(f)->boundary_id() == BoundaryIds::outlet)
            {
              auto &ff = s.fe_face_values;
              ff.reinit(cell, f);
              const unsigned int          nq = ff.n_quadrature_points;
              std::vector<Tensor<1, dim>> u(nq), u_old(nq), u_older(nq);
              ff[velocities].get_function_values(in.solution, u);
              if (extrapolate)
              {
                ff[velocities].get_function_values(in.old_solution, u_old);
                ff[velocities].get_function_values(in.history, u_older);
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
                const Tensor<1, dim> v = conv == ConvectionTreatment::explicit_
                                             && !in.derivative.steady
                                           ? w
                                           : u[q];
                const double         JxW = ff.JxW(q);
                for (unsigned int i = 0; i < nd; ++i)
                {
                  const unsigned int ci = s.component[i];
                  if (ci >= dim)
                    continue;
                  const double phi_i = ff.shape_value(i, q);
                  local.rhs(i) += beta * wn * v[ci] * phi_i * JxW;
                  if (!local.matrix || conv == ConvectionTreatment::explicit_)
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
                    (*local.matrix)(i, j) -= beta * a * phi_i * JxW;
                  }
                }
              }
            }
        }
      };

      template <int dim>
      class InletPressure : public BoundaryTerm<dim>
      {
      public:
        using typename BoundaryTerm<dim>::CellIterator;
        explicit InletPressure(const double p_in)
            : p_in(p_in)
        {
        }
        std::string
        name() const override
        {
          return "inlet pressure";
        }
        void
        assemble(const CellIterator &cell,
                 const TermInput<dim> & /*in*/,
                 CellScratch<dim> &s,
                 LocalSystem      &local) const override
        {
          // Constant-pressure filtration (Inflow/Driving = pressure): the inlet
          // carries the traction (nu grad u - p I) n = -p_in n (the stress form
          // alike), so that integrating the viscous and pressure terms by parts
          // leaves -int_in (-p_in n).v ds on the left, i.e. the residual gets
          // +p_in int_in n.v ds and the right-hand side -p_in int_in n.v ds
          // (n = -e_x: the pressure pushes the fluid in). With the do-nothing
          // outlet (traction 0) the pressure drop across the domain is p_in for
          // any flow that is parallel at both ends; the flux follows. p_in is
          // in units of rho U^2 (Scaling::pressure). The term does not depend
          // on the solution: no matrix entries.
          const unsigned int nd = s.fe_values.dofs_per_cell;
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary()
                && cell->face(f)->boundary_id() == BoundaryIds::inlet)
            {
              auto &ff = s.fe_face_values;
              ff.reinit(cell, f);
              for (unsigned int q = 0; q < ff.n_quadrature_points; ++q)
              {
                const Tensor<1, dim> &n   = ff.normal_vector(q);
                const double          JxW = ff.JxW(q);
                for (unsigned int i = 0; i < nd; ++i)
                {
                  const unsigned int ci = s.component[i];
                  if (ci < dim)
                    local.rhs(i) -= p_in * n[ci] * ff.shape_value(i, q) * JxW;
                }
              }
            }
        }

      private:
        /// The inlet pressure in units of rho U^2 (Scaling::pressure()).
        const double p_in;
      };
    } // namespace

    template <int dim>
    std::vector<std::unique_ptr<BoundaryTerm<dim>>>
    make_boundary_terms(const FluidParameters &prm,
                        const bool             manufactured,
                        const bool             stress_form,
                        const double           inlet_pressure)
    {
      std::vector<std::unique_ptr<BoundaryTerm<dim>>> terms;
      if (manufactured || stress_form
          || prm.linear_solver != LinearSolverType::direct)
        terms.push_back(std::make_unique<OutletTraction<dim>>());
      if (prm.convection != ConvectionTreatment::off && !manufactured
          && prm.outlet_backflow_stabilization)
        terms.push_back(std::make_unique<OutletBackflow<dim>>());
      if (prm.pressure_driven && !manufactured)
        terms.push_back(std::make_unique<InletPressure<dim>>(inlet_pressure));
      return terms;
    }

    template std::vector<std::unique_ptr<BoundaryTerm<2>>>
    make_boundary_terms<2>(const FluidParameters &, bool, bool, double);
    template std::vector<std::unique_ptr<BoundaryTerm<3>>>
    make_boundary_terms<3>(const FluidParameters &, bool, bool, double);
  } // namespace fluid_internal
} // namespace permeate
