// The axis-aligned bounding box of a cell's vertices: the cheap test of
// whether a cell can meet an immersed particle.
#pragma once

#include <deal.II/base/bounding_box.h>

#include <algorithm>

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
} // namespace permeate
