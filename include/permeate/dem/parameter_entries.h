// A deal.II-free table of the DEM parameters for the ParameterHandler glue:
// each entry has a subsection (of "DEM"), a name, its default as text, a
// documentation string (with units and source), and a setter that parses a
// text value into Parameters (throwing std::invalid_argument that names the
// entry when the text is not a value of the right type). Range checks stay in
// Parameters::validate(). The glue is then two loops:
//   declare: prm.declare_entry(e.name, e.default_value, Patterns::Anything(),
//            e.documentation) inside subsection "DEM" / e.subsection;
//   parse:   e.set(parameters, prm.get(e.name)); then parameters.validate().
#pragma once

#include <permeate/dem/parameters.h>

#include <functional>
#include <string>
#include <vector>

namespace permeate
{
  namespace dem
  {
    struct ParameterEntry
    {
      /// Subsection inside "DEM" ("" for the top level of "DEM").
      std::string                                            subsection;
      std::string                                            name;
      std::string                                            default_value;
      std::string                                            documentation;
      std::function<void(Parameters &, const std::string &)> set;
      std::function<std::string(const Parameters &)>         get;
    };

    /// All entries, defaults taken from a default-constructed Parameters.
    std::vector<ParameterEntry>
    parameter_entries();
  } // namespace dem
} // namespace permeate
