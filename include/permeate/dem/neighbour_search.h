// Neighbour search by cell lists: all pairs whose surface separation is at
// most a given range, in O(N) time, with periodic wrapping along the lateral
// directions. Pairs are returned ordered by (smaller id, larger id), the
// canonical order in which interactions are summed (results do not depend
// on the order in which particles are stored).
#pragma once

#include <permeate/dem/particle.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace permeate
{
  namespace dem
  {
    /// Periodicity of the search box: per direction, whether it wraps and
    /// the period.
    template <int dim>
    struct Periodicity
    {
      std::array<bool, dim> periodic{};
      Vector<dim>           period = Vector<dim>::Zero();

      /// Minimum-image difference b - a.
      Vector<dim>
      difference(const Vector<dim> &a, const Vector<dim> &b) const
      {
        Vector<dim> d = b - a;
        for (int k = 0; k < dim; ++k)
          if (periodic[k])
            d(k) -= period(k) * std::nearbyint(d(k) / period(k));
        return d;
      }

      /// Maps a position into the periodic box [0, L).
      void
      wrap(Vector<dim> &x) const
      {
        for (int k = 0; k < dim; ++k)
          if (periodic[k])
          {
            x(k) -= period(k) * std::floor(x(k) / period(k));
            if (x(k) >= period(k))
              x(k) = 0.0;
          }
      }
    };

    /// A candidate pair: storage indices i, j with id(i) < id(j).
    struct NeighbourPair
    {
      std::uint32_t i;
      std::uint32_t j;
    };

    template <int dim>
    class CellList
    {
    public:
      /// Finds all pairs with |x_i - x_j| - r_i - r_j <= range. Reuses its
      /// buffers: no allocation once they have grown.
      void
      find_pairs(const std::vector<Particle<dim>> &particles,
                 const Periodicity<dim>           &periodicity,
                 double                            range,
                 std::vector<NeighbourPair>       &pairs);

      /// Number of cells of the last search (diagnostics).
      std::size_t
      n_cells() const
      {
        return cell_start.empty() ? 0 : cell_start.size() - 1;
      }

    private:
      /// The cells of one search: count, wrapping, origin and size per
      /// direction.
      struct Grid
      {
        std::array<int, dim>  n_cells;
        std::array<bool, dim> wraps;
        Vector<dim>           origin;
        Vector<dim>           size;
      };

      // The steps of find_pairs(), apart so that each stays short: choose
      // the grid, bin the particles into it (counting sort), and list the
      // pairs of particle @p p with the particles of its neighbour cells.
      static Grid
      make_grid(const std::vector<Particle<dim>> &particles,
                const Periodicity<dim>           &periodicity,
                double                            range);

      void
      bin_particles(const std::vector<Particle<dim>> &particles,
                    const Grid                       &grid);

      void
      add_pairs_of(std::size_t                       p,
                   const std::vector<Particle<dim>> &particles,
                   const Periodicity<dim>           &periodicity,
                   double                            range,
                   const Grid                       &grid,
                   std::vector<NeighbourPair>       &pairs) const;

      std::vector<std::uint32_t> cell_of;
      std::vector<std::uint32_t> cell_start;
      std::vector<std::uint32_t> sorted;
      std::vector<std::uint32_t> fill;
    };

    /// O(N^2) reference for the tests.
    template <int dim>
    void
    find_pairs_brute_force(const std::vector<Particle<dim>> &particles,
                           const Periodicity<dim>           &periodicity,
                           double                            range,
                           std::vector<NeighbourPair>       &pairs);

    /// Sorts pairs into canonical (id_i, id_j) order and orients each pair
    /// so that id(i) < id(j).
    template <int dim>
    void
    sort_pairs(const std::vector<Particle<dim>> &particles,
               std::vector<NeighbourPair>       &pairs);
  } // namespace dem
} // namespace permeate
