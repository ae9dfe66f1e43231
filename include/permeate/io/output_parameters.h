// The entries of the subsection `Output' and the output directory: what is
// written, how often, and where. Their table
// (core/parameter_table.h) is in source/io/output_parameters.cc.
#pragma once

#include <permeate/core/parameter_table.h>

#include <string>

namespace permeate
{
  struct OutputParameters
  {
    /// `Simulation control/Output directory' (declared here, in the
    /// subsection of the simulation control, so that every writer finds it).
    std::string  output_directory      = "output";
    unsigned int time_series_interval  = 1;
    bool         energy_diagnostics    = false;
    unsigned int field_interval        = 0;
    std::string  field_format          = "vtu"; // vtu | hdf5 | none
    double       corner_probe_distance = 7.5e-8;

    /// The entries (core/parameter_table.h), from the top level.
    static const ParameterTable<OutputParameters> &
    parameter_table();
  };
} // namespace permeate
