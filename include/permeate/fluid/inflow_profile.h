// The inflow profiles of `Inflow/Profile': the velocity a constant-flux
// scene imposes at its inlet x = 0, as registered plugins
// (core/plugin_registry.h). Each is one record in a .cc file of
// source/fluid/inflow/ (a new profile is a new file there: CMake picks it
// up, the entry's selection and documentation list it).
#pragma once

#include <permeate/core/plugin_registry.h>

#include <functional>
#include <string>

namespace permeate
{
  /// The inlet of a 3D channel (geometry/domain.h), in the units of the
  /// call: its height H (the tube's diameter) and depth W, whether it is
  /// round, and whether the sides z = 0, W are walls (no-slip).
  struct InletSection
  {
    double height = 1, depth = 1;
    bool   round = false, walls_in_z = false;
  };

  /// A registered inflow profile.
  struct InflowProfilePlugin
  {
    /// The name `Inflow/Profile' gives it.
    std::string name;
    /// What it imposes, for the entry's documentation.
    std::string description;
    /// The streamwise velocity u_x at height y of an inlet of height H for
    /// the velocity U of `Inflow/Mean velocity' (times the time dependence),
    /// in any consistent units (the solver's are non-dimensional).
    std::function<double(double U, double y, double H)> velocity;
    /// In 3D, u_x at (y, z) of the inlet @p section, with mean U over it;
    /// empty for a profile that exists only in 2D (refused in 3D scenes).
    std::function<double(double U, double y, double z, const InletSection &)>
      velocity_3d;
    /// Whether the lateral walls move with the profile: they then carry
    /// velocity(U, 0, H) and velocity(U, H, H) (only in the channel scene
    /// with no-slip sides, at constant flux).
    bool moves_lateral_walls = false;
    /// Whether `Fluid solver/Outlet backflow = auto' stabilises the outlet
    /// against backflow. False where the profile itself carries flow into
    /// the domain through the outlet (shear: the lower half moves
    /// upstream), which the stabilisation would treat as backflow.
    bool outlet_backflow_by_default = true;
  };

  /// The profile called @p name (`Inflow/Profile'); an unknown name is
  /// refused naming the entry and the known names.
  inline const InflowProfilePlugin &
  inflow_profile(const std::string &name)
  {
    return PluginRegistry<InflowProfilePlugin>::instance().get(
      name, "Inflow/Profile");
  }
} // namespace permeate
