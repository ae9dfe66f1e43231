// Cell-list neighbour search, O(N): particles are binned by a counting sort
// into cells no smaller than the largest interaction distance
// (2 r_max + range), and each particle is compared with the particles of its
// own and the adjacent cells only. Periodic directions wrap when they hold
// at least three cells; with fewer, that direction is a single cell and the
// minimum image gives the distance.
#include <permeate/dem/neighbour_search.h>

#include <algorithm>
#include <limits>

namespace permeate
{
  namespace dem
  {
    template <int dim>
    void
    CellList<dim>::find_pairs(const std::vector<Particle<dim>> &particles,
                              const Periodicity<dim>           &periodicity,
                              const double                      range,
                              std::vector<NeighbourPair>       &pairs)
    {
      pairs.clear();
      const std::size_t n = particles.size();
      if (n < 2)
      {
        cell_start.assign(1, 0);
        return;
      }
      const Grid grid = make_grid(particles, periodicity, range);
      bin_particles(particles, grid);
      for (std::size_t p = 0; p < n; ++p)
        add_pairs_of(p, particles, periodicity, range, grid, pairs);
      sort_pairs(particles, pairs);
    }

    template <int dim>
    typename CellList<dim>::Grid
    CellList<dim>::make_grid(const std::vector<Particle<dim>> &particles,
                             const Periodicity<dim>           &periodicity,
                             const double                      range)
    {
      const std::size_t n     = particles.size();
      double            r_max = 0.0;
      Vector<dim>       lo
        = Vector<dim>::Constant(std::numeric_limits<double>::infinity());
      Vector<dim> hi = -lo;
      for (const auto &p : particles)
      {
        r_max = std::max(r_max, p.radius);
        lo    = lo.cwiseMin(p.position);
        hi    = hi.cwiseMax(p.position);
      }
      const double reach = 2.0 * r_max + range;

      // Cells per direction; the total is capped near 2 N so that sparse
      // sets do not allocate huge grids.
      Grid   g;
      double cell_size = reach;
      for (int attempt = 0; attempt < 64; ++attempt)
      {
        double total = 1.0;
        for (int k = 0; k < dim; ++k)
        {
          double extent;
          if (periodicity.periodic[k])
          {
            g.origin(k) = 0.0;
            extent      = periodicity.period(k);
          }
          else
          {
            g.origin(k) = lo(k);
            extent      = hi(k) - lo(k);
          }
          int c      = std::max(1, static_cast<int>(extent / cell_size));
          g.wraps[k] = periodicity.periodic[k] && c >= 3;
          if (periodicity.periodic[k] && c < 3)
            c = 1;
          g.n_cells[k] = c;
          g.size(k)    = std::max(extent / c, cell_size);
          if (periodicity.periodic[k])
            g.size(k) = extent / c;
          total *= c;
        }
        if (total <= 2.0 * n + 8)
          break;
        cell_size *= 1.26;
      }
      return g;
    }

    template <int dim>
    void
    CellList<dim>::bin_particles(const std::vector<Particle<dim>> &particles,
                                 const Grid                       &g)
    {
      const std::size_t n           = particles.size();
      std::size_t       total_cells = 1;
      for (int k = 0; k < dim; ++k)
        total_cells *= g.n_cells[k];

      cell_of.resize(n);
      cell_start.assign(total_cells + 1, 0);
      for (std::size_t p = 0; p < n; ++p)
      {
        std::size_t index = 0;
        for (int k = dim - 1; k >= 0; --k)
        {
          int c = static_cast<int>(
            std::floor((particles[p].position(k) - g.origin(k)) / g.size(k)));
          c     = std::min(std::max(c, 0), g.n_cells[k] - 1);
          index = index * g.n_cells[k] + c;
        }
        cell_of[p] = static_cast<std::uint32_t>(index);
        ++cell_start[index + 1];
      }
      for (std::size_t c = 0; c < total_cells; ++c)
        cell_start[c + 1] += cell_start[c];
      fill.assign(cell_start.begin(), cell_start.end() - 1);
      sorted.resize(n);
      for (std::size_t p = 0; p < n; ++p)
        sorted[fill[cell_of[p]]++] = static_cast<std::uint32_t>(p);
    }

    template <int dim>
    void
    CellList<dim>::add_pairs_of(const std::size_t                 p,
                                const std::vector<Particle<dim>> &particles,
                                const Periodicity<dim>           &periodicity,
                                const double                      range,
                                const Grid                       &g,
                                std::vector<NeighbourPair>       &pairs) const
    {
      // Stencil of neighbour cells: offsets in {-1, 0, 1}^dim, restricted
      // to distinct cells.
      std::array<int, dim> coord;
      std::size_t          rest = cell_of[p];
      for (int k = 0; k < dim; ++k)
      {
        coord[k] = static_cast<int>(rest % g.n_cells[k]);
        rest /= g.n_cells[k];
      }
      const Vector<dim> &xp        = particles[p].position;
      const double       rp        = particles[p].radius;
      int                n_offsets = 1;
      for (int k = 0; k < dim; ++k)
        n_offsets *= 3;
      for (int o = 0; o < n_offsets; ++o)
      {
        int         code   = o;
        bool        valid  = true;
        std::size_t index  = 0;
        std::size_t stride = 1;
        for (int k = 0; k < dim; ++k)
        {
          const int off = code % 3 - 1;
          code /= 3;
          int c = coord[k] + off;
          if (g.n_cells[k] == 1 && off != 0)
          {
            valid = false;
            break;
          }
          if (c < 0 || c >= g.n_cells[k])
          {
            if (!g.wraps[k])
            {
              valid = false;
              break;
            }
            c = (c + g.n_cells[k]) % g.n_cells[k];
          }
          index += stride * c;
          stride *= g.n_cells[k];
        }
        if (!valid)
          continue;
        for (std::uint32_t s = cell_start[index]; s < cell_start[index + 1];
             ++s)
        {
          const std::uint32_t q = sorted[s];
          if (q <= p)
            continue;
          const Vector<dim> d
            = periodicity.difference(xp, particles[q].position);
          const double reach_pq = rp + particles[q].radius + range;
          if (d.squaredNorm() <= reach_pq * reach_pq)
            pairs.push_back({static_cast<std::uint32_t>(p), q});
        }
      }
    }

    template <int dim>
    void
    find_pairs_brute_force(const std::vector<Particle<dim>> &particles,
                           const Periodicity<dim>           &periodicity,
                           const double                      range,
                           std::vector<NeighbourPair>       &pairs)
    {
      pairs.clear();
      for (std::size_t p = 0; p < particles.size(); ++p)
        for (std::size_t q = p + 1; q < particles.size(); ++q)
        {
          const Vector<dim> d = periodicity.difference(particles[p].position,
                                                       particles[q].position);
          const double      reach
            = particles[p].radius + particles[q].radius + range;
          if (d.norm() <= reach)
            pairs.push_back(
              {static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(q)});
        }
      sort_pairs(particles, pairs);
    }

    template <int dim>
    void
    sort_pairs(const std::vector<Particle<dim>> &particles,
               std::vector<NeighbourPair>       &pairs)
    {
      for (auto &pair : pairs)
        if (particles[pair.i].id > particles[pair.j].id)
          std::swap(pair.i, pair.j);
      std::sort(pairs.begin(),
                pairs.end(),
                [&particles](const NeighbourPair &a, const NeighbourPair &b)
                {
                  const ParticleId ai = particles[a.i].id;
                  const ParticleId bi = particles[b.i].id;
                  if (ai != bi)
                    return ai < bi;
                  return particles[a.j].id < particles[b.j].id;
                });
    }

#define PERMEATE_DEM_INSTANTIATE(dim)                               \
  template class CellList<dim>;                                     \
  template void find_pairs_brute_force<dim>(                        \
    const std::vector<Particle<dim>> &,                             \
    const Periodicity<dim> &,                                       \
    double,                                                         \
    std::vector<NeighbourPair> &);                                  \
  template void sort_pairs<dim>(const std::vector<Particle<dim>> &, \
                                std::vector<NeighbourPair> &);

    PERMEATE_DEM_INSTANTIATE(2)
    PERMEATE_DEM_INSTANTIATE(3)
#undef PERMEATE_DEM_INSTANTIATE
  } // namespace dem
} // namespace permeate
