// The body-fitted particle mesh: the fluid region of the membrane pore (or
// the plain channel) with one disk cut out, meshed by gmsh.
//
// The program writes a .geo file into the output directory (OpenCASCADE
// kernel: the channel rectangle minus the two membrane blocks minus the
// disk, fragmented with the pore inlet and outlet plane segments x = x0 and
// x = x1, y0 < y < y1, so that mesh faces lie on those planes), runs the
// `gmsh' executable on it (frontal-Delaunay triangles recombined by the
// blossom algorithm and subdivided into an all-quadrilateral mesh,
// -format msh22), and reads the result with GridIn::read_msh into a serial
// Triangulation that is copied into the distributed one.
//
// Cell sizes (final, after gmsh's subdivision; halved by each of
// Mesh/Global refinements, so that the levels of a convergence study are
// nested):
//   h = min( h_far, h_pore in and near the pore, d/N + g dist_p,
//            (dist_p + dist_w) / 4 )
// with dist_p the distance from the particle surface and dist_w that from
// the nearest wall: the last term grades the mesh into a narrow gap between
// the particle and a wall (about four cells across it).
//
// Boundary ids as in BoundaryIds (geometry/domain.h), the particle surface
// BoundaryIds::particle; a PolarManifold on the particle surface and a
// TransfiniteInterpolationManifold on the cells that touch it, so that the
// refinements and the solver's MappingQ follow the circle.
#pragma once

#include <permeate/geometry/domain.h>

namespace permeate
{
  /// Manifold ids of the body-fitted particle mesh.
  namespace ParticleManifoldIds
  {
    constexpr dealii::types::manifold_id surface = 1; ///< PolarManifold
    constexpr dealii::types::manifold_id cells   = 2; ///< transfinite
  } // namespace ParticleManifoldIds

  /// Whether the pore plane x = @p x_plane (non-dimensional) is fragmented
  /// into the mesh, so that mesh faces lie on it. Not when the particle
  /// surface comes within half its cell size d/N of tangency with the plane
  /// (a disk touching the plane would leave two cusps of zero angle, which
  /// no quadrilateral mesh can fill): the plane means are then sampled
  /// (reference/body_fitted_particle.cc).
  template <int dim>
  bool
  plane_is_meshed(const Domain<dim> &domain, double x_plane);

  /// Write the .geo file, run gmsh, read the mesh into @p tria with boundary
  /// and manifold ids (non-dimensional coordinates of @p domain; the sizes and
  /// the directory from its mesh_particles()). Collective;
  /// rank 0 runs gmsh. Throws std::runtime_error if gmsh is missing or fails.
  template <int dim>
  void
  create_particle_mesh(
    const Domain<dim>                                      &domain,
    dealii::parallel::distributed::Triangulation<dim, dim> &tria);
} // namespace permeate
