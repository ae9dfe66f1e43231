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
        if (pores.empty())
          throw std::invalid_argument(
            "DEM geometry: a membrane needs at least one pore.");
        if (pores.size() + 1 + 2 * dim > max_wall_bodies<dim>)
          throw std::invalid_argument(
            "DEM geometry: too many pores for the wall bodies a particle "
            "keeps springs for (max_wall_bodies).");
        double below = 0;
        for (const auto &[y0, y1] : pores)
        {
          if (!(y0 < y1) || y0 < below || y1 > lengths(1))
            throw std::invalid_argument(
              "DEM geometry: each pore [y0, y1] must satisfy y0 < y1, lie "
              "in [0, Ly] and above the previous pore.");
          below = y1;
        }
      }
    }

    namespace
    {
      /// The name of membrane block k of the n + 1 around n pores (messages).
      std::string
      block_name(const std::size_t k, const std::size_t n)
      {
        const std::string pore = n == 1 ? "the pore" : "the first pore";
        if (k == 0)
          return "membrane below " + pore;
        if (k == n)
          return "membrane above " + (n == 1 ? pore : "the last pore");
        return "membrane between pores " + std::to_string(k) + " and "
               + std::to_string(k + 1);
      }
    } // namespace

    template <int dim>
    Walls<dim>::Walls(const MembraneGeometry<dim> &g)
    {
      g.validate();
      const double inf = std::numeric_limits<double>::infinity();
      const double Ly  = g.lengths(1);

      if (g.has_membrane)
      {
        // The solid blocks between the pores: k = 0 below the first pore,
        // k = N above the last.
        const std::size_t n = g.pores.size();
        for (std::size_t k = 0; k <= n; ++k)
        {
          WallBody<dim> block;
          block.lower.setConstant(-inf);
          block.upper.setConstant(inf);
          block.lower(0)    = g.membrane_x0;
          block.upper(0)    = g.membrane_x1;
          block.is_membrane = true;
          block.name        = block_name(k, n);
          if (k > 0)
            block.lower(1) = g.pores[k - 1][1];
          if (k < n)
            block.upper(1) = g.pores[k][0];
          if (g.periodic())
          {
            // One solid block across the periodic boundary, seen from
            // y in [0, Ly) through its two nearest images.
            if (k == 0)
              block.lower(1) = g.pores[n - 1][1] - Ly;
            if (k == n)
              block.upper(1) = g.pores[0][0] + Ly;
          }
          else if ((k == 0 && !(g.pores[0][0] > 0))
                   || (k == n && !(g.pores[n - 1][1] < Ly)))
            continue; // a pore reaching the lateral wall: no block there
          bodies.push_back(block);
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
