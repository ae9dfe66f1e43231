// The flow solver's cell terms; see source/fluid/cell_terms.h.
#include "cell_terms.h"

#include <deal.II/fe/fe_values_extractors.h>

namespace permeate
{
  namespace fluid_internal
  {
    using namespace dealii;

    namespace
    {
      /// The coefficients of the cell Jacobian: grad-div gamma, viscosity nu,
      /// BDF a0/dt, and which terms it has.
      struct JacobianCoefficients
      {
        double gamma, nu, a0;
        bool   stress, advective, implicit;
      };

      /// Row @p i of the cell Jacobian at one quadrature point, for the
      /// primitive Taylor-Hood shape functions of @p s (s.component[i], their
      /// values s.phi and gradients s.grad_phi): momentum (mass, viscous in
      /// gradient or stress form, grad-div, linearised advection with the
      /// convecting velocity @p w and the Newton term grad u) and continuity.
      template <int dim, typename Scratch>
      void
      add_jacobian_row(const Scratch              &s,
                       const unsigned int          i,
                       const unsigned int          nd,
                       const Tensor<1, dim>       &w,
                       const Tensor<2, dim>       &grad_u,
                       const JacobianCoefficients &k,
                       const double                JxW,
                       FullMatrix<double>         &matrix)
      {
        const std::vector<unsigned int> &component = s.component;
        const unsigned int               ci        = component[i];
        for (unsigned int j = 0; j < nd; ++j)
        {
          const unsigned int cj = component[j];
          double             a  = 0;
          if (ci < dim)
          {
            if (cj < dim)
            {
              a = k.gamma * s.grad_phi[i][ci] * s.grad_phi[j][cj];
              if (k.stress)
                a += k.nu * s.grad_phi[j][ci] * s.grad_phi[i][cj];
              if (ci == cj)
              {
                a += k.nu * (s.grad_phi[i] * s.grad_phi[j])
                     + k.a0 * s.phi[i] * s.phi[j];
                if (k.advective)
                  a += s.phi[i] * (w * s.grad_phi[j]);
              }
              if (k.implicit)
                a += grad_u[ci][cj] * s.phi[j] * s.phi[i];
            }
            else
              a = -s.grad_phi[i][ci] * s.phi[j];
          }
          else if (cj < dim)
            a = -s.phi[i] * s.grad_phi[j][cj];
          else
            continue;
          matrix(i, j) += a * JxW;
        }
      }

      /// Row @p i (a pressure shape function) of the preconditioner's
      /// pressure mass matrix and Laplacian, those @p local asks for.
      template <typename Scratch>
      void
      add_pressure_matrix_rows(const Scratch     &s,
                               const unsigned int i,
                               const unsigned int nd,
                               const double       JxW,
                               LocalSystem       &local)
      {
        if (!local.pressure_mass && !local.pressure_laplace)
          return;
        const unsigned int pressure = s.grad_phi[0].dimension;
        for (unsigned int j = 0; j < nd; ++j)
          if (s.component[j] == pressure)
          {
            if (local.pressure_mass)
              (*local.pressure_mass)(i, j) += s.phi[i] * s.phi[j] * JxW;
            if (local.pressure_laplace)
              (*local.pressure_laplace)(i, j)
                += s.grad_phi[i] * s.grad_phi[j] * JxW;
          }
      }
    } // namespace

    template <int dim>
    void
    CellTerms<dim>::evaluate_solution(const CellIterator   &cell,
                                      const TermInput<dim> &in,
                                      const FEValues<dim>  &fv,
                                      CellScratch<dim>     &s)
    {
      // The cell's DoF values of each level, read once (an element access
      // of a Trilinos vector looks its index up in the vector's map), then
      // summed with the primitive shape functions: each has one non-zero
      // component. The sums run over the shape functions in their order, as
      // FEValuesViews' do, so the values are the same to the last bit.
      // Every cell's right-hand side reads the solution: on the single
      // passage this took 7.4 ms of a step with FEValuesViews, about 4 ms
      // now (perf, 2026-12-24).
      const bool unsteady = !in.derivative.steady;
      const bool explicit_convection
        = unsteady && in.convection == ConvectionTreatment::explicit_;
      const unsigned int nd = fv.dofs_per_cell;
      const unsigned int nq = fv.n_quadrature_points;
      s.dof_values.resize(nd);
      s.old_dof_values.resize(nd);
      s.older_dof_values.resize(nd);
      cell->get_dof_values(in.solution,
                           s.dof_values.begin(),
                           s.dof_values.end());
      if (unsteady)
      {
        cell->get_dof_values(in.old_solution,
                             s.old_dof_values.begin(),
                             s.old_dof_values.end());
        cell->get_dof_values(in.history,
                             s.older_dof_values.begin(),
                             s.older_dof_values.end());
      }
      const std::vector<unsigned int> &component = s.component;
      for (unsigned int q = 0; q < nq; ++q)
      {
        Tensor<1, dim> u, u_old, u_older;
        Tensor<2, dim> grad_u, grad_u_old, grad_u_older;
        double         div_u = 0, p = 0;
        for (unsigned int i = 0; i < nd; ++i)
        {
          const unsigned int c   = component[i];
          const double       phi = fv.shape_value(i, q);
          if (c == dim)
          {
            p += s.dof_values[i] * phi;
            continue;
          }
          const Tensor<1, dim> &grad_phi = fv.shape_grad(i, q);
          u[c] += s.dof_values[i] * phi;
          grad_u[c] += s.dof_values[i] * grad_phi;
          div_u += s.dof_values[i] * grad_phi[c];
          if (unsteady)
          {
            u_old[c] += s.old_dof_values[i] * phi;
            u_older[c] += s.older_dof_values[i] * phi;
          }
          if (explicit_convection)
          {
            grad_u_old[c] += s.old_dof_values[i] * grad_phi;
            grad_u_older[c] += s.older_dof_values[i] * grad_phi;
          }
        }
        s.u[q]      = u;
        s.grad_u[q] = grad_u;
        s.div_u[q]  = div_u;
        s.p[q]      = p;
        if (unsteady)
        {
          s.u_old[q]   = u_old;
          s.u_older[q] = u_older;
        }
        if (explicit_convection)
        {
          s.grad_u_old[q]   = grad_u_old;
          s.grad_u_older[q] = grad_u_older;
        }
      }
    }

    template <int dim>
    void
    CellTerms<dim>::assemble(const CellIterator   &cell,
                             const TermInput<dim> &in,
                             const FEValues<dim>  &fv,
                             CellScratch<dim>     &s,
                             LocalSystem          &local)
    {
      const FEValuesExtractors::Vector velocities(0);
      const FEValuesExtractors::Scalar pressure(dim);
      const unsigned int               nq = fv.n_quadrature_points;
      const unsigned int               nd = fv.dofs_per_cell;
      s.resize(nq);

      const ConvectionTreatment conv = in.convection;
      evaluate_solution(cell, in, fv, s);

      // Extrapolation of the convecting velocity u* to the new time level:
      // second order ((1 + w) u^n - w u^{n-1}, w the step ratio) for BDF2,
      // first order (u^n) for BDF1 (include/permeate/core/clock.h).
      const double  e0     = in.extrapolation[0];
      const double  e1     = in.extrapolation[1];
      const double  a0     = in.derivative.leading();
      const bool    steady = in.derivative.steady;
      const double *bdf_a  = in.derivative.a;
      const double  dt     = in.derivative.dt;
      const double  nu     = in.nu;

      // The Taylor-Hood element is primitive: every shape function has one
      // non-zero component, component[i], with scalar value phi[i] and
      // gradient grad_phi[i]. Working with these skips the many zero
      // products of the vector-valued form.
      const std::vector<unsigned int> &component = s.component;
      const bool implicit_jacobian = conv == ConvectionTreatment::implicit;
      const bool advective_jacobian
        = implicit_jacobian || conv == ConvectionTreatment::semi_implicit;
      const double gamma  = in.grad_div;
      const bool   stress = in.stress_form;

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
        if (in.exact)
          r -= in.exact->body_force(fv.quadrature_point(q),
                                    in.time,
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
            local.rhs(i) -= (r[ci] * s.phi[i] + viscous_flux[ci] * s.grad_phi[i]
                             + gd * s.grad_phi[i][ci])
                            * JxW;
          else
            local.rhs(i) += s.phi[i] * s.div_u[q] * JxW;

          if (local.matrix)
            add_jacobian_row(
              s,
              i,
              nd,
              w,
              s.grad_u[q],
              JacobianCoefficients{
                gamma, nu, a0, stress, advective_jacobian, implicit_jacobian},
              JxW,
              *local.matrix);
          if (ci == dim)
            add_pressure_matrix_rows(s, i, nd, JxW, local);
        }
      }
    }

    template class CellTerms<2>;
    template class CellTerms<3>;
  } // namespace fluid_internal
} // namespace permeate
