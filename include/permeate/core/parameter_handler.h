// The deal.II glue of core/parameter_table.h: declare a table's entries in a
// dealii::ParameterHandler and read them back into the struct. Both start
// in the handler's current subsection and enter each entry's subsection
// path below it. The one header of core/ that includes deal.II; the DEM
// library does not include it.
#pragma once

#include <permeate/core/input_error.h>
#include <permeate/core/parameter_table.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>

namespace permeate
{
  /// The deal.II pattern @p p describes.
  inline std::unique_ptr<dealii::Patterns::PatternBase>
  make_pattern(const EntryPattern &p)
  {
    namespace P = dealii::Patterns;
    using Kind  = EntryPattern::Kind;
    switch (p.kind)
    {
      case Kind::real:
        return std::make_unique<P::Double>(p.lower, p.upper);
      case Kind::integer:
        return std::make_unique<P::Integer>(p.integer_lower, p.integer_upper);
      case Kind::boolean:
        return std::make_unique<P::Bool>();
      case Kind::real_list:
        return std::make_unique<P::List>(P::Double(p.lower, p.upper),
                                         p.min_size,
                                         p.max_size);
      case Kind::selection:
        return std::make_unique<P::Selection>(p.choices);
      case Kind::real_map:
        return std::make_unique<P::Map>(P::Anything(), P::Double());
      case Kind::anything:
      default:
        return std::make_unique<P::Anything>();
    }
  }

  namespace internal
  {
    /// Calls @p f(entry) for each entry of the parameter file, inside the
    /// entry's subsection.
    template <typename Struct, typename Function>
    void
    for_each_entry(dealii::ParameterHandler                  &prm,
                   const std::vector<ParameterEntry<Struct>> &entries,
                   const Function                            &f)
    {
      for (const auto &e : entries)
      {
        if (!e.in_parameter_file)
          continue;
        unsigned int depth = 0;
        std::string  rest  = e.subsection;
        while (!rest.empty())
        {
          const auto slash = rest.find('/');
          prm.enter_subsection(rest.substr(0, slash));
          ++depth;
          rest = slash == std::string::npos ? "" : rest.substr(slash + 1);
        }
        f(e);
        for (; depth > 0; --depth)
          prm.leave_subsection();
      }
    }
  } // namespace internal

  /// Declare the entries of @p entries that are in the parameter file,
  /// below the current subsection.
  template <typename Struct>
  void
  declare_entries(dealii::ParameterHandler                  &prm,
                  const std::vector<ParameterEntry<Struct>> &entries)
  {
    internal::for_each_entry(prm,
                             entries,
                             [&](const ParameterEntry<Struct> &e)
                             {
                               prm.declare_entry(e.name,
                                                 e.default_value,
                                                 *make_pattern(e.pattern),
                                                 e.documentation);
                             });
  }

  /// Read what declare_entries() declared into @p s. A value the entry's
  /// reader refuses is an InputError naming the entry by its path
  /// @p path_prefix + subsection + name.
  template <typename Struct>
  void
  parse_entries(dealii::ParameterHandler                  &prm,
                const std::vector<ParameterEntry<Struct>> &entries,
                Struct                                    &s,
                const std::string                         &path_prefix)
  {
    internal::for_each_entry(
      prm,
      entries,
      [&](const ParameterEntry<Struct> &e)
      {
        try
        {
          e.set(s, prm.get(e.name));
        }
        catch (const std::invalid_argument &error)
        {
          // The reader names the entry by its short name; the message
          // names it by its path instead.
          std::string       what   = error.what();
          const std::string prefix = "parameter '" + e.name + "': ";
          if (what.compare(0, prefix.size(), prefix) == 0)
            what.erase(0, prefix.size());
          throw InputError("invalid value of `" + path_prefix
                           + (e.subsection.empty() ? "" : e.subsection + "/")
                           + e.name + "': " + what);
        }
      });
  }

  /// Declare every entry of @p table below the current subsection.
  template <typename Struct>
  void
  declare_entries(dealii::ParameterHandler     &prm,
                  const ParameterTable<Struct> &table)
  {
    declare_entries(prm, table.entries());
  }

  /// Read every entry of @p table into @p s; the paths in messages start at
  /// the current subsection.
  template <typename Struct>
  void
  parse_entries(dealii::ParameterHandler     &prm,
                const ParameterTable<Struct> &table,
                Struct                       &s)
  {
    parse_entries(prm, table.entries(), s, "");
  }
} // namespace permeate
