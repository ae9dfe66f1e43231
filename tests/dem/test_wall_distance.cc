// Exact particle-wall distance and normal for the membrane with a slit pore
// (paper geometry: 21 x 6 um, membrane 5.5-15.5 um, pore 2-4 um): at the
// faces, inside the pore, at the four pore corners, inside the solid, at the
// lateral walls, with periodic lateral boundaries, and in 3D.
#include <permeate/dem/wall_geometry.h>

#include "check.h"

#include <cmath>
#include <string>

using namespace permeate::dem;

namespace
{
  template <int dim>
  void
  expect(dem_test::Checker &check,
         const Walls<dim>  &walls,
         const std::string &what,
         const Vector<dim> &x,
         const std::string &body,
         const double       distance,
         const Vector<dim> &normal)
  {
    for (unsigned int b = 0; b < walls.n_bodies(); ++b)
      if (walls.body(b).name == body)
      {
        const WallDistance<dim> d = walls.distance(b, x);
        check.near(what + ": distance [um] to " + body,
                   d.distance * 1e6,
                   distance * 1e6,
                   1e-9);
        check.near(what + ": normal error",
                   (d.normal - normal).norm(),
                   0,
                   1e-12);
        return;
      }
    check.truth(what + ": body '" + body + "' exists", false);
  }
} // namespace

int
main()
{
  dem_test::Checker   check;
  const double        u = 1e-6, s = std::sqrt(0.5);
  MembraneGeometry<2> g;
  Walls<2>            walls(g);
  check.truth("4 bodies: 2 membrane blocks, 2 lateral walls",
              walls.n_bodies() == 4);
  const std::string lower = "membrane below the pore",
                    upper = "membrane above the pore";
  using V                 = Vector<2>;
  expect(
    check, walls, "inlet face", V(5.0 * u, 1.0 * u), lower, 0.5 * u, V(1, 0));
  expect(check,
         walls,
         "outlet face",
         V(16.2 * u, 5.0 * u),
         upper,
         0.7 * u,
         V(-1, 0));
  expect(check,
         walls,
         "pore, lower wall",
         V(10 * u, 2.3 * u),
         lower,
         0.3 * u,
         V(0, -1));
  expect(check,
         walls,
         "pore, upper wall",
         V(10 * u, 2.3 * u),
         upper,
         1.7 * u,
         V(0, 1));
  expect(check,
         walls,
         "inlet lower corner",
         V(5.0 * u, 2.5 * u),
         lower,
         std::sqrt(0.5) * u,
         V(s, -s));
  expect(check,
         walls,
         "inlet upper corner",
         V(5.2 * u, 3.6 * u),
         upper,
         0.5 * u,
         V(0.6, 0.8));
  expect(check,
         walls,
         "outlet lower corner",
         V(16.0 * u, 2.5 * u),
         lower,
         std::sqrt(0.5) * u,
         V(-s, -s));
  expect(check,
         walls,
         "outlet upper corner",
         V(15.8 * u, 3.6 * u),
         upper,
         0.5 * u,
         V(-0.6, 0.8));
  expect(check,
         walls,
         "inside the lower block",
         V(10 * u, 1.0 * u),
         lower,
         -1.0 * u,
         V(0, -1));
  expect(check,
         walls,
         "inside, near the inlet face",
         V(5.6 * u, 0.5 * u),
         lower,
         -0.1 * u,
         V(1, 0));
  expect(check,
         walls,
         "lateral wall y = 0",
         V(3 * u, 0.2 * u),
         "wall y = 0",
         0.2 * u,
         V(0, -1));
  expect(check,
         walls,
         "lateral wall y = L",
         V(3 * u, 5.9 * u),
         "wall y = L",
         0.1 * u,
         V(0, 1));
  check.near("min distance in the pore [um]",
             walls.min_distance(V(10 * u, 2.3 * u)) * 1e6,
             0.3,
             1e-9);

  // Periodic: one solid block across y = 0 / Ly, no lateral walls.
  MembraneGeometry<2> gp;
  gp.lateral = LateralBoundary::periodic;
  Walls<2> pw(gp);
  check.truth("periodic: 2 bodies", pw.n_bodies() == 2);
  expect(check,
         pw,
         "periodic, below the pore",
         V(5.0 * u, 0.1 * u),
         lower,
         0.5 * u,
         V(1, 0));
  expect(check,
         pw,
         "periodic, image across y = Ly",
         V(5.0 * u, 5.9 * u),
         upper,
         0.5 * u,
         V(1, 0));
  expect(check,
         pw,
         "periodic, inside the block near y = 0",
         V(10 * u, 0.1 * u),
         lower,
         -1.9 * u,
         V(0, -1));

  // Plain channel: lateral walls only.
  MembraneGeometry<2> gc;
  gc.has_membrane = false;
  check.truth("channel: 2 bodies", Walls<2>(gc).n_bodies() == 2);

  // 3D: the slit extruded along z, z walls.
  MembraneGeometry<3> g3;
  Walls<3>            w3(g3);
  check.truth("3D: 6 bodies", w3.n_bodies() == 6);
  using V3 = Vector<3>;
  expect(check,
         w3,
         "3D inlet lower corner edge",
         V3(5.0 * u, 2.5 * u, 3 * u),
         lower,
         std::sqrt(0.5) * u,
         V3(s, -s, 0));
  expect(check,
         w3,
         "3D wall z = 0",
         V3(3 * u, 3 * u, 0.25 * u),
         "wall z = 0",
         0.25 * u,
         V3(0, 0, -1));
  return check.result();
}
