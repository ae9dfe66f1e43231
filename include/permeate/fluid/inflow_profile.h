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
