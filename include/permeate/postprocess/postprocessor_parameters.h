// Which flow postprocessors a scene builds: the record a postprocessor
// plugin registers (FlowPostprocessorPlugin, core/plugin_registry.h), the
// entry `Output/Postprocessors' and the plugins' own entries
// (PostprocessorParameters). The postprocessors themselves:
// postprocess/flow_diagnostics.h and source/postprocess/.
#pragma once

#include <permeate/core/plugin_registry.h>
#include <permeate/geometry/geometry_parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace permeate
{
  template <int dim>
  class FlowPostprocessor;

  /// What decides, when the parameters are read, which postprocessors a
  /// scene builds without naming them and which it may name.
  struct PostprocessorScene
  {
    GeometryType geometry              = GeometryType::membrane_pore;
    bool         manufactured_solution = false;
    bool         energy_diagnostics    = false;
    bool         particles             = false;
    /// `Geometry/Membrane/Number of pores' (membrane pore scenes).
    unsigned int n_pores = 1;
  };

  /// The refusal of a postprocessor about the particles in the membrane
  /// (FlowPostprocessorPlugin::refuses): why a scene without membrane pore
  /// or without particles cannot use it ("" if it can).
  inline std::string
  needs_particles_at_a_membrane(const PostprocessorScene &s)
  {
    if (s.geometry != GeometryType::membrane_pore)
      return "needs `Geometry/Type' = membrane pore";
    if (!s.particles)
      return "needs particles (`Particles/Initial particles' or a feed)";
    return "";
  }

  /// A registered flow postprocessor (PERMEATE_REGISTER_PLUGIN in its .cc
  /// file): its name in `Output/Postprocessors', what it reports, its own
  /// entries (subsection `Output/<name>'), and when it is built.
  template <int dim>
  struct FlowPostprocessorPlugin
  {
    std::string name;
    std::string description;
    /// Declares the plugin's entries inside `Output/<name>' (empty: none).
    std::function<void(dealii::ParameterHandler &)> declare_parameters;
    /// Builds the postprocessor for the scene, reading its entries (the
    /// handler is inside `Output/<name>' when the plugin declared entries).
    std::function<
      std::unique_ptr<FlowPostprocessor<dim>>(dealii::ParameterHandler &,
                                              const PostprocessorScene &)>
      create;
    /// Set: built in every scene for which it returns true, and never
    /// named. Empty: built only when `Output/Postprocessors' names it.
    std::function<bool(const PostprocessorScene &)> automatic;
    /// Where an automatic one's columns go among the automatic ones (lower
    /// first: the geometry's group 0, the energy budget 1, the errors 2).
    int column_group = 0;
    /// Optional: why a scene cannot use it when named ("" if it can).
    std::function<std::string(const PostprocessorScene &)> refuses;
  };

  /// The record of a postprocessor that has no entries of its own (built
  /// by its default constructor): automatic when @p automatic is set.
  template <typename Postprocessor>
  FlowPostprocessorPlugin<2>
  postprocessor_plugin(const std::string &name,
                       const std::string &description,
                       std::function<bool(const PostprocessorScene &)> automatic
                       = {},
                       const int column_group = 0)
  {
    FlowPostprocessorPlugin<2> p;
    p.name        = name;
    p.description = description;
    p.create      = [](dealii::ParameterHandler &, const PostprocessorScene &)
    { return std::unique_ptr<FlowPostprocessor<2>>(new Postprocessor()); };
    p.automatic    = std::move(automatic);
    p.column_group = column_group;
    return p;
  }

  /// The flow postprocessors of a scene, chosen and built when the
  /// parameters are read (a bad name or entry is refused before any work):
  /// the automatic ones, then those `Output/Postprocessors' names, in its
  /// order.
  struct PostprocessorParameters
  {
    /// Declare `Output/Postprocessors' and every plugin's own entries.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Build the scene's postprocessors.
    void
    parse(dealii::ParameterHandler &prm, const PostprocessorScene &scene);

    /// The names of the postprocessors built, in their order.
    std::vector<std::string> names;
    /// They hold only their own parameters (values() is const), so copies
    /// of the scene's parameters share them.
    std::vector<std::shared_ptr<const FlowPostprocessor<2>>> postprocessors;
  };

} // namespace permeate
