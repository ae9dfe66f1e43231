// A deal.II-free table of the DEM parameters (core/parameter_table.h, the
// one way every concern declares its entries), the single declaration of the
// DEM entries of the parameter file (subsection `Particles'): each entry has
// its place (a subsection of `Particles'), its name as the parameter files
// spell it, its default as text (taken from a default-constructed
// Parameters, parameters.h, the single source of the default values), a
// documentation string (unit, allowed range, source), the text pattern the
// ParameterHandler checks, and a setter that parses a text value into
// Parameters (throwing std::invalid_argument that names the entry when the
// text is not a value of the right type). A fixed range of an entry of the
// file is on the entry (with_range, checked when the scene is read, naming
// the entry); Parameters::validate() checks the DEM's own consistency, and
// the ranges relative to the scene are the scene's
// (source/simulator/parameter_checks.cc).
//
// The particles' table (coupling/particle_parameters.cc) lifts the entries
// with in_parameter_file set into subsection `Particles' / e.subsection.
// Entries without in_parameter_file are not (yet) in the parameter file:
// they keep the defaults of parameters.h in a run.
#pragma once

#include <permeate/core/parameter_table.h>
#include <permeate/dem/parameters.h>

#include <vector>

namespace permeate
{
  namespace dem
  {
    /// The entries of the DEM's Parameters: core/parameter_table.h's.
    using EntryPattern   = permeate::EntryPattern;
    using ParameterEntry = permeate::ParameterEntry<Parameters>;

    /// All entries: first those of the parameter file, in its order, then
    /// the others. Defaults taken from a default-constructed Parameters.
    std::vector<ParameterEntry>
    parameter_entries();
  } // namespace dem
} // namespace permeate
