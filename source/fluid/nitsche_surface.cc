// The Nitsche terms of the immersed bodies' surfaces; see
// source/fluid/nitsche_surface.h. Immersed rigid bodies in the Taylor-Hood
// flow are a cut finite element method (CutFEM): Nitsche's method on the
// body surfaces (here), a ghost penalty (source/fluid/ghost_penalty.cc), and
// the free bodies' velocities as unknowns of the same system
// (include/permeate/fluid/rigid_unknowns.h).
//
// Non-dimensional (core/scaling.h), nu = 1/Re, sigma(u, p) = 2 nu eps(u) - p I
// (the stress form of the viscous term, see FlowAssembler::stress_form),
// Omega_f the fluid part of the mesh, Gamma the body surfaces with the normal
// n pointing out of the fluid, w = V + omega e_z x (x - X) a body's rigid
// velocity, y = Y + theta e_z x (x - X) its test function, h the cell size.
// For all (v, q, Y, theta), besides the volume terms of the flow over
// Omega_f (navier_stokes.cc):
//
//   - (sigma(u, p) n, v - y)_Gamma                    consistency
//   - (2 nu eps(v) n - q n, u - w)_Gamma              symmetry (adjoint)
//   + gamma_N nu / h (u - w, v - y)_Gamma             Nitsche penalty
//   + g_u(u, v) - g_p(p, q)                           ghost penalty
//   + M (d V/dt) . Y + I (d omega/dt) theta - F_ext . Y - T_ext theta
//                                                     free bodies' momentum
//
// (Nitsche 1971; for Stokes with cut elements: Burman & Hansbo 2014, ESAIM
// M2AN 48:859; Massing, Larson, Logg & Rognes 2014, J. Sci. Comput. 61:604;
// Taylor-Hood on cut meshes: Guzman & Olshanskii 2018, Math. Comp. 87:2091.)
// The terms with y are the body's momentum balance with the hydrodynamic
// force
//
//   F = int_Gamma ( -sigma(u, p) n + gamma_N nu / h (u - w) ) ds,
//
// the consistent flux of the discrete problem: at the solution, M dV/dt =
// F + F_ext holds exactly (to the Newton tolerance), and the fluid sees the
// body's velocity in the same solve. No sub-iteration between fluid and
// particles: stable at any density ratio (the added mass is implicit).
//
#include "nitsche_surface.h"

#include "ghost_penalty.h" // mesh_size()

#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>

#include <array>

namespace permeate
{
  namespace fluid_internal
  {
    using namespace dealii;

    namespace
    {
      /// Row @p i of the cell matrix of the Nitsche terms at surface point
      /// @p q: consistency, symmetry and penalty for the velocity rows, the
      /// continuity coupling -(q n, u) for the pressure rows; @p eps_i_n is
      /// 2 nu eps(v_i) n of the row's shape function.
      template <int dim>
      void
      add_nitsche_row(const FEValues<dim>             &fs,
                      const unsigned int               q,
                      const unsigned int               i,
                      const std::vector<unsigned int> &component,
                      const Tensor<1, dim>            &eps_i_n,
                      const Tensor<1, dim>            &n,
                      const double                     nu,
                      const double                     penalty,
                      const double                     JxW,
                      FullMatrix<double>              &matrix)
      {
        const unsigned int ci    = component[i];
        const double       phi_i = fs.shape_value(i, q);
        for (unsigned int j = 0; j < component.size(); ++j)
        {
          const unsigned int    cj    = component[j];
          const double          phi_j = fs.shape_value(j, q);
          const Tensor<1, dim> &gj    = fs.shape_grad(j, q);
          double                a     = 0;
          if (ci < dim && cj < dim)
          {
            // -(2 nu eps(phi_j) n)_ci phi_i - (2 nu eps(v_i) n)_cj phi_j
            const double eps_j_n_ci
              = nu * (gj[ci] * n[cj] + (ci == cj ? gj * n : 0.));
            a = -eps_j_n_ci * phi_i - eps_i_n[cj] * phi_j
                + (ci == cj ? penalty * phi_i * phi_j : 0.);
          }
          else if (ci < dim)
            a = phi_j * n[ci] * phi_i;
          else if (cj < dim)
            a = phi_i * n[cj] * phi_j;
          matrix(i, j) += a * JxW;
        }
      }

      /// The solution's velocity, velocity gradient and pressure at the
      /// points of @p fs (reinit'ed on a cut cell's surface piece): what the
      /// Nitsche terms and the surface forces read.
      template <int dim>
      struct SurfaceSolution
      {
        template <typename VectorType>
        SurfaceSolution(const dealii::FEValues<dim> &fs,
                        const VectorType            &solution)
            : u(fs.n_quadrature_points)
            , grad_u(fs.n_quadrature_points)
            , p(fs.n_quadrature_points)
        {
          const dealii::FEValuesExtractors::Vector velocities(0);
          const dealii::FEValuesExtractors::Scalar pressure(dim);
          fs[velocities].get_function_values(solution, u);
          fs[velocities].get_function_gradients(solution, grad_u);
          fs[pressure].get_function_values(solution, p);
        }

        std::vector<dealii::Tensor<1, dim>> u;
        std::vector<dealii::Tensor<2, dim>> grad_u;
        std::vector<double>                 p;
      };

      /// Values, gradients and points on one surface piece of a cut cell,
      /// and the solution there (u, grad u, p).
      template <int dim>
      struct SurfaceEvaluation
      {
        template <typename CellIterator, typename VectorType>
        SurfaceEvaluation(const dealii::Mapping<dim>       &mapping,
                          const dealii::FiniteElement<dim> &fe,
                          const dealii::Quadrature<dim>    &quadrature,
                          const CellIterator               &cell,
                          const VectorType                 &solution)
            : fe_values(mapping,
                        fe,
                        quadrature,
                        dealii::update_values | dealii::update_gradients
                          | dealii::update_quadrature_points)
            , values((fe_values.reinit(cell), fe_values), solution)
        {
        }

        dealii::FEValues<dim> fe_values;
        SurfaceSolution<dim>  values;
      };
    } // namespace

    template <int dim>
    void
    NitscheSurface<dim>::assemble(const Input        &in,
                                  const CellIterator &cell,
                                  const CutCell<dim> &cut,
                                  RigidUnknowns<dim> &rigid,
                                  FullMatrix<double> *local_matrix,
                                  Vector<double>     &local_rhs,
                                  const AddColumn    &add_column)
    {
      const auto        &fe      = in.fe;
      const double       nu      = in.nu;
      const unsigned int nd      = fe.n_dofs_per_cell();
      const double       penalty = in.nitsche_penalty * nu / mesh_size(cell);
      const auto        &bodies  = in.bodies;
      std::vector<unsigned int> component(nd);
      for (unsigned int i = 0; i < nd; ++i)
        component[i] = fe.system_to_component_index(i).first;

      for (const auto &piece : cut.surface)
      {
        const unsigned int           nq = piece.quadrature.size();
        const SurfaceEvaluation<dim> surface(
          in.mapping, fe, piece.quadrature, cell, in.solution);
        const auto &fs             = surface.fe_values;
        const auto &[u, grad_u, p] = surface.values;

        const int first      = rigid.first(piece.body);
        const auto [V, spin] = rigid.motion(bodies[piece.body], piece.body);
        std::array<Vector<double>, rigid_modes> columns;
        for (auto &c : columns)
          c.reinit(nd);

        for (unsigned int q = 0; q < nq; ++q)
        {
          const double          JxW = piece.quadrature.weight(q);
          const Tensor<1, dim> &n   = piece.normals[q];
          const Tensor<1, dim>  r   = fs.quadrature_point(q) - piece.centre;
          std::array<Tensor<1, dim>, rigid_modes> zeta;
          for (unsigned int k = 0; k < rigid_modes; ++k)
            zeta[k] = rigid_mode<dim>(k, r);
          const Tensor<1, dim> w = V + spin * zeta[dim];
          const Tensor<1, dim> sigma_n
            = nu * ((grad_u[q] + transpose(grad_u[q])) * n) - p[q] * n;
          const Tensor<1, dim> diff = u[q] - w;

          for (unsigned int i = 0; i < nd; ++i)
          {
            const unsigned int    ci    = component[i];
            const double          phi_i = fs.shape_value(i, q);
            const Tensor<1, dim> &gi    = fs.shape_grad(i, q);
            // 2 nu eps(v_i) n for v_i = phi_i e_ci.
            Tensor<1, dim> eps_i_n;
            double         R_i;
            if (ci < dim)
            {
              eps_i_n = nu * gi * n[ci];
              eps_i_n[ci] += nu * (gi * n);
              R_i = -sigma_n[ci] * phi_i - eps_i_n * diff
                    + penalty * diff[ci] * phi_i;
              for (unsigned int k = 0; k < rigid_modes; ++k)
                columns[k](i)
                  += (eps_i_n * zeta[k] - penalty * zeta[k][ci] * phi_i) * JxW;
            }
            else
            {
              R_i = phi_i * (n * diff);
              for (unsigned int k = 0; k < rigid_modes; ++k)
                columns[k](i) -= phi_i * (n * zeta[k]) * JxW;
            }
            local_rhs(i) -= R_i * JxW;

            if (local_matrix)
              add_nitsche_row(fs,
                              q,
                              i,
                              component,
                              eps_i_n,
                              n,
                              nu,
                              penalty,
                              JxW,
                              *local_matrix);
          }

          if (first >= 0)
            for (unsigned int l = 0; l < rigid_modes; ++l)
            {
              // -R_Y: the hydrodynamic force (torque) on the body.
              rigid.residual()[first + l]
                -= (sigma_n * zeta[l] - penalty * (diff * zeta[l])) * JxW;
              if (local_matrix)
                for (unsigned int k = 0; k < rigid_modes; ++k)
                  rigid.block()(first + l, first + k)
                    += penalty * (zeta[l] * zeta[k]) * JxW;
            }
        }
        if (first >= 0 && local_matrix)
          for (unsigned int k = 0; k < rigid_modes; ++k)
            add_column(first + k, columns[k]);
      }
    }

    template <int dim>
    std::vector<double>
    NitscheSurface<dim>::forces(const Input                 &in,
                                const DoFHandler<dim>       &dof_handler,
                                const ImmersedBoundary<dim> &geometry,
                                const RigidUnknowns<dim>    &rigid)
    {
      const double       nu     = in.nu;
      const auto        &bodies = in.bodies;
      const unsigned int nb     = bodies.size();
      // Per body: F (dim), T.
      std::vector<double> sums(nb * (dim + 1), 0.);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned()
            && geometry.location(cell) == CellLocation::cut)
        {
          const double penalty = in.nitsche_penalty * nu / mesh_size(cell);
          for (const auto &piece : geometry.cut_cell(cell).surface)
          {
            const unsigned int           nq = piece.quadrature.size();
            const SurfaceEvaluation<dim> surface(
              in.mapping, in.fe, piece.quadrature, cell, in.solution);
            const auto &fs             = surface.fe_values;
            const auto &[u, grad_u, p] = surface.values;
            const auto [V, spin] = rigid.motion(bodies[piece.body], piece.body);
            double *s            = &sums[piece.body * (dim + 1)];
            for (unsigned int q = 0; q < nq; ++q)
            {
              const Tensor<1, dim> &n = piece.normals[q];
              const Tensor<1, dim>  r = fs.quadrature_point(q) - piece.centre;
              const Tensor<1, dim>  w = V + spin * rigid_mode<dim>(dim, r);
              const Tensor<1, dim>  f
                = -(nu * ((grad_u[q] + transpose(grad_u[q])) * n) - p[q] * n)
                  + penalty * (u[q] - w);
              const double JxW = piece.quadrature.weight(q);
              for (unsigned int d = 0; d < dim; ++d)
                s[d] += f[d] * JxW;
              s[dim] += (r[0] * f[1] - r[1] * f[0]) * JxW;
            }
          }
        }
      return sums;
    }

    template class NitscheSurface<2>;
    template class NitscheSurface<3>;
  } // namespace fluid_internal
} // namespace permeate
