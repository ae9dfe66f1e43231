// The gmsh mesh of the body-fitted particle; see
// include/permeate/geometry/particle_mesh.h.
#include <permeate/geometry/particle_mesh.h>

#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    /// The size field (gmsh's MathEval, non-dimensional) of a mesh with
    /// far-field size @p h_far and particle surface size @p h_p.
    /// The pore of a body-fitted scene: one at most (a membrane of several
    /// pores is refused for the gmsh mesh by the scene's checks), {0, 0}
    /// in the channel.
    template <int dim>
    PoreSpan
    only_pore(const Domain<dim> &domain)
    {
      AssertThrow(domain.pores.size() <= 1,
                  dealii::ExcMessage("the body-fitted particle mesh has one "
                                     "pore at most"));
      return domain.pores.empty() ? PoreSpan{0, 0} : domain.pores.front();
    }

    template <int dim>
    std::string
    size_field(const Domain<dim> &domain, const double h_far, const double h_p)
    {
      const ParticleMeshSizes &bf       = domain.mesh_particles().mesh_sizes;
      const double             L        = domain.scaling().length;
      const bool               membrane = domain.parameters().has_membrane();
      const double             r        = domain.particle_diameter / 2;
      const double             H = domain.height, Lx = domain.length;
      const PoreSpan           pore = only_pore(domain);
      const double             x0 = domain.x0, x1 = domain.x1, y0 = pore.lower,
                   y1 = pore.upper;
      const double X = domain.particle_centre[0], Y = domain.particle_centre[1];

      // Size field (gmsh's MathEval): the minimum of the far-field size and,
      // with a particle, the particle, gap and pore-plane terms; the pore
      // box is a second field.
      const auto number = [](const double x)
      {
        std::ostringstream s;
        s << std::setprecision(17) << x;
        return s.str();
      };
      std::vector<std::string> terms = {number(2 * h_far)};
      if (domain.has_particle())
      {
        const std::string dp = "max(0, sqrt((x-" + number(X) + ")^2+(y-"
                               + number(Y) + ")^2)-" + number(r) + ")";
        std::string wall
          = "min(min(y, " + number(H) + "-y), min(x, " + number(Lx) + "-x))";
        if (membrane)
          for (const auto &[dy, y] :
               {std::pair{"y-", y0}, std::pair{"-y+", y1}})
            wall = "min(" + wall + ", sqrt(max(0, max(" + number(x0) + "-x, x-"
                   + number(x1) + "))^2 + max(0, " + dy + number(y) + ")^2))";
        terms.push_back(number(2 * h_p) + " + " + number(bf.size_growth) + "*"
                        + dp);
        // The gap term, bounded below by a quarter of the minimum gap so
        // that no point of the field asks for a vanishing size.
        terms.push_back("max(" + number(2 * bf.minimum_gap / L / 4) + ", 0.5*("
                        + dp + " + " + wall + "))");
        // A meshed pore plane close to a particle that does not cut it
        // leaves a thin fluid sliver between them: the same grading, down
        // to an eighth of the particle's cells. (A plane that cuts the
        // surface within half a cell of tangency is not meshed at all,
        // plane_is_meshed(); one that cuts it further in meets it at 20
        // degrees or more for N = 16.)
        if (membrane)
          for (const double x : {x0, x1})
            if (plane_is_meshed(domain, x) && std::abs(X - x) >= r)
              terms.push_back("max(" + number(2 * h_p / 8) + ", 0.5*(" + dp
                              + " + sqrt((x-" + number(x) + ")^2 + max(0, max("
                              + number(y0) + "-y, y-" + number(y1) + "))^2)))");
      }
      std::string field = terms[0];
      for (std::size_t i = 1; i < terms.size(); ++i)
        field = "min(" + field + ", " + terms[i] + ")";
      return field;
    }

    /// The .geo text (non-dimensional coordinates). gmsh sizes are twice
    /// the final ones: the subdivision into quadrilaterals halves them.
    template <int dim>
    std::string
    geo_text(const Domain<dim> &domain)
    {
      const ParticleMeshSizes &bf       = domain.mesh_particles().mesh_sizes;
      const double             L        = domain.scaling().length;
      const bool               membrane = domain.parameters().has_membrane();
      const double D = membrane ? only_pore(domain).width() : domain.height;
      const double h_pore
        = bf.pore_cell_size > 0 ? bf.pore_cell_size / L : D / 8;
      const double   h_far = bf.far_cell_size > 0
                               ? bf.far_cell_size / L
                               : (membrane ? D / 2 : domain.height / 8);
      const double   d     = domain.particle_diameter;
      const double   r     = d / 2;
      const double   h_p   = d / bf.surface_cells;
      const double   H = domain.height, Lx = domain.length;
      const PoreSpan pore = only_pore(domain);
      const double   x0 = domain.x0, x1 = domain.x1, y0 = pore.lower,
                   y1 = pore.upper;
      const double X = domain.particle_centre[0], Y = domain.particle_centre[1];

      std::ostringstream g;
      g << std::setprecision(17);
      g << "// permeate body-fitted particle mesh (non-dimensional, reference "
           "length "
        << L << " m); written by the program, meshed by gmsh\n"
        << "SetFactory(\"OpenCASCADE\");\n"
        << "General.NumThreads = 1;\n"
        << "Rectangle(1) = {0, 0, 0, " << Lx << ", " << H << "};\n";
      std::string tools;
      if (membrane)
      {
        g << "Rectangle(2) = {" << x0 << ", 0, 0, " << x1 - x0 << ", " << y0
          << "};\n"
          << "Rectangle(3) = {" << x0 << ", " << y1 << ", 0, " << x1 - x0
          << ", " << H - y1 << "};\n";
        tools = "2, 3";
      }
      if (domain.has_particle())
      {
        g << "Disk(4) = {" << X << ", " << Y << ", 0, " << r << "};\n";
        tools += tools.empty() ? "4" : ", 4";
      }
      if (!tools.empty())
        g << "f() = BooleanDifference{ Surface{1}; Delete; }{ Surface{" << tools
          << "}; Delete; };\n";
      else
        g << "f() = {1};\n";
      if (membrane)
      {
        // The pore inlet and outlet planes, so that mesh faces lie on them
        // (the plane means of tmp_plane); the parts inside the hole are
        // left as free curves and not written.
        std::string curves;
        for (const auto &[id, x] : {std::pair{101, x0}, {102, x1}})
          if (plane_is_meshed(domain, x))
          {
            g << "Point(" << id << "1) = {" << x << ", " << y0 << ", 0};\n"
              << "Point(" << id << "2) = {" << x << ", " << y1 << ", 0};\n"
              << "Line(" << id << ") = {" << id << "1, " << id << "2};\n";
            curves += (curves.empty() ? "" : ", ") + std::to_string(id);
          }
        if (!curves.empty())
          g << "v() = BooleanFragments{ Surface{f()}; Delete; }{ Curve{"
            << curves << "}; Delete; };\n";
      }

      const std::string field = size_field(domain, h_far, h_p);
      g << "Field[1] = MathEval;\nField[1].F = \"" << field << "\";\n";
      if (membrane)
        g << "Field[2] = Box;\nField[2].VIn = " << 2 * h_pore
          << ";\nField[2].VOut = " << 2 * h_far
          << ";\nField[2].XMin = " << x0 - D << ";\nField[2].XMax = " << x1 + D
          << ";\nField[2].YMin = " << y0 - D / 2
          << ";\nField[2].YMax = " << y1 + D / 2
          << ";\nField[2].Thickness = " << D << ";\n"
          << "Field[3] = Min;\nField[3].FieldsList = {1, 2};\n"
          << "Background Field = 3;\n";
      else
        g << "Background Field = 1;\n";
      g << "Mesh.MeshSizeExtendFromBoundary = 0;\n"
        << "Mesh.MeshSizeFromPoints = 0;\n"
        << "Mesh.MeshSizeFromCurvature = 0;\n"
        << "Mesh.MeshSizeMax = " << 2 * h_far
        << ";\n"
        // Frontal-Delaunay (gmsh 4.8's frontal-Delaunay for quads, 8,
        // crashes with a size field), blossom recombination, then every
        // element split into quadrilaterals: an all-quad mesh.
        << "Mesh.Algorithm = 6;\n"
        << "Mesh.RecombinationAlgorithm = 1;\n"
        << "Mesh.RecombineAll = 1;\n"
        << "Mesh.SubdivisionAlgorithm = 1;\n"
        << "Mesh.ElementOrder = 1;\n"
        << "Physical Surface(1) = {Surface{:}};\n";
      return g.str();
    }
  } // namespace

  template <int dim>
  bool
  plane_is_meshed(const Domain<dim> &domain, const double x_plane)
  {
    if (!domain.has_particle())
      return true;
    const double r = domain.particle_diameter / 2;
    const double h = domain.particle_diameter
                     / domain.mesh_particles().mesh_sizes.surface_cells;
    return std::abs(std::abs(domain.particle_centre[0] - x_plane) - r) >= h / 2;
  }

  template <int dim>
  void
  create_particle_mesh(const Domain<dim>                              &domain,
                       parallel::distributed::Triangulation<dim, dim> &tria)
  {
    const MPI_Comm    comm = tria.get_communicator();
    const std::string base
      = domain.mesh_particles().mesh_directory + "/particle_mesh";
    int status = 0;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
    {
      std::ofstream(base + ".geo") << geo_text(domain);
      if (std::system("command -v gmsh > /dev/null 2>&1") != 0)
        status = 1;
      else
        status = std::system(("gmsh -2 '" + base + ".geo' -format msh22 -o '"
                              + base + ".msh' -v 2 > '" + base + ".log' 2>&1")
                               .c_str())
                     == 0
                   ? 0
                   : 2;
    }
    MPI_Bcast(&status, 1, MPI_INT, 0, comm);
    if (status == 1)
      throw std::runtime_error(
        "the body-fitted particle mesh needs the `gmsh' program, which is "
        "not on the PATH (Debian: apt-get install gmsh)");
    if (status == 2)
      throw std::runtime_error("gmsh failed to mesh " + base
                               + ".geo; its messages are in " + base + ".log");

    Triangulation<dim> serial;
    {
      GridIn<dim> in;
      in.attach_triangulation(serial);
      std::ifstream file(base + ".msh");
      in.read_msh(file);
    }
    if (!serial.all_reference_cells_are_hyper_cube())
      throw std::runtime_error("gmsh left non-quadrilateral cells in " + base
                               + ".msh");

    // Boundary ids from the geometry, as in Domain::create_coarse_mesh; a
    // face is on the particle when both its vertices are on the circle.
    const double     tol       = 1e-9 * std::max(domain.length, domain.height);
    const double     r         = domain.particle_diameter / 2;
    const Point<dim> X         = domain.particle_centre;
    const auto       on_circle = [&](const Point<dim> &p)
    { return std::abs(p.distance(X) - r) < 1e-9 * r; };
    for (const auto &cell : serial.active_cell_iterators())
    {
      cell->set_material_id(0);
      for (const unsigned int f : cell->face_indices())
      {
        const auto face = cell->face(f);
        if (!face->at_boundary())
          continue;
        const Point<dim> c = face->center();
        if (domain.has_particle() && on_circle(face->vertex(0))
            && on_circle(face->vertex(1)))
        {
          face->set_boundary_id(BoundaryIds::particle);
          face->set_manifold_id(ParticleManifoldIds::surface);
          cell->set_manifold_id(ParticleManifoldIds::cells);
        }
        else if (std::abs(c[0]) < tol)
          face->set_boundary_id(BoundaryIds::inlet);
        else if (std::abs(c[0] - domain.length) < tol)
          face->set_boundary_id(BoundaryIds::outlet);
        else if (std::abs(c[1]) < tol)
          face->set_boundary_id(BoundaryIds::lateral_bottom);
        else if (std::abs(c[1] - domain.height) < tol)
          face->set_boundary_id(BoundaryIds::lateral_top);
        else
          face->set_boundary_id(BoundaryIds::membrane);
      }
    }

    tria.copy_triangulation(serial);
    if (domain.has_particle())
    {
      tria.set_manifold(ParticleManifoldIds::surface, PolarManifold<dim>(X));
      TransfiniteInterpolationManifold<dim> tfi;
      tfi.initialize(tria);
      tria.set_manifold(ParticleManifoldIds::cells, tfi);
    }
  }

  // The functions defined here, for each dimension the flow solver is built
  // for.
#define PERMEATE_INSTANTIATE(dim)                                  \
  template bool plane_is_meshed<dim>(const Domain<dim> &, double); \
  template void create_particle_mesh<dim>(                         \
    const Domain<dim> &, parallel::distributed::Triangulation<dim, dim> &);

  PERMEATE_INSTANTIATE(2)
#undef PERMEATE_INSTANTIATE
} // namespace permeate
