// Exact distance from a point to the membrane bodies and lateral walls
// (see wall_geometry.h). For a box the nearest point is the componentwise
// clamp of the point into the box: this is exact on faces, edges and
// corners. Inside the solid the distance is minus the depth below the
// nearest face. Units: m.
#include <permeate/dem/wall_geometry.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace permeate
{
  namespace dem
  {
    template <int dim>
    void
    MembraneGeometry<dim>::validate() const
    {
      for (int k = 0; k < dim; ++k)
        if (!(lengths(k) > 0))
          throw std::invalid_argument(
            "DEM geometry: domain lengths must be > 0.");
      if (has_membrane)
      {
        if (!(membrane_x0 < membrane_x1))
          throw std::invalid_argument(
            "DEM geometry: membrane x0 must be < x1.");
        if (!(pore_y0 < pore_y1) || pore_y0 < 0 || pore_y1 > lengths(1))
          throw std::invalid_argument(
            "DEM geometry: the pore [y0, y1] must satisfy 0 <= y0 < y1 <= "
            "Ly.");
      }
    }

    template <int dim>
    Walls<dim>::Walls(const MembraneGeometry<dim> &g)
    {
      g.validate();
      const double inf = std::numeric_limits<double>::infinity();
      const double Ly  = g.lengths(1);

      if (g.has_membrane)
      {
        WallBody<dim> lower, upper;
        lower.lower.setConstant(-inf);
        lower.upper.setConstant(inf);
        upper.lower.setConstant(-inf);
        upper.upper.setConstant(inf);
        lower.lower(0) = upper.lower(0) = g.membrane_x0;
        lower.upper(0) = upper.upper(0) = g.membrane_x1;
        lower.is_membrane = upper.is_membrane = true;
        lower.name                            = "membrane below the pore";
        upper.name                            = "membrane above the pore";
        lower.upper(1)                        = g.pore_y0;
        upper.lower(1)                        = g.pore_y1;
        if (g.periodic())
        {
          // One solid block across the periodic boundary, seen from
          // y in [0, Ly) through its two nearest images.
          lower.lower(1) = g.pore_y1 - Ly;
          upper.upper(1) = g.pore_y0 + Ly;
          bodies.push_back(lower);
          bodies.push_back(upper);
        }
        else
        {
          if (g.pore_y0 > 0)
            bodies.push_back(lower);
          if (g.pore_y1 < Ly)
            bodies.push_back(upper);
        }
      }

      if (!g.periodic() || g.end_walls)
        for (int k = (g.end_walls ? 0 : 1); k < dim; ++k)
          if (k == 0 || !g.periodic())
          {
            WallBody<dim> below, above;
            below.lower.setConstant(-inf);
            below.upper.setConstant(inf);
            above.lower.setConstant(-inf);
            above.upper.setConstant(inf);
            below.upper(k)    = 0.0;
            above.lower(k)    = g.lengths(k);
            below.is_membrane = above.is_membrane = false;
            below.name = std::string("wall ") + char('x' + k) + " = 0";
            above.name = std::string("wall ") + char('x' + k) + " = L";
            bodies.push_back(below);
            bodies.push_back(above);
          }
    }

    template <int dim>
    WallDistance<dim>
    Walls<dim>::distance(const unsigned int b, const Vector<dim> &x) const
    {
      const WallBody<dim> &body = bodies[b];
      Vector<dim>          nearest;
      bool                 inside = true;
      for (int k = 0; k < dim; ++k)
      {
        nearest(k) = std::min(std::max(x(k), body.lower(k)), body.upper(k));
        if (nearest(k) != x(k))
          inside = false;
      }
      WallDistance<dim> result;
      if (!inside)
      {
        const Vector<dim> d    = nearest - x;
        const double      norm = d.norm();
        result.distance        = norm;
        result.normal          = d / norm;
        return result;
      }
      // Centre inside the solid: leave through the nearest face.
      double depth = std::numeric_limits<double>::infinity();
      int    axis  = 0;
      double side  = 1.0;
      for (int k = 0; k < dim; ++k)
      {
        const double to_lower = x(k) - body.lower(k);
        const double to_upper = body.upper(k) - x(k);
        if (to_lower < depth)
        {
          depth = to_lower;
          axis  = k;
          side  = 1.0; // the face is below: push towards -k
        }
        if (to_upper < depth)
        {
          depth = to_upper;
          axis  = k;
          side  = -1.0;
        }
      }
      result.distance = -depth;
      result.normal.setZero();
      // Normal points into the solid (away from the face the particle must
      // leave through), so that -normal pushes it out.
      result.normal(axis) = side;
      return result;
    }

    template <int dim>
    double
    Walls<dim>::min_distance(const Vector<dim> &x) const
    {
      double d = std::numeric_limits<double>::infinity();
      for (unsigned int b = 0; b < bodies.size(); ++b)
        d = std::min(d, distance(b, x).distance);
      return d;
    }

    template struct MembraneGeometry<2>;
    template struct MembraneGeometry<3>;
    template class Walls<2>;
    template class Walls<3>;
  } // namespace dem
} // namespace permeate
