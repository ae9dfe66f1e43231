// The axis-aligned bounding box of a cell's vertices: the cheap test of
// whether a cell can meet an immersed particle.
#pragma once

#include <deal.II/base/bounding_box.h>

#include <algorithm>
#include <cmath>

namespace permeate
{
  template <int dim, typename CellIterator>
  dealii::BoundingBox<dim>
  cell_bounding_box(const CellIterator &cell)
  {
    dealii::Point<dim> lo = cell->vertex(0), hi = cell->vertex(0);
    for (const unsigned int v : cell->vertex_indices())
      for (unsigned int d = 0; d < dim; ++d)
      {
        lo[d] = std::min(lo[d], cell->vertex(v)[d]);
        hi[d] = std::max(hi[d], cell->vertex(v)[d]);
      }
    return dealii::BoundingBox<dim>(std::make_pair(lo, hi));
  }

  /// Distance from a point to an axis-aligned box (0 inside).
  template <int dim>
  double
  distance_to_box(const dealii::Point<dim>       &p,
                  const dealii::BoundingBox<dim> &box)
  {
    double s = 0;
    for (unsigned int d = 0; d < dim; ++d)
    {
      const double e
        = std::max({box.lower_bound(d) - p[d], 0., p[d] - box.upper_bound(d)});
      s += e * e;
    }
    return std::sqrt(s);
  }
} // namespace permeate
