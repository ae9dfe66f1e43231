// The ghost penalty of the immersed boundary: its faces and its terms;
// see source/fluid/ghost_penalty.h.
//
// Ghost penalty on the set F_G of interior faces of cut and extension cells
// (Burman 2010, C. R. Acad. Sci. 348:1217), with [.] the jump across the face
// and d_n^j the j-th normal derivative, each face's terms times its weight
// (1; with `Particles/Coupling/Ghost penalty band' also the faces of fluid
// cells near a surface, with weights below 1: GhostPenalty::Face::weight):
//
//   g_u(u, v) = gamma_u sum_F sum_{j=1..k_u} h^(2j-1) / (j!)^2
//                 ((nu + h) [d_n^j u] + h^2 [d_n^j du/dt], [d_n^j v])_F
//   g_p(p, q) = gamma_p / (nu + h) sum_F sum_{j=1..k_p}
//                 h^(2j+1) / (j!)^2 ([d_n^j p], [d_n^j q])_F
//
// (non-dimensional, U = 1: nu + h the viscous and convective velocity
// scale, h^2 the mass scale; du/dt the BDF derivative, so that the
// penalty of a steady state does not depend on the time step; k_u and k_p
// the velocity and pressure degrees, at most 3)
//
// It extends the control of the fluid cells to the cut ones, so that the
// conditioning and the Nitsche coercivity do not depend on how a cell is
// cut, and it defines the solution in the extension cells (fluid/
// immersed_boundary.h). On quadrilaterals the jumps of the normal
// derivatives up to the element degree control the whole polynomial jump.
//
#include "ghost_penalty.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_interface_values.h>

#include <algorithm>
#include <cmath>

namespace permeate
{
  namespace fluid_internal
  {
    using namespace dealii;

    template <int dim>
    bool
    GhostPenalty<dim>::find_faces(const DoFHandler<dim>       &dof_handler,
                                  const ImmersedBoundary<dim> &geometry,
                                  const MPI_Comm               comm)
    {
      faces_.clear();
      std::vector<std::array<int, 3>> new_keys;
      const auto                      weight
        = [&](const auto &c) { return geometry.ghost_weight(c); };
      const auto active = [&](const auto &c)
      { return geometry.location(c) != CellLocation::inactive; };
      for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned() || !active(cell))
          continue;
        for (const unsigned int f : cell->face_indices())
        {
          // Across a periodic side the neighbour is the periodic one (a
          // particle may straddle the side).
          const bool periodic = cell->at_boundary(f);
          if (periodic && !cell->has_periodic_neighbor(f))
            continue;
          const auto neighbor
            = periodic ? cell->periodic_neighbor(f) : cell->neighbor(f);
          if (neighbor->has_children())
            continue; // the finer side handles the face
          if (!active(neighbor))
            continue;
          const double w = std::max(weight(cell), weight(neighbor));
          if (!(w > 0))
            continue;
          Face g;
          g.weight           = w;
          g.cell             = cell;
          g.face             = f;
          g.subface          = numbers::invalid_unsigned_int;
          g.neighbor         = neighbor;
          const bool coarser = periodic ? cell->periodic_neighbor_is_coarser(f)
                                        : cell->neighbor_is_coarser(f);
          if (coarser)
          {
            const auto nf
              = periodic
                  ? cell->periodic_neighbor_of_coarser_periodic_neighbor(f)
                  : cell->neighbor_of_coarser_neighbor(f);
            g.neighbor_face    = nf.first;
            g.neighbor_subface = nf.second;
          }
          else
          {
            // Same level: once, from the lower index or the lower rank.
            if (neighbor->is_locally_owned()
                  ? neighbor->index() < cell->index()
                  : neighbor->subdomain_id() < cell->subdomain_id())
              continue;
            g.neighbor_face    = periodic ? cell->periodic_neighbor_face_no(f)
                                          : cell->neighbor_of_neighbor(f);
            g.neighbor_subface = numbers::invalid_unsigned_int;
          }
          faces_.push_back(g);
          new_keys.push_back({{cell->level(), cell->index(), int(f)}});
        }
      }
      const bool changed = new_keys != keys;
      keys               = std::move(new_keys);
      return Utilities::MPI::logical_or(changed, comm);
    }

    template <int dim>
    void
    GhostPenalty<dim>::add_to_pattern(
      const AffineConstraints<double>   &constraints,
      TrilinosWrappers::SparsityPattern &pattern,
      const unsigned int                 dofs_per_cell) const
    {
      std::vector<types::global_dof_index> a(dofs_per_cell), b(dofs_per_cell);
      for (const auto &g : faces_)
      {
        g.cell->get_dof_indices(a);
        g.neighbor->get_dof_indices(b);
        std::vector<types::global_dof_index> both = a;
        both.insert(both.end(), b.begin(), b.end());
        constraints.add_entries_local_to_global(both, pattern, false);
      }
    }

    namespace
    {
      /// The penalty's matrices of face @p g with the scales @p sv, @p sm,
      /// @p sp (GhostPenalty::assemble): A (velocity and pressure) and M
      /// (the velocity part on the time derivative), with its DoFs.
      template <int dim, typename FaceType, typename Matrices>
      void
      compute_face_matrices(
        const FaceType                                          &g,
        const double                                             sv,
        const double                                             sm,
        const double                                             sp,
        FEInterfaceValues<dim>                                  &fiv,
        const unsigned int                                       ku,
        const unsigned int                                       kp,
        std::vector<std::array<std::array<double, 3>, dim + 1>> &d,
        Matrices                                                &fm)
      {
        fiv.reinit(g.cell,
                   g.face,
                   g.subface,
                   g.neighbor,
                   g.neighbor_face,
                   g.neighbor_subface);
        const unsigned int n_if = fiv.n_current_interface_dofs();
        fm.indices              = fiv.get_interface_dof_indices();
        fm.sv                   = sv;
        fm.sm                   = sm;
        fm.sp                   = sp;
        FullMatrix<double> &A   = fm.A;
        FullMatrix<double> &M   = fm.M;
        A.reinit(n_if, n_if);
        M.reinit(n_if, n_if);
        d.resize(n_if);
        const double h = std::min(mesh_size(g.cell), mesh_size(g.neighbor));
        for (unsigned int q = 0; q < fiv.n_quadrature_points; ++q)
        {
          const Tensor<1, dim> n   = fiv.normal(q);
          const double         JxW = fiv.JxW(q);
          for (unsigned int i = 0; i < n_if; ++i)
            for (unsigned int c = 0; c <= dim; ++c)
            {
              d[i][c][0]             = fiv.jump_in_shape_gradients(i, q, c) * n;
              const Tensor<2, dim> H = fiv.jump_in_shape_hessians(i, q, c);
              d[i][c][1]             = n * (H * n);
              const Tensor<3, dim> T
                = fiv.jump_in_shape_3rd_derivatives(i, q, c);
              double t = 0;
              for (unsigned int a = 0; a < dim; ++a)
                for (unsigned int b = 0; b < dim; ++b)
                  for (unsigned int e = 0; e < dim; ++e)
                    t += T[a][b][e] * n[a] * n[b] * n[e];
              d[i][c][2] = t;
            }
          // h^(2j-1)/(j!)^2 for the velocity, h^(2j+1)/(j!)^2 the pressure.
          const double wu[3] = {h, h * h * h / 4, std::pow(h, 5) / 36};
          const double wp[3]
            = {h * h * h, std::pow(h, 5) / 4, std::pow(h, 7) / 36};
          for (unsigned int i = 0; i < n_if; ++i)
            for (unsigned int j = 0; j < n_if; ++j)
            {
              double u = 0, p = 0;
              for (unsigned int c = 0; c < dim; ++c)
                for (unsigned int o = 0; o < ku && o < 3; ++o)
                  u += wu[o] * d[i][c][o] * d[j][c][o];
              for (unsigned int o = 0; o < kp && o < 3; ++o)
                p += wp[o] * d[i][dim][o] * d[j][dim][o];
              A(i, j) += (sv * u - sp * p) * JxW;
              M(i, j) += sm * u * JxW;
            }
        }
      }
    } // namespace

    template <int dim>
    void
    GhostPenalty<dim>::assemble(const Input                    &in,
                                TrilinosWrappers::SparseMatrix *matrix,
                                ReplicatedSparseMatrix         *change,
                                BlockVector                    &rhs) const
    {
      if (faces_.empty())
        return;
      const auto            &fe       = in.fe;
      const auto            &solution = in.solution;
      const bool             steady   = in.time.steady;
      const auto            &bdf_a    = in.time.a;
      const double           nu       = in.nu;
      const QGauss<dim - 1>  quadrature(fe.degree + 1);
      FEInterfaceValues<dim> fiv(in.mapping,
                                 fe,
                                 quadrature,
                                 update_gradients | update_hessians
                                   | update_3rd_derivatives | update_JxW_values
                                   | update_normal_vectors);
      const unsigned int     ku = fe.degree, kp = fe.degree - 1;
      const double           a0 = in.time.leading();
      // A: the parts acting on the new solution (velocity and pressure), M:
      // the velocity part that acts on the BDF time derivative, so that a
      // steady state does not depend on the time step.
      FullMatrix<double> A;
      Vector<double>     local_rhs, local_u, local_dudt, tmp;
      // Normal derivatives of order 1..3 of each component of shape i.
      std::vector<std::array<std::array<double, 3>, dim + 1>> d;
      std::map<std::array<int, 4>, FaceMatrices>              kept;
      for (const auto &g : faces_)
      {
        // Scales (non-dimensional, U = 1): the viscous and convective
        // velocity scale nu + h, the mass scale h^2 (times a0/dt), and the
        // pressure 1/(nu + h).
        const double h  = std::min(mesh_size(g.cell), mesh_size(g.neighbor));
        const double sv = g.weight * in.gamma_velocity * (nu + h);
        const double sm = g.weight * in.gamma_velocity * h * h;
        const double sp = g.weight * in.gamma_pressure / (nu + h);
        const std::array<int, 4> key{
          {g.cell->level(), g.cell->index(), int(g.face), int(g.subface)}};
        FaceMatrices &fm  = kept[key];
        const auto    old = face_matrices.find(key);
        if (old != face_matrices.end() && old->second.sv == sv
            && old->second.sm == sm && old->second.sp == sp)
          fm = std::move(old->second);
        else
          compute_face_matrices(g, sv, sm, sp, fiv, ku, kp, d, fm);
        const auto        &indices  = fm.indices;
        const unsigned int n_if     = indices.size();
        A                           = fm.A;
        const FullMatrix<double> &M = fm.M;
        local_rhs.reinit(n_if);
        local_u.reinit(n_if);
        local_dudt.reinit(n_if);
        tmp.reinit(n_if);
        for (unsigned int i = 0; i < n_if; ++i)
        {
          local_u(i) = solution(indices[i]);
          if (!steady)
            local_dudt(i) = (bdf_a[0] * solution(indices[i])
                             + bdf_a[1] * in.old_solution(indices[i])
                             + bdf_a[2] * in.history(indices[i]))
                            / in.time.dt;
        }
        A.vmult(local_rhs, local_u);
        if (!steady)
        {
          M.vmult(tmp, local_dudt);
          local_rhs += tmp;
          A.add(a0, M);
        }
        local_rhs *= -1.;
        if (matrix)
          in.constraints.distribute_local_to_global(A, indices, *matrix);
        if (change)
          in.constraints.distribute_local_to_global(A, indices, *change);
        in.constraints.distribute_local_to_global(local_rhs, indices, rhs);
      }
      face_matrices = std::move(kept);
    }

    template class GhostPenalty<2>;
    template class GhostPenalty<3>;
  } // namespace fluid_internal
} // namespace permeate
