// The distance from a point to an axis-aligned box (a cell's
// bounding_box(), or a block of the membrane): the cheap test of whether a
// cell can meet a particle, and of whether a particle lies in the fluid.
#pragma once

#include <deal.II/base/bounding_box.h>

#include <algorithm>
#include <cmath>

namespace permeate
{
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
