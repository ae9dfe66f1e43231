// The built-in inflow profiles of `Inflow/Profile' (fluid/inflow_profile.h).
// u_x(y) at the inlet x = 0 of height H for the velocity U of `Inflow/Mean
// velocity'; the other velocity components are zero. In 3D, u_x(y, z)
// (InflowProfilePlugin::velocity_3d), for the profiles that have a 3D form.
#include <permeate/fluid/inflow_profile.h>

#include <algorithm>

namespace permeate
{
  namespace
  {
    /// The paper's constant-flux condition (Ishigami et al. 2013, §2 with
    /// Fig. 2: "the inlet velocity on the feed side was uniform and
    /// constant"): u_x = U across the inlet.
    InflowProfilePlugin
    uniform()
    {
      InflowProfilePlugin p;
      p.name        = "uniform";
      p.description = "u = U across the inlet (constant flux, the paper's "
                      "condition)";
      p.velocity    = [](const double U, double, double) { return U; };
      p.velocity_3d = [](const double U, double, double, const InletSection &)
      { return U; };
      return p;
    }

    /// Plane Poiseuille flow of mean U: u_x = 6 U y (H - y) / H^2 (peak
    /// 1.5 U; DFG 2D-1: U = 0.2 m/s for U_max = 0.3 m/s).
    InflowProfilePlugin
    parabolic()
    {
      InflowProfilePlugin p;
      p.name        = "parabolic";
      p.description = "u = 6 U y (H - y) / H^2, plane Poiseuille flow of "
                      "mean U (peak 1.5 U)";
      p.velocity    = [](const double U, const double y, const double H)
      { return U * 6 * y * (H - y) / (H * H); };
      // 3D: in a tube of radius R = H/2, Hagen-Poiseuille flow u_x = 2 U
      // (1 - r^2 / R^2) (White 2006, Viscous Fluid Flow, ch. 3); in a
      // rectangular channel with slip or periodic sides z = 0, W, the plane
      // profile above; with walls there, the product 36 U y (H - y) z (W -
      // z) / (H W)^2 of mean U (an inlet condition; the developed flow of a
      // rectangular duct is a series, White 2006, ch. 3).
      p.velocity_3d = [](const double        U,
                         const double        y,
                         const double        z,
                         const InletSection &s)
      {
        const double H = s.height, W = s.depth;
        if (s.round)
        {
          const double R = H / 2, dy = y - R, dz = z - R;
          return std::max(0., 2 * U * (1 - (dy * dy + dz * dz) / (R * R)));
        }
        const double u_y = 6 * y * (H - y) / (H * H);
        return s.walls_in_z ? U * u_y * 6 * z * (W - z) / (W * W) : U * u_y;
      };
      return p;
    }

    /// Simple shear (plane Couette) flow u_x = U (2 y / H - 1), the lateral
    /// walls moving at -U (y = 0) and +U (y = H). The lower half enters
    /// through the outlet, so the backflow stabilisation is off by default.
    InflowProfilePlugin
    shear()
    {
      InflowProfilePlugin p;
      p.name        = "shear";
      p.description = "u = U (2y/H - 1), simple shear (plane Couette) flow "
                      "with the lateral walls moving at -U (y = 0) and +U "
                      "(y = H) (channel scene, no-slip sides)";
      p.velocity    = [](const double U, const double y, const double H)
      { return U * (2 * y / H - 1); };
      p.moves_lateral_walls        = true;
      p.outlet_backflow_by_default = false;
      return p;
    }

    /// Plug flow u_x = U at the inlet and on the lateral walls, which move
    /// at U: the frame of a body moving at -U between walls at rest, for its
    /// terminal velocity (coupling.sedimentation's body-fitted reference).
    InflowProfilePlugin
    plug()
    {
      InflowProfilePlugin p;
      p.name        = "plug";
      p.description = "u = U at the inlet and on the lateral walls, which "
                      "move at U (channel scene, no-slip sides): the frame "
                      "of a body moving at -U between walls at rest, for "
                      "its terminal velocity";
      p.velocity    = [](const double U, double, double) { return U; };
      p.moves_lateral_walls = true;
      return p;
    }
  } // namespace
} // namespace permeate

PERMEATE_REGISTER_PLUGIN(permeate::InflowProfilePlugin,
                         uniform,
                         permeate::uniform())
PERMEATE_REGISTER_PLUGIN(permeate::InflowProfilePlugin,
                         parabolic,
                         permeate::parabolic())
PERMEATE_REGISTER_PLUGIN(permeate::InflowProfilePlugin,
                         shear,
                         permeate::shear())
PERMEATE_REGISTER_PLUGIN(permeate::InflowProfilePlugin, plug, permeate::plug())
