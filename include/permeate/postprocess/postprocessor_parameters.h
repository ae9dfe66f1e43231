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
#include <type_traits>
#include <utility>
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
    /// `Dimension': which of a plugin's constructors is called.
    unsigned int dimension = 2;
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

  /// A registered flow postprocessor (PERMEATE_REGISTER_POSTPROCESSOR in its
  /// .cc file): its name in `Output/Postprocessors', what it reports, its own
  /// entries (subsection `Output/<name>'), and when it is built.
  struct FlowPostprocessorPlugin
  {
    /// Builds the postprocessor of dimension @p dim for the scene, reading
    /// its entries (the handler is inside `Output/<name>' when the plugin
    /// declared entries).
    template <int dim>
    using Creator = std::function<
      std::unique_ptr<FlowPostprocessor<dim>>(dealii::ParameterHandler &,
                                              const PostprocessorScene &)>;

    std::string name;
    std::string description;
    /// Declares the plugin's entries inside `Output/<name>' (empty: none).
    std::function<void(dealii::ParameterHandler &)> declare_parameters;
    /// The class instantiated in 2D and in 3D.
    Creator<2> create_2d;
    Creator<3> create_3d;
    /// Set: built in every scene for which it returns true, and never
    /// named. Empty: built only when `Output/Postprocessors' names it.
    std::function<bool(const PostprocessorScene &)> automatic;
    /// Where an automatic one's columns go among the automatic ones (lower
    /// first: the geometry's group 0, the energy budget 1, the errors 2).
    int column_group = 0;
    /// Optional: why a scene cannot use it when named ("" if it can).
    std::function<std::string(const PostprocessorScene &)> refuses;
  };

  namespace postprocessor_traits
  {
    // What a postprocessor class declares of the optional members that
    // postprocessor_record() reads (the detection idiom of C++17).
    template <template <class> class Member, class T, class = void>
    struct has : std::false_type
    {
    };
    template <template <class> class Member, class T>
    struct has<Member, T, std::void_t<Member<T>>> : std::true_type
    {
    };

    template <class T>
    using declare_parameters = decltype(T::declare_parameters(
      std::declval<dealii::ParameterHandler &>()));
    template <class T>
    using parse_parameters = decltype(std::declval<T &>().parse_parameters(
      std::declval<dealii::ParameterHandler &>(),
      std::declval<const PostprocessorScene &>()));
    template <class T>
    using built_automatically = decltype(T::built_automatically(
      std::declval<const PostprocessorScene &>()));
    template <class T>
    using refuses
      = decltype(T::refuses(std::declval<const PostprocessorScene &>()));

    /// A postprocessor of class @p Postprocessor, its entries read.
    template <class Postprocessor>
    std::unique_ptr<FlowPostprocessor<Postprocessor::dimension>>
    create(dealii::ParameterHandler &prm, const PostprocessorScene &s)
    {
      auto postprocessor = std::make_unique<Postprocessor>();
      if constexpr (has<parse_parameters, Postprocessor>::value)
        postprocessor->parse_parameters(prm, s);
      (void)prm;
      (void)s;
      return postprocessor;
    }
  } // namespace postprocessor_traits

  /// The registry record of the postprocessor class @p Postprocessor (in
  /// the manner of ASPECT's ASPECT_REGISTER_POSTPROCESSOR): built by its
  /// default constructor, and taking from the class whichever of these
  /// members it has:
  ///   static void declare_parameters(dealii::ParameterHandler &)
  ///       its own entries, in subsection `Output/<name>';
  ///   void parse_parameters(dealii::ParameterHandler &,
  ///                         const PostprocessorScene &)
  ///       reads them (and what it needs of the scene) when it is built;
  ///   static bool built_automatically(const PostprocessorScene &)
  ///       built, never named, in every scene for which it is true, its
  ///       columns placed by `static constexpr int column_group';
  ///   static std::string refuses(const PostprocessorScene &)
  ///       why a scene cannot use it when named ("" if it can).
  ///
  /// The class template is instantiated in 2D and 3D; the static members
  /// are taken from the 2D class.
  template <template <int> class PostprocessorClass>
  FlowPostprocessorPlugin
  postprocessor_record(const std::string &name, const std::string &description)
  {
    using namespace postprocessor_traits;
    using Postprocessor = PostprocessorClass<2>;
    FlowPostprocessorPlugin p;
    p.name        = name;
    p.description = description;
    if constexpr (has<declare_parameters, Postprocessor>::value)
      p.declare_parameters = &Postprocessor::declare_parameters;
    p.create_2d = &postprocessor_traits::create<PostprocessorClass<2>>;
    p.create_3d = &postprocessor_traits::create<PostprocessorClass<3>>;
    if constexpr (has<built_automatically, Postprocessor>::value)
    {
      p.automatic    = &Postprocessor::built_automatically;
      p.column_group = Postprocessor::column_group;
    }
    if constexpr (has<refuses, Postprocessor>::value)
      p.refuses = &Postprocessor::refuses;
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
    /// The same in a 3D scene.
    std::vector<std::shared_ptr<const FlowPostprocessor<3>>> postprocessors_3d;

    /// The postprocessors of a scene of dimension @p dim.
    template <int dim>
    const std::vector<std::shared_ptr<const FlowPostprocessor<dim>>> &
    built() const
    {
      if constexpr (dim == 2)
        return postprocessors;
      else
        return postprocessors_3d;
    }
  };

} // namespace permeate

/// Register the flow postprocessor class template @p Class (instantiated
/// for 2D and 3D) under @p name, the name `Output/Postprocessors' uses, with
/// @p description (what it reports, with units): one line after the class,
/// in its own .cc file inside namespace permeate.
#define PERMEATE_REGISTER_POSTPROCESSOR(Class, name, description) \
  PERMEATE_REGISTER_PLUGIN(                                       \
    ::permeate::FlowPostprocessorPlugin,                          \
    Class,                                                        \
    ::permeate::postprocessor_record<Class>(name, description))
