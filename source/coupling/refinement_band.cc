// The moving refinement band; see include/permeate/coupling/refinement_band.h.
#include <permeate/coupling/refinement_band.h>
#include <permeate/geometry/cell_box.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>

namespace permeate
{
  using namespace dealii;

  template <int dim>
  ParticleRefinementBand<dim>::ParticleRefinementBand(
    const GeometryParameters &prm,
    const Domain<dim>        &domain,
    NavierStokesSolver<dim>  &flow)
      : prm(prm)
      , domain(domain)
      , flow(flow)
  {
    // Every rank needs the whole static mesh: cells change owners when the
    // mesh is repartitioned. Gather (lo, hi, level) of the owned cells.
    std::vector<double> local;
    for (const auto &cell :
         flow.get_space().triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const auto box = cell->bounding_box();
        for (unsigned int d = 0; d < dim; ++d)
          local.push_back(box.lower_bound(d));
        for (unsigned int d = 0; d < dim; ++d)
          local.push_back(box.upper_bound(d));
        local.push_back(cell->level());
      }
    const auto all = Utilities::MPI::all_gather(
      flow.get_space().dof_handler.get_communicator(), local);
    Point<dim> upper;
    for (unsigned int d = 0; d < dim; ++d)
    {
      lower[d] = std::numeric_limits<double>::max();
      upper[d] = -std::numeric_limits<double>::max();
    }
    for (const auto &v : all)
      for (std::size_t i = 0; i + 2 * dim < v.size(); i += 2 * dim + 1)
      {
        Point<dim> lo, hi;
        for (unsigned int d = 0; d < dim; ++d)
        {
          lo[d]    = v[i + d];
          hi[d]    = v[i + dim + d];
          lower[d] = std::min(lower[d], lo[d]);
          upper[d] = std::max(upper[d], hi[d]);
        }
        static_cells.push_back(
          {BoundingBox<dim>(std::make_pair(lo, hi)),
           static_cast<unsigned int>(std::lround(v[i + 2 * dim]))});
      }

    // Bins about as many as cells.
    double volume = 1;
    for (unsigned int d = 0; d < dim; ++d)
      volume *= upper[d] - lower[d];
    bin_size            = std::pow(volume / static_cells.size(), 1. / dim);
    std::size_t n_total = 1;
    for (unsigned int d = 0; d < dim; ++d)
    {
      n_bins[d] = std::max(1u,
                           static_cast<unsigned int>(
                             std::ceil((upper[d] - lower[d]) / bin_size)));
      n_total *= n_bins[d];
    }
    bins.resize(n_total);
    // (2D bins: Parameters::validate() refuses particles in 3D.)
    AssertThrow(dim == 2, ExcNotImplemented("the refinement band in 3D"));
    for (unsigned int c = 0; c < static_cells.size(); ++c)
    {
      const auto &b = static_cells[c].box;
      for (int i = bin_index(b.lower_bound(0), 0);
           i <= bin_index(b.upper_bound(0), 0);
           ++i)
        for (int j = bin_index(b.lower_bound(1), 1);
             j <= bin_index(b.upper_bound(1), 1);
             ++j)
          bins[i * n_bins[1] + j].push_back(c);
    }
  }

  template <int dim>
  int
  ParticleRefinementBand<dim>::bin_index(const double       x,
                                         const unsigned int d) const
  {
    return std::min<int>(
      n_bins[d] - 1,
      std::max(0, static_cast<int>(std::floor((x - lower[d]) / bin_size))));
  }

  template <int dim>
  unsigned int
  ParticleRefinementBand<dim>::static_level(const Point<dim> &x) const
  {
    const int    i = bin_index(x[0], 0), j = bin_index(x[1], 1);
    unsigned int level = 0;
    for (const unsigned int c : bins[i * n_bins[1] + j])
      if (static_cells[c].box.point_inside(x, 1e-12))
        level = std::max(level, static_cells[c].level);
    return level;
  }

  template <int dim>
  bool
  ParticleRefinementBand<dim>::update(const dem::ParticleSystem<dim> &particles,
                                      const bool                      force)
  {
    const Scaling &sc     = domain.scaling();
    const double   margin = prm.particle_refinement_margin / sc.length;

    // Is an adaptation due?
    std::map<dem::ParticleId, Point<dim>> now;
    for (const auto &p : particles.particles())
    {
      Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = p.position(d) / sc.length;
      now[p.id] = x;
    }
    bool due = force || now.size() != last_positions.size();
    for (const auto &[id, x] : now)
    {
      if (due)
        break;
      const auto old = last_positions.find(id);
      due            = old == last_positions.end()
            || x.distance(old->second) > prm.particle_band_update * margin;
    }
    if (!due)
      return false;
    last_positions = now;

    std::vector<std::pair<Point<dim>, double>> disks;
    for (const auto &p : particles.particles())
    {
      const double r = p.radius / sc.length + margin;
      disks.emplace_back(now[p.id], r);
      // Periodic sides: the band continues across them.
      if (prm.lateral_boundary == LateralBoundary::periodic)
        for (const double shift : {-domain.height, domain.height})
        {
          Point<dim> image = now[p.id];
          image[1] += shift;
          disks.emplace_back(image, r);
        }
    }
    const unsigned int n_p = prm.particle_refinements;

    // One level per pass: a new particle needs n_p passes, a moving one
    // usually one.
    bool changed = false;
    for (unsigned int pass = 0; pass < 2 * n_p + 2; ++pass)
    {
      const bool pass_changed = flow.remesh(
        [&](parallel::distributed::Triangulation<dim> &tria)
        {
          for (const auto &cell : tria.active_cell_iterators())
            if (cell->is_locally_owned())
            {
              const auto box  = cell->bounding_box();
              bool       near = false;
              for (const auto &[c, r] : disks)
                if (distance_to_box(c, box) < r)
                {
                  near = true;
                  break;
                }
              const unsigned int target
                = static_level(cell->center()) + (near ? n_p : 0);
              const unsigned int level = cell->level();
              if (level < target)
                cell->set_refine_flag();
              else if (level > target)
                cell->set_coarsen_flag();
            }
        });
      if (!pass_changed)
        break;
      changed = true;
    }
    if (changed)
      ++adaptations;
    return changed;
  }

  template <int dim>
  void
  ParticleRefinementBand<dim>::save_state(BinaryOut &out) const
  {
    out.put<std::uint64_t>(last_positions.size());
    for (const auto &[id, x] : last_positions)
    {
      out.put(id);
      for (unsigned int d = 0; d < dim; ++d)
        out.put(x[d]);
    }
    out.put(adaptations);
  }

  template <int dim>
  void
  ParticleRefinementBand<dim>::load_state(BinaryIn &in)
  {
    last_positions.clear();
    const auto n = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < n; ++k)
    {
      const auto id = in.get<dem::ParticleId>();
      Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        in.get(x[d]);
      last_positions[id] = x;
    }
    in.get(adaptations);
  }

  template class ParticleRefinementBand<2>;
  template class ParticleRefinementBand<3>;
} // namespace permeate
