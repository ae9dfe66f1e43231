// Walls seen by the particles: the membrane with one or several slit pores,
// and the lateral boundaries of the domain, as exact geometry.
//
// Domain [0, Lx] x [0, Ly] (x [0, Lz] in 3D). The membrane occupies
// x0 <= x <= x1 outside the pores y0_k < y < y1_k (slits through the
// membrane, extruded along z in 3D). Lateral boundaries (y, and z in 3D) are
// walls or periodic; x is open (feed at the inlet, removal at the outlet)
// unless end_walls closes it.
//
// The solid is a union of bodies: boxes for the membrane (below the first
// pore, between neighbouring pores, above the last; with periodic sides the
// first and last are one block across y = 0 = Ly) and a half-space per
// lateral wall. Each body gives the exact
// nearest point to a particle centre (faces, edges and corners), hence the
// signed distance and the unit normal. Units: m.
#pragma once

#include <permeate/dem/particle.h>

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace permeate
{
  namespace dem
  {
    enum class LateralBoundary
    {
      slip_wall,    ///< a wall for the particles (fluid: slip)
      no_slip_wall, ///< a wall for the particles (fluid: no slip)
      periodic      ///< particles and neighbour search wrap
    };

    /// The domain as the DEM sees it (a plain struct; the flow solver's
    /// geometry module fills it from the same parameters).
    template <int dim>
    struct MembraneGeometry
    {
      /// Lx, Ly (, Lz); paper: 21 d x 6 d.
      Vector<dim> lengths      = default_lengths();
      bool        has_membrane = true;
      /// Membrane x-range [x0, x1]; paper: 10 um thick, centred.
      double membrane_x0 = 5.5e-6;
      double membrane_x1 = 15.5e-6;
      /// The pores' y-ranges [y0, y1], lowest first, disjoint; paper: one
      /// pore of width D = 2, 3, 5 um, centred.
      std::vector<std::array<double, 2>> pores   = {{{2.0e-6, 4.0e-6}}};
      LateralBoundary                    lateral = LateralBoundary::slip_wall;
      /// Walls at x = 0 and x = Lx as well (a closed box, for tests and
      /// benchmarks; the membrane scenes have an open inlet and outlet).
      bool end_walls = false;

      void
      validate() const;

      bool
      periodic() const
      {
        return lateral == LateralBoundary::periodic;
      }

      static Vector<dim>
      default_lengths()
      {
        Vector<dim> l;
        l(0) = 21.0e-6;
        l(1) = 6.0e-6;
        if constexpr (dim == 3)
          l(2) = 6.0e-6;
        return l;
      }
    };

    /// One solid body: an axis-aligned box (possibly unbounded along some
    /// axes) or a half-space.
    template <int dim>
    struct WallBody
    {
      Vector<dim> lower;       ///< box lower corner (-inf allowed)
      Vector<dim> upper;       ///< box upper corner (+inf allowed)
      bool        is_membrane; ///< membrane surface (DLVO acts) or lateral
      std::string name;
    };

    /// Nearest point of a wall body to a point.
    template <int dim>
    struct WallDistance
    {
      /// Signed distance from the point to the body surface (negative inside
      /// the solid).
      double distance;
      /// Unit vector from the point towards the body (direction in which a
      /// repulsive wall force pushes the particle: -normal).
      Vector<dim> normal;
    };

    /// The list of wall bodies of a geometry, with exact distance queries.
    template <int dim>
    class Walls
    {
    public:
      /// Largest number of wall bodies any geometry produces.
      static constexpr unsigned int max_bodies = max_wall_bodies<dim>;

      Walls() = default;
      explicit Walls(const MembraneGeometry<dim> &geometry);

      unsigned int
      n_bodies() const
      {
        return static_cast<unsigned int>(bodies.size());
      }

      const WallBody<dim> &
      body(const unsigned int b) const
      {
        return bodies[b];
      }

      /// Exact signed distance and normal from @p x to body @p b.
      WallDistance<dim>
      distance(const unsigned int b, const Vector<dim> &x) const;

      /// A lower bound of distance(b, x) (exact outside the body's slab in
      /// the farthest direction), cheap enough for every particle and
      /// sub-step: the largest distance outside the box along one axis.
      double
      distance_lower_bound(const unsigned int b, const Vector<dim> &x) const
      {
        const WallBody<dim> &body  = bodies[b];
        double               bound = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < dim; ++k)
          bound
            = std::max(bound,
                       std::max(body.lower(k) - x(k), x(k) - body.upper(k)));
        return bound;
      }

      /// Smallest signed distance from @p x to any body (+inf if none).
      double
      min_distance(const Vector<dim> &x) const;

    private:
      std::vector<WallBody<dim>> bodies;
    };
  } // namespace dem
} // namespace permeate
