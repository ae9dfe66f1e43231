// A deal.II-free table of the DEM parameters, the single declaration of the
// DEM entries of the parameter file (subsection `Particles'): each entry has
// its place (a subsection of `Particles'), its name as the parameter files
// spell it, its default as text (taken from a default-constructed
// Parameters, parameters.h, the single source of the default values), a
// documentation string (unit, allowed range, source), the text pattern the
// ParameterHandler checks, and a setter that parses a text value into
// Parameters (throwing std::invalid_argument that names the entry when the
// text is not a value of the right type). The range checks stay in
// Parameters::validate() and in the scene's checks
// (source/simulator/parameter_checks.cc).
//
// The glue (coupling/particle_parameters.cc) is two loops over the entries
// with in_parameter_file set:
//   declare: prm.declare_entry(e.name, e.default_value, <e.pattern>,
//            e.documentation) inside subsection `Particles' / e.subsection;
//   parse:   e.set(parameters, prm.get(e.name)).
// Entries without in_parameter_file are not (yet) in the parameter file:
// they keep the defaults of parameters.h in a run.
#pragma once

#include <permeate/dem/parameters.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace permeate
{
  namespace dem
  {
    /// The text pattern of an entry, as deal.II's Patterns would check it
    /// (described here without deal.II; the glue builds the Pattern).
    struct EntryPattern
    {
      enum class Kind
      {
        anything, ///< Patterns::Anything()
        real,     ///< Patterns::Double(lower, upper)
        integer,  ///< Patterns::Integer(integer_lower)
        boolean,  ///< Patterns::Bool()
        real_list ///< Patterns::List(Patterns::Double(), min_size, max_size)
      };
      Kind         kind          = Kind::anything;
      double       lower         = std::numeric_limits<double>::lowest();
      double       upper         = std::numeric_limits<double>::max();
      int          integer_lower = std::numeric_limits<int>::min();
      unsigned int min_size      = 0;
      unsigned int max_size      = 0;
    };

    struct ParameterEntry
    {
      /// Subsection of `Particles' the entry is in ("" for `Particles'
      /// itself, "DEM", "Feed"). Entries not in the parameter file name the
      /// group of Parameters they set ("DEM/Contact", ...).
      std::string subsection;
      /// The name as the parameter files spell it.
      std::string name;
      std::string default_value;
      /// Unit, allowed range and source of the value.
      std::string documentation;
      /// Whether the parameter file declares the entry.
      bool         in_parameter_file = false;
      EntryPattern pattern;
      std::function<void(Parameters &, const std::string &)> set;
      std::function<std::string(const Parameters &)>         get;
    };

    /// All entries: first those of the parameter file, in its order, then
    /// the others. Defaults taken from a default-constructed Parameters.
    std::vector<ParameterEntry>
    parameter_entries();
  } // namespace dem
} // namespace permeate
