// The capacitance preconditioner of the local-update solver (Fluid
// solver/Particle preconditioner = capacitance, or auto with one block):
// Woodbury's identity on the operator change (Woodbury 1950; Hager 1989,
// SIAM Rev. 31:221, "Updating the inverse of a matrix").
//
// With A0 the factorised particle-free operator and the change C = dA -
// B D^-1 B^T supported on the DoFs M (source/fluid/local_update_solver.cc),
// A_r = A0 + E_M C E_M^T and, with G = E_M^T A0^-1 E_M (the entries of
// A0^-1 on M),
//
//   A_r^-1 r = g - A0^-1 E_M C x,   g = A0^-1 r,   (I + G C) x = g_M:
//
// two solves with A0 (the second with a right-hand side on M only, which
// MUMPS prunes) and a dense solve of the size of M (a few hundred DoFs for a
// particle at d/h = 4). G comes from MUMPS's inverse entries (ICNTL(30)) and
// is kept from step to step: a body moving into new cells adds only their
// DoFs, whose columns of A0^-1 come from A0 and whose rows from A0^T.
// Each connected block of C is treated on its own; blocks (particles apart)
// couple through A0^-1, which the outer FGMRES resolves.
#include <permeate/fluid/navier_stokes.h>

#include "solver_internals.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <numeric>

namespace permeate
{
  using namespace dealii;
  using TrilinosVector = TrilinosWrappers::MPI::Vector;

  namespace
  {
    extern "C"
    {
      void
      dgetrf_(const int *, const int *, double *, const int *, int *, int *);
      void
      dgetrs_(const char *,
              const int *,
              const int *,
              const double *,
              const int *,
              const int *,
              double *,
              const int *,
              int *);
      void
      daxpy_(const int *,
             const double *,
             const double *,
             const int *,
             double *,
             const int *);
    }

    /// y += a x for dense columns of length n, with BLAS's daxpy.
    void
    add_column(const unsigned int n, const double a, const double *x, double *y)
    {
      const int size = n, one = 1;
      daxpy_(&size, &a, x, &one, y, &one);
    }

    /// |a cap b| for sorted lists.
    std::size_t
    overlap(const std::vector<unsigned int> &a,
            const std::vector<unsigned int> &b)
    {
      std::size_t i = 0, j = 0, k = 0;
      while (i < a.size() && j < b.size())
        if (a[i] < b[j])
          ++i;
        else if (b[j] < a[i])
          ++j;
        else
        {
          ++k;
          ++i;
          ++j;
        }
      return k;
    }

    /// auto: the capacitance preconditioner for one block of at most this
    /// many DoFs. Several blocks interact through A0^-1 (measured on the D =
    /// 5 um pore with four particles 1.5 d apart: 5.6 FGMRES iterations of
    /// two solves each, against 6 of one for the patch), and a big block
    /// makes a big dense capacitance matrix (cubic cost).
    constexpr unsigned int largest_capacitance_block = 2000;
  } // namespace

  namespace fluid_internal
  {
    void
    CapacitanceBlock::factorize()
    {
      const int n    = positions.size();
      int       info = 0;
      pivots.resize(n);
      dgetrf_(&n, &n, K.data(), &n, pivots.data(), &info);
      AssertThrow(info == 0,
                  ExcMessage("the capacitance matrix of the local update is "
                             "singular (LAPACK dgetrf: "
                             + std::to_string(info) + ")"));
    }

    void
    CapacitanceBlock::solve(double *v) const
    {
      const int  n = positions.size(), one = 1;
      int        info  = 0;
      const char trans = 'N';
      dgetrs_(&trans, &n, &one, K.data(), &n, pivots.data(), v, &n, &info);
    }
  } // namespace fluid_internal

  namespace
  {
    /// The change in rows of patch positions and its connected blocks
    /// (joined where D^-1 couples two bodies); the block of every body.
    std::vector<std::vector<unsigned int>>
    capacitance_block_members(
      const fluid_internal::PatchSolver                         &ps,
      std::vector<std::vector<std::pair<unsigned int, double>>> &rows,
      std::vector<int>                                          &body_block)
    {
      // The change on its own DoFs M in rows of patch positions (= positions
      // in M): C = dA - B D^-1 B^T, the cell and face part dA as a sparse
      // matrix, the rigid part as a low-rank term.
      const unsigned int n = ps.dofs.size();
      const unsigned int m = ps.n_rigid();
      const auto        &C = ps.change;
      rows.assign(n, {});
      for (unsigned int r = 0; r < C.rows.size(); ++r)
        for (unsigned int e = C.row_start[r]; e < C.row_start[r + 1]; ++e)
          rows[ps.change_row_in_patch[r]].emplace_back(
            ps.change_column_in_patch[e], C.values[e]);

      // Its connected blocks: of the pattern of dA (structurally symmetric:
      // cell and face couplings), joined where D^-1 couples two bodies (a
      // contact between them).
      std::vector<int> block_of(n, -1);
      int              n_blocks = 0;
      for (unsigned int seed = 0; seed < n; ++seed)
      {
        if (block_of[seed] >= 0)
          continue;
        std::vector<unsigned int> queue(1, seed);
        block_of[seed] = n_blocks;
        for (std::size_t q = 0; q < queue.size(); ++q)
          for (const auto &[c, v] : rows[queue[q]])
            if (block_of[c] < 0)
            {
              block_of[c] = n_blocks;
              queue.push_back(c);
            }
        ++n_blocks;
      }
      std::vector<int> root(n_blocks);
      std::iota(root.begin(), root.end(), 0);
      const auto find = [&](int b)
      {
        while (root[b] != b)
          b = root[b] = root[root[b]];
        return b;
      };
      body_block.assign(m, -1);
      for (unsigned int k = 0; k < m; ++k)
        if (!ps.rigid_rows_in_patch[k].empty())
          body_block[k] = block_of[ps.rigid_rows_in_patch[k][0]];
      for (unsigned int k = 0; k < m; ++k)
      {
        for (const unsigned int p : ps.rigid_rows_in_patch[k])
          root[find(block_of[p])] = find(body_block[k]);
        for (unsigned int l = 0; l < m; ++l)
          if (ps.rigid_block_inverse(k, l) != 0. && body_block[k] >= 0
              && body_block[l] >= 0)
            root[find(body_block[k])] = find(body_block[l]);
      }
      std::map<int, unsigned int>            block_index;
      std::vector<std::vector<unsigned int>> members;
      for (unsigned int p = 0; p < n; ++p)
      {
        const int r            = find(block_of[p]);
        const auto [it, fresh] = block_index.emplace(r, members.size());
        if (fresh)
          members.emplace_back();
        members[it->second].push_back(p);
      }
      // The blocks of the bodies (their root block).
      for (unsigned int k = 0; k < m; ++k)
        if (body_block[k] >= 0)
          body_block[k] = block_index[find(body_block[k])];
      return members;
    }

    /// K = I + G C of one block, factorised.
    void
    build_capacitance_block(
      const fluid_internal::PatchSolver &ps,
      fluid_internal::CapacitanceBlock  &block,
      const std::vector<unsigned int>   &positions,
      const std::vector<std::vector<std::pair<unsigned int, double>>> &rows,
      const std::vector<unsigned int>                                 &bodies,
      const fluid_internal::InverseCache                              &cache)
    {
      // K = I + G_b dA_b - (G_b B_b) D_b^-1 B_b^T, with G_b from the cache
      // (column major).
      const unsigned int        nb = positions.size(), nc = cache.dofs.size();
      std::vector<unsigned int> at(nb);
      for (unsigned int k = 0, c = 0; k < nb; ++k)
      {
        while (cache.dofs[c] != ps.dofs[positions[k]])
          ++c;
        at[k] = c;
      }
      block.positions = positions;
      block.rows.assign(nb, {});
      std::vector<int> local(ps.dofs.size(), -1);
      for (unsigned int k = 0; k < nb; ++k)
        local[positions[k]] = k;
      for (unsigned int k = 0; k < nb; ++k)
        for (const auto &[c, v] : rows[positions[k]])
          block.rows[k].emplace_back(local[c], v);
      std::vector<double> Gb(std::size_t(nb) * nb);
      for (unsigned int k = 0; k < nb; ++k)
      {
        const double *g = &cache.G[std::size_t(at[k]) * nc];
        for (unsigned int i = 0; i < nb; ++i)
          Gb[std::size_t(k) * nb + i] = g[at[i]];
      }
      block.K.assign(std::size_t(nb) * nb, 0.);
      for (unsigned int i = 0; i < nb; ++i)
        block.K[std::size_t(i) * nb + i] = 1.;
      // K(:, j) += G_b(:, k) dA(k, j): nb x nnz(dA_b) multiply-adds, the
      // largest cost of the build beside the LU factorisation.
      for (unsigned int k = 0; k < nb; ++k)
      {
        const double *g = &Gb[std::size_t(k) * nb];
        for (const auto &[j, c] : block.rows[k])
          add_column(nb, c, g, &block.K[std::size_t(j) * nb]);
      }
      // The rigid part: the block's bodies, their columns B_b (local
      // positions) and D^-1 restricted to them.
      block.bodies          = bodies;
      const unsigned int nr = bodies.size();
      block.rigid_columns.assign(nr, {});
      for (unsigned int a = 0; a < nr; ++a)
      {
        const auto &col = ps.rigid_columns[bodies[a]];
        for (unsigned int r = 0; r < col.rows.size(); ++r)
          block.rigid_columns[a].emplace_back(
            local[ps.rigid_rows_in_patch[bodies[a]][r]],
            col.values[col.row_start[r]]);
      }
      block.rigid_inverse.assign(nr * nr, 0.);
      for (unsigned int a = 0; a < nr; ++a)
        for (unsigned int c = 0; c < nr; ++c)
          block.rigid_inverse[a * nr + c]
            = ps.rigid_block_inverse(bodies[a], bodies[c]);
      // GB = G_b B_b (nb x nr); K(:, j) -= sum_a GB(:, a) D^-1(a, c) B_c(j).
      std::vector<double> GB(std::size_t(nb) * nr, 0.), w(nb);
      for (unsigned int a = 0; a < nr; ++a)
        for (const auto &[k, v] : block.rigid_columns[a])
          add_column(nb, v, &Gb[std::size_t(k) * nb], &GB[std::size_t(a) * nb]);
      for (unsigned int c = 0; c < nr; ++c)
      {
        std::fill(w.begin(), w.end(), 0.);
        for (unsigned int a = 0; a < nr; ++a)
          add_column(nb,
                     block.rigid_inverse[a * nr + c],
                     &GB[std::size_t(a) * nb],
                     w.data());
        for (const auto &[j, v] : block.rigid_columns[c])
          add_column(nb, -v, w.data(), &block.K[std::size_t(j) * nb]);
      }
      block.factorize();
    }

    /// Extend @p cache so that it holds (A0^-1) on @p dofs.
    void
    update_inverse_cache(fluid_internal::PatchSolver     &ps,
                         fluid_internal::InverseCache    &cache,
                         const std::vector<unsigned int> &dofs,
                         TimerOutput                     &timer)
    {
      std::vector<unsigned int> missing;
      std::set_difference(dofs.begin(),
                          dofs.end(),
                          cache.dofs.begin(),
                          cache.dofs.end(),
                          std::back_inserter(missing));
      if (missing.empty())
        return;
      TimerOutput::Scope t(timer, "inverse entries");
      if (cache.dofs.empty()
          || cache.dofs.size() + missing.size() > 2 * dofs.size())
      {
        cache.dofs = dofs;
        cache.G    = ps.base->solver.inverse_entries(dofs, dofs);
        return;
      }
      std::vector<unsigned int> all;
      std::merge(cache.dofs.begin(),
                 cache.dofs.end(),
                 missing.begin(),
                 missing.end(),
                 std::back_inserter(all));
      // G(all, missing) from A0, and G(missing, old) = (A0^-T)(old, missing)^T
      // from the factorisation of A0^T. (MUMPS 5.5 ignores ICNTL(9), the
      // transposed solve, in the inverse-entries mode ICNTL(30): tried
      // 2026-12-24, the entries came back untransposed, up to 19% off where
      // A0^-1 is not symmetric, while those of A0^T agree with the direct
      // entries to 1e-13.)
      const auto new_columns = ps.base->solver.inverse_entries(all, missing);
      const auto new_rows
        = ps.base->transpose.inverse_entries(cache.dofs, missing);
      const std::size_t   na = all.size(), no = cache.dofs.size();
      std::vector<double> G(na * na);
      std::vector<int>    old_index(na, -1), missing_index(na, -1);
      for (std::size_t i = 0, o = 0, q = 0; i < na; ++i)
        if (o < no && cache.dofs[o] == all[i])
          old_index[i] = o++;
        else
          missing_index[i] = q++;
      for (std::size_t j = 0; j < na; ++j)
        for (std::size_t i = 0; i < na; ++i)
        {
          double g;
          if (missing_index[j] >= 0)
            g = new_columns[missing_index[j] * na + i];
          else if (missing_index[i] >= 0)
            g = new_rows[missing_index[i] * no + old_index[j]];
          else
            g = cache.G[old_index[j] * no + old_index[i]];
          G[j * na + i] = g;
        }
      cache.dofs = std::move(all);
      cache.G    = std::move(G);
    }

  } // namespace

  bool
  fluid_internal::capacitance::build(fluid_internal::PatchSolver &ps,
                                     const bool                   automatic,
                                     TimerOutput                 &timer)
  {
    std::vector<std::vector<std::pair<unsigned int, double>>> rows;
    std::vector<int>                                          body_block;
    const auto members = capacitance_block_members(ps, rows, body_block);
    if (automatic
        && (members.size() != 1
            || members[0].size() > largest_capacitance_block))
      return false;

    // For each block: G = (A0^-1) on its DoFs from the cache of the last
    // steps (the one it overlaps most), extended by the DoFs the bodies
    // have newly reached; then K = I + G C.
    std::vector<fluid_internal::InverseCache> old_caches;
    std::swap(old_caches, ps.base->caches);
    std::vector<bool> used(old_caches.size(), false);
    ps.blocks.clear();
    for (unsigned int b = 0; b < members.size(); ++b)
    {
      std::vector<unsigned int> dofs(members[b].size());
      for (unsigned int k = 0; k < members[b].size(); ++k)
        dofs[k] = ps.dofs[members[b][k]];
      int         best         = -1;
      std::size_t best_overlap = 0;
      for (unsigned int c = 0; c < old_caches.size(); ++c)
        if (!used[c])
        {
          const std::size_t o = overlap(dofs, old_caches[c].dofs);
          if (o > best_overlap)
          {
            best         = c;
            best_overlap = o;
          }
        }
      fluid_internal::InverseCache cache;
      if (best >= 0)
      {
        used[best] = true;
        cache      = std::move(old_caches[best]);
      }
      update_inverse_cache(ps, cache, dofs, timer);
      // (In place: the block's LU factors live in it.)
      ps.blocks.emplace_back();
      std::vector<unsigned int> bodies;
      for (unsigned int k = 0; k < body_block.size(); ++k)
        if (body_block[k] == int(b))
          bodies.push_back(k);
      build_capacitance_block(
        ps, ps.blocks.back(), members[b], rows, bodies, cache);
      ps.base->caches.push_back(std::move(cache));
    }
    return true;
  }

  void
  fluid_internal::capacitance::apply(const fluid_internal::PatchSolver &ps,
                                     TrilinosVector                    &z,
                                     const TrilinosVector              &r)
  {
    // g = A0^-1 r; x_b = K_b^-1 g_b; z = g - A0^-1 E C x.
    auto &w = ps.work;
    ps.base->solver.solve(z, r);
    ps.patch_indices.gather(z, w.z_P);
    std::fill(w.w_P.begin(), w.w_P.end(), 0.);
    std::vector<double> v, btv, dbtv;
    for (const auto &block : ps.blocks)
    {
      const unsigned int nb = block.positions.size();
      v.resize(nb);
      for (unsigned int k = 0; k < nb; ++k)
        v[k] = w.z_P[block.positions[k]];
      block.solve(v.data());
      for (unsigned int k = 0; k < nb; ++k)
      {
        double s = 0;
        for (const auto &[j, c] : block.rows[k])
          s += c * v[j];
        w.w_P[block.positions[k]] = s;
      }
      // - B_b D_b^-1 B_b^T x_b.
      const unsigned int nr = block.bodies.size();
      btv.assign(nr, 0.);
      dbtv.assign(nr, 0.);
      for (unsigned int a = 0; a < nr; ++a)
        for (const auto &[k, c] : block.rigid_columns[a])
          btv[a] += c * v[k];
      for (unsigned int a = 0; a < nr; ++a)
        for (unsigned int c = 0; c < nr; ++c)
          dbtv[a] += block.rigid_inverse[a * nr + c] * btv[c];
      for (unsigned int a = 0; a < nr; ++a)
        for (const auto &[k, c] : block.rigid_columns[a])
          w.w_P[block.positions[k]] -= c * dbtv[a];
    }
    std::vector<unsigned int> indices;
    std::vector<double>       values;
    for (unsigned int k = 0; k < ps.dofs.size(); ++k)
      if (w.w_P[k] != 0.)
      {
        indices.push_back(ps.dofs[k]);
        values.push_back(w.w_P[k]);
      }
    ps.base->solver.solve_sparse(w.delta, indices, values);
    z -= w.delta;
  }

} // namespace permeate
