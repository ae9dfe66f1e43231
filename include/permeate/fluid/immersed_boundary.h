// Rigid bodies immersed in the flow, as the flow solver sees them: the one
// narrow interface between fluid/ and the particles (coupling/).
//
// The bodies are not fitted by the mesh. Each step, the coupling classifies
// every cell (locally owned and ghost) against the bodies' surfaces Gamma
// and hands the flow solver, for each cut cell, a quadrature of its fluid
// part and of the pieces of Gamma inside it. The flow solver then solves
// the Navier-Stokes equations on the fluid domain only (a cut finite element
// method, CutFEM: Burman, Claus, Hansbo, Larson & Massing 2015, IJNME
// 104:472), with the no-slip condition u = V + omega x (x - X) on Gamma
// imposed by Nitsche's method (a consistent surface penalty), a ghost
// penalty on the faces of cut cells for stability whatever the cut, and the
// velocities V, omega of free bodies as unknowns of the same system
// (source/fluid/nitsche_surface.cc has the equations).
//
// Cell locations (d(x) the signed distance to Gamma, > 0 in the fluid):
//   fluid      no body meets the cell
//   cut        Gamma crosses the cell: fluid part + surface pieces
//   extension  the cell lies inside a body but within the extension width
//              delta of its surface: no fluid, but its degrees of freedom
//              are kept active and tied to the fluid by the ghost penalty,
//              so that the solution there is the smooth extension of the
//              flow. When the body moves by less than delta per two steps,
//              the fluid domain of the next steps lies inside the active
//              mesh of this one, and the BDF history is defined wherever it
//              is needed (Burman, Frei & Massing 2022, Numer. Math. 150:423)
//   inactive   deep inside a body: no equation; its velocity is set to the
//              body's rigid motion (for output and as an initial guess)
//
// All quantities are non-dimensional (core/scaling.h).
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/tensor.h>

#include <deal.II/grid/tria.h>

#include <vector>

namespace permeate
{
  /// A contact of a free body at the end of the DEM's step: the normal
  /// component of the body's velocity relative to its partner (another
  /// body, or a wall at rest) is prescribed, the DEM's value; the other
  /// components stay free (source/fluid/nitsche_surface.cc,
  /// finish_rigid_rows()).
  template <int dim>
  struct ContactConstraint
  {
    /// Unit normal from this body towards the partner.
    dealii::Tensor<1, dim> normal;
    /// Index of the partner into bodies(), or -1: a wall.
    int partner = -1;
    /// The prescribed (V_this - V_partner) . normal.
    double normal_velocity = 0;
  };

  /// One rigid body (a disk in 2D), non-dimensional.
  template <int dim>
  struct ImmersedBody
  {
    dealii::Point<dim> centre;
    double             radius = 0;
    /// Free: velocity and spin are unknowns of the flow solve, with the
    /// body's momentum balance as their equations. Otherwise they are
    /// prescribed (held bodies: zero).
    bool free = false;
    /// Prescribed motion, or the initial guess of a free body.
    dealii::Tensor<1, dim> velocity;
    double                 spin = 0;
    /// Free bodies: mass and moment of inertia (per unit depth in 2D,
    /// non-dimensional: M / (rho_f L^2), I / (rho_f L^4)), the velocity
    /// and spin at the two previous time levels (BDF history), and the
    /// force and torque of every other effect (DEM contact and DLVO
    /// averaged over the step, gravity with buoyancy).
    double                 mass = 0, inertia = 0;
    dealii::Tensor<1, dim> velocity_old, velocity_older;
    double                 spin_old = 0, spin_older = 0;
    dealii::Tensor<1, dim> external_force;
    double                 external_torque = 0;
    /// Free bodies in contact: the constrained normal velocities (each
    /// pair of free bodies once, at the body of lower index).
    std::vector<ContactConstraint<dim>> contacts;
  };

  /// A piece of a body's surface inside one cell: quadrature points on the
  /// unit cell with the real surface element (ds) as weights, and the unit
  /// normals pointing out of the fluid (into the body).
  template <int dim>
  struct SurfacePiece
  {
    unsigned int                        body;   ///< index into bodies()
    dealii::Point<dim>                  centre; ///< of this disk (or image)
    dealii::Quadrature<dim>             quadrature;
    std::vector<dealii::Tensor<1, dim>> normals;
  };

  /// What a cut cell holds: the fluid part (unit-cell points, weights of
  /// the unit cell: multiply by the Jacobian determinant as for any
  /// quadrature) and the surface pieces.
  template <int dim>
  struct CutCell
  {
    dealii::Quadrature<dim>        fluid;
    std::vector<SurfacePiece<dim>> surface;
  };

  enum class CellLocation : unsigned char
  {
    fluid,
    cut,
    extension,
    inactive
  };

  template <int dim>
  class ImmersedBoundary
  {
  public:
    using cell_iterator =
      typename dealii::Triangulation<dim>::active_cell_iterator;

    virtual ~ImmersedBoundary() = default;

    /// Location of a locally owned or ghost cell.
    virtual CellLocation
    location(const cell_iterator &cell) const = 0;

    /// The weight in [0, 1] of the ghost penalty on the faces of a cell
    /// (a face takes the larger of its two cells' weights): 1 for cut and
    /// extension cells, 0 elsewhere, unless the geometry adds a band of
    /// fluid cells outside the surfaces with weights falling to 0
    /// (`Particles/Coupling/Ghost penalty band').
    virtual double
    ghost_weight(const cell_iterator &cell) const
    {
      const CellLocation l = location(cell);
      return l == CellLocation::cut || l == CellLocation::extension ? 1. : 0.;
    }

    /// The cut-cell data of a cell whose location is `cut'.
    virtual const CutCell<dim> &
    cut_cell(const cell_iterator &cell) const = 0;

    /// The bodies; SurfacePiece::body indexes this list. With periodic
    /// sides a body near a side also has surface pieces on the far side
    /// (an image disk with its own centre), which count toward the body.
    virtual const std::vector<ImmersedBody<dim>> &
    bodies() const = 0;

    /// Every disk the mesh sees: (body index, centre), the bodies and
    /// their images across periodic sides.
    virtual std::vector<std::pair<unsigned int, dealii::Point<dim>>>
    disk_centres() const = 0;

    /// The fluid parts of the axis-parallel segment {x_d = c, a < x_e < b}
    /// (e the other coordinate; 2D), as intervals of x_e: for plane means
    /// over the fluid only.
    virtual std::vector<std::pair<double, double>>
    fluid_intervals(unsigned int d, double c, double a, double b) const = 0;

    /// Changes whenever the geometry (or the mesh under it) changes: the
    /// flow operator must then be rebuilt.
    virtual unsigned long
    generation() const = 0;
  };

  /// What the flow solve gives back for each body (non-dimensional): its
  /// velocity and spin (solved for free bodies, the prescribed ones
  /// otherwise), and the hydrodynamic force and torque, from the consistent
  /// Nitsche flux -sigma(u,p) n + gamma nu / h (u - u_body) on its surface.
  template <int dim>
  struct ImmersedBodyState
  {
    dealii::Tensor<1, dim> velocity;
    double                 spin = 0;
    dealii::Tensor<1, dim> force;
    double                 torque = 0;
  };
} // namespace permeate
