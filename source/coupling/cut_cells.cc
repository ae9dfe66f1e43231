// The particles' cut-cell geometry; see include/permeate/coupling/cut_cells.h.
#include <permeate/coupling/cut_cells.h>
#include <permeate/geometry/cell_box.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/hp/q_collection.h>

#include <deal.II/non_matching/quadrature_generator.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace permeate
{
  namespace
  {
    /// The shortest side of a cell's bounding box.
    template <int dim>
    double
    smallest_side(const dealii::BoundingBox<dim> &box)
    {
      double h = std::numeric_limits<double>::infinity();
      for (unsigned int d = 0; d < dim; ++d)
        h = std::min(h, box.upper_bound(d) - box.lower_bound(d));
      return h;
    }
  } // namespace

  using namespace dealii;

  namespace
  {
    /// The disk |x - c| - r as a level set on the unit cell of an
    /// axis-aligned box, x = lo + xi (hi - lo): value, gradient and Hessian
    /// with respect to xi, as NonMatching::QuadratureGenerator needs them.
    template <int dim>
    class UnitCellDisk : public Function<dim>
    {
    public:
      UnitCellDisk(const BoundingBox<dim> &box,
                   const Point<dim>       &c,
                   const double            r)
          : lo(box.get_boundary_points().first)
          , c(c)
          , r(r)
      {
        for (unsigned int d = 0; d < dim; ++d)
          h[d] = box.upper_bound(d) - box.lower_bound(d);
      }
      double
      value(const Point<dim> &xi, const unsigned int = 0) const override
      {
        return x_minus_c(xi).norm() - r;
      }
      Tensor<1, dim>
      gradient(const Point<dim> &xi, const unsigned int = 0) const override
      {
        const auto [y, n] = offset_and_distance(xi);
        Tensor<1, dim> g;
        for (unsigned int d = 0; d < dim; ++d)
          g[d] = y[d] / n * h[d];
        return g;
      }
      SymmetricTensor<2, dim>
      hessian(const Point<dim> &xi, const unsigned int = 0) const override
      {
        const auto [y, n] = offset_and_distance(xi);
        SymmetricTensor<2, dim> H;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            H[i][j] = h[i] * h[j]
                      * ((i == j ? 1. / n : 0.) - y[i] * y[j] / (n * n * n));
        return H;
      }

    private:
      Tensor<1, dim>
      x_minus_c(const Point<dim> &xi) const
      {
        Tensor<1, dim> y;
        for (unsigned int d = 0; d < dim; ++d)
          y[d] = lo[d] + xi[d] * h[d] - c[d];
        return y;
      }
      /// x - c and |x - c|, the latter kept away from 0 for the derivatives.
      std::pair<Tensor<1, dim>, double>
      offset_and_distance(const Point<dim> &xi) const
      {
        const Tensor<1, dim> y = x_minus_c(xi);
        return {y, std::max(y.norm(), 1e-300)};
      }
      Point<dim>     lo;
      Point<dim>     c;
      double         r;
      Tensor<1, dim> h;
    };

    /// Nearest and farthest distance from @p c to the points of @p box.
    template <int dim>
    std::pair<double, double>
    near_and_far(const BoundingBox<dim> &box, const Point<dim> &c)
    {
      double near = 0, far = 0;
      for (unsigned int i = 0; i < dim; ++i)
      {
        const double a = box.lower_bound(i) - c[i];
        const double b = c[i] - box.upper_bound(i);
        const double e = std::max({a, 0., b});
        near += e * e;
        const double f = std::max(std::abs(a), std::abs(b));
        far += f * f;
      }
      return {std::sqrt(near), std::sqrt(far)};
    }

    template <int dim>
    Point<dim>
    to_real(const BoundingBox<dim> &box, const Point<dim> &xi)
    {
      Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = box.lower_bound(d)
               + xi[d] * (box.upper_bound(d) - box.lower_bound(d));
      return x;
    }

    template <int dim>
    bool
    same_disk(const Disk<dim> &a, const Disk<dim> &b)
    {
      return a.body == b.body && a.centre == b.centre && a.radius == b.radius
             && a.extension == b.extension;
    }

    /// Whether the bodies are free alike and the held or prescribed ones
    /// move alike (the cut cells' data then need no update).
    template <int dim>
    bool
    same_rigid_motions(const std::vector<ImmersedBody<dim>> &a,
                       const std::vector<ImmersedBody<dim>> &b)
    {
      if (a.size() != b.size())
        return false;
      for (unsigned int i = 0; i < a.size(); ++i)
        if (a[i].free != b[i].free
            || (!a[i].free
                && (a[i].velocity != b[i].velocity || a[i].spin != b[i].spin)))
          return false;
      return true;
    }

    /// Where a cell with bounding box @p box lies against @p disks (inside
    /// one wins over the extension band of another, which wins over a
    /// cut); the disks whose surface cuts it in @p cutting.
    template <int dim>
    CellLocation
    classify_cell(const BoundingBox<dim>       &box,
                  const std::vector<Disk<dim>> &disks,
                  std::vector<unsigned int>    &cutting)
    {
      bool inactive = false, extension = false;
      cutting.clear();
      for (unsigned int k = 0; k < disks.size(); ++k)
      {
        const auto [near, far] = near_and_far(box, disks[k].centre);
        const double r         = disks[k].radius;
        if (near >= r)
          continue;
        if (far <= r - disks[k].extension)
          inactive = true;
        else if (far <= r)
          extension = true;
        else
          cutting.push_back(k);
      }
      if (inactive)
        return CellLocation::inactive;
      if (extension)
        return CellLocation::extension;
      return cutting.empty() ? CellLocation::fluid : CellLocation::cut;
    }

    /// The unit cell [0, 1]^dim.
    template <int dim>
    BoundingBox<dim>
    unit_box()
    {
      Point<dim> one;
      for (unsigned int d = 0; d < dim; ++d)
        one[d] = 1;
      return BoundingBox<dim>(std::make_pair(Point<dim>(), one));
    }

    /// The ghost-penalty weights of the fluid cells in a band of @p band
    /// cell sizes outside the disks' surfaces (CutCellGeometry::
    /// set_ghost_band): max over the disks of 1 - s / (band h), s the
    /// distance of the cell's nearest point outside the surface, h its
    /// smallest side; 0 for cells that are not fluid. Empty for no band.
    ///
    /// Why: the faces that carry the ghost penalty are otherwise those of
    /// cut and extension cells only, so the set switches when a surface
    /// reaches a mesh vertex. The discrete solution then jumps with the
    /// particle position: a disk on the centre line of a symmetric channel
    /// moved by 1e-15 d felt a lateral force of 9e-4 of its drag, and one
    /// to 2% after a time step (doc/coupling.md). With the band the weight
    /// of every face is continuous in the position.
    template <int dim>
    std::vector<float>
    fluid_band_weights(const Triangulation<dim>     &tria,
                       const std::vector<Disk<dim>> &disks,
                       const double                  band)
    {
      if (!(band > 0) || disks.empty())
        return {};
      std::vector<float> w(tria.n_active_cells(), 0.f);
      for (const auto &cell : tria.active_cell_iterators())
      {
        if (cell->is_artificial())
          continue;
        const BoundingBox<dim> box = cell->bounding_box();
        const double           h   = smallest_side(box);
        double                 wc  = 0;
        for (const auto &disk : disks)
        {
          const double s = near_and_far(box, disk.centre).first - disk.radius;
          if (s < 0)
          {
            wc = 0; // not a fluid cell: its location decides
            break;
          }
          wc = std::max(wc, 1 - s / (band * h));
        }
        w[cell->active_cell_index()] = static_cast<float>(wc);
      }
      return w;
    }

    /// The piece of @p disk's surface in the cell of bounding box @p box
    /// from the generator's unit-cell rule, without the points @p skip
    /// rejects (inside another disk). Real ds = w det(J) |J^-T n_xi| for the
    /// diagonal map J; the normals point out of the fluid (toward the
    /// centre). No normals: no piece.
    template <int dim, typename Skip>
    SurfacePiece<dim>
    surface_piece(const NonMatching::ImmersedSurfaceQuadrature<dim> &surface,
                  const BoundingBox<dim>                            &box,
                  const Disk<dim>                                   &disk,
                  const double unit_measure,
                  const Skip  &skip)
    {
      SurfacePiece<dim>       piece;
      std::vector<Point<dim>> points;
      std::vector<double>     weights;
      piece.body   = disk.body;
      piece.centre = disk.centre;
      for (unsigned int q = 0; q < surface.size(); ++q)
      {
        const Point<dim> x = to_real(box, surface.point(q));
        if (skip(x))
          continue;
        Tensor<1, dim> n_real;
        for (unsigned int d = 0; d < dim; ++d)
          n_real[d] = surface.normal_vector(q)[d]
                      / (box.upper_bound(d) - box.lower_bound(d));
        points.push_back(surface.point(q));
        weights.push_back(surface.weight(q) * unit_measure * n_real.norm());
        piece.normals.push_back((disk.centre - x) / x.distance(disk.centre));
      }
      if (!points.empty())
        piece.quadrature = Quadrature<dim>(points, weights);
      return piece;
    }
  } // namespace

  template <int dim>
  CutCellGeometry<dim>::CutCellGeometry(const unsigned int n_points)
      : n_points(n_points)
  {
  }

  template <int dim>
  void
  CutCellGeometry<dim>::update(const Triangulation<dim>             &tria,
                               const std::vector<ImmersedBody<dim>> &bodies,
                               const std::vector<Disk<dim>>         &disks,
                               const bool mesh_changed)
  {
    const bool same_motion = same_rigid_motions(bodies, body_list);
    const bool unchanged   = !mesh_changed && generation_counter > 0
                           && same_motion && disks.size() == disk_list.size()
                           && std::equal(disks.begin(),
                                         disks.end(),
                                         disk_list.begin(),
                                         same_disk<dim>)
                           && locations.size() == tria.n_active_cells();
    body_list = bodies;
    if (unchanged)
      return;
    disk_list = disks;
    ++generation_counter;
    locations.assign(tria.n_active_cells(), CellLocation::fluid);
    cut_index.assign(tria.n_active_cells(), -1);
    cuts.clear();
    smallest_cut = std::numeric_limits<double>::infinity();
    band_weights = fluid_band_weights(tria, disks, ghost_band);
    if (disks.empty())
      return;

    const hp::QCollection<1>              q1d(QGauss<1>{n_points});
    NonMatching::QuadratureGenerator<dim> generator(q1d);
    const BoundingBox<dim>                unit = unit_box<dim>();

    const auto inside_other = [&](const Point<dim> &x, const unsigned int k)
    {
      for (unsigned int m = 0; m < disks.size(); ++m)
        if (m != k && x.distance(disks[m].centre) < disks[m].radius)
          return true;
      return false;
    };

    std::vector<unsigned int> cutting;
    for (const auto &cell : tria.active_cell_iterators())
    {
      if (cell->is_artificial())
        continue;
      const BoundingBox<dim> box   = cell->bounding_box();
      const unsigned int     index = cell->active_cell_index();
      const CellLocation     where = classify_cell(box, disks, cutting);
      if (where == CellLocation::inactive || where == CellLocation::extension)
      {
        locations[index] = where;
        continue;
      }
      if (where == CellLocation::fluid)
        continue;

      smallest_cut = std::min(smallest_cut, smallest_side(box));
      CutCell<dim>            cut;
      std::vector<Point<dim>> fluid_points;
      std::vector<double>     fluid_weights;
      double                  unit_measure = 1;
      for (unsigned int d = 0; d < dim; ++d)
        unit_measure *= box.upper_bound(d) - box.lower_bound(d);
      for (const unsigned int k : cutting)
      {
        const auto &disk = disks[k];
        generator.generate(UnitCellDisk<dim>(box, disk.centre, disk.radius),
                           unit);
        const auto &outside = generator.get_outside_quadrature();
        for (unsigned int q = 0; q < outside.size(); ++q)
          if (cutting.size() == 1
              || !inside_other(to_real(box, outside.point(q)), k))
          {
            fluid_points.push_back(outside.point(q));
            fluid_weights.push_back(outside.weight(q));
          }
        SurfacePiece<dim> piece
          = surface_piece(generator.get_surface_quadrature(),
                          box,
                          disk,
                          unit_measure,
                          [&](const Point<dim> &x)
                          { return cutting.size() > 1 && inside_other(x, k); });
        if (!piece.normals.empty())
          cut.surface.push_back(std::move(piece));
      }
      // With several disks the fluid part is cell minus the union: the
      // outside rule of one disk restricted to points outside the others.
      // Only one disk's rule is kept (the first); the others would count
      // the same region again.
      if (cutting.size() > 1)
      {
        generator.generate(UnitCellDisk<dim>(box,
                                             disks[cutting[0]].centre,
                                             disks[cutting[0]].radius),
                           unit);
        const auto &outside = generator.get_outside_quadrature();
        fluid_points.clear();
        fluid_weights.clear();
        for (unsigned int q = 0; q < outside.size(); ++q)
          if (!inside_other(to_real(box, outside.point(q)), cutting[0]))
          {
            fluid_points.push_back(outside.point(q));
            fluid_weights.push_back(outside.weight(q));
          }
      }
      if (fluid_points.empty())
      {
        // Gamma only grazes the cell: no fluid to speak of.
        locations[index] = CellLocation::extension;
        continue;
      }
      cut.fluid        = Quadrature<dim>(fluid_points, fluid_weights);
      locations[index] = CellLocation::cut;
      cut_index[index] = static_cast<int>(cuts.size());
      cuts.push_back(std::move(cut));
    }
  }

  template <int dim>
  CellLocation
  CutCellGeometry<dim>::location(const cell_iterator &cell) const
  {
    return cell->active_cell_index() < locations.size()
             ? locations[cell->active_cell_index()]
             : CellLocation::fluid;
  }

  template <int dim>
  double
  CutCellGeometry<dim>::ghost_weight(const cell_iterator &cell) const
  {
    // Cut and extension cells: the interface's weight 1; fluid cells: the
    // band's.
    const unsigned int i = cell->active_cell_index();
    if (location(cell) == CellLocation::fluid)
      return i < band_weights.size() ? band_weights[i] : 0.;
    return ImmersedBoundary<dim>::ghost_weight(cell);
  }

  template <int dim>
  const CutCell<dim> &
  CutCellGeometry<dim>::cut_cell(const cell_iterator &cell) const
  {
    const int k = cut_index[cell->active_cell_index()];
    Assert(k >= 0, ExcMessage("not a cut cell"));
    return cuts[k];
  }

  template <int dim>
  std::vector<float>
  CutCellGeometry<dim>::covered_fraction(const Triangulation<dim> &tria) const
  {
    std::vector<float> f(tria.n_active_cells(), 0.f);
    for (unsigned int i = 0; i < f.size() && i < locations.size(); ++i)
      switch (locations[i])
      {
        case CellLocation::fluid:
          break;
        case CellLocation::cut:
        {
          double fluid = 0;
          for (const double w : cuts[cut_index[i]].fluid.get_weights())
            fluid += w;
          f[i] = static_cast<float>(1 - fluid);
          break;
        }
        default:
          f[i] = 1.f;
      }
    return f;
  }

  template <int dim>
  std::vector<std::pair<double, double>>
  CutCellGeometry<dim>::fluid_intervals(const unsigned int d,
                                        const double       c,
                                        const double       a,
                                        const double       b) const
  {
    // (Immersed disks only: Parameters::validate() refuses particles in
    // 3D, so no 3D scene reaches the cut cells.)
    AssertThrow(dim == 2,
                ExcNotImplemented("the fluid section of a plane (3D)"));
    std::vector<std::pair<double, double>> pieces = {{a, b}};
    const unsigned int                     e      = dim == 2 ? 1 - d : 0;
    for (const auto &disk : disk_list)
    {
      const double s2 = disk.radius * disk.radius
                        - (c - disk.centre[d]) * (c - disk.centre[d]);
      if (s2 <= 0)
        continue;
      const double lo = disk.centre[e] - std::sqrt(s2);
      const double hi = disk.centre[e] + std::sqrt(s2);
      std::vector<std::pair<double, double>> next;
      for (const auto &[p, q] : pieces)
      {
        if (lo > p)
          next.emplace_back(p, std::min(q, lo));
        if (hi < q)
          next.emplace_back(std::max(p, hi), q);
      }
      pieces.clear();
      for (const auto &pq : next)
        if (pq.second > pq.first)
          pieces.push_back(pq);
    }
    return pieces;
  }

  template class CutCellGeometry<2>;
  template class CutCellGeometry<3>;
} // namespace permeate
