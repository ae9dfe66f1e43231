// The entries of the subsection `Output' and the output directory: what is
// written, how often, and where. Declared and parsed in
// source/io/output_parameters.cc.
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace permeate
{
  struct OutputParameters
  {
    /// `Simulation control/Output directory' (declared with the simulation
    /// control, read here so that every writer finds it).
    std::string  output_directory;
    unsigned int time_series_interval;
    bool         energy_diagnostics = false;
    unsigned int field_interval;
    std::string  field_format; // vtu | hdf5 | none
    double       corner_probe_distance;

    /// Declare the subsection `Output'.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Read `Output' and `Simulation control/Output directory'.
    void
    parse(dealii::ParameterHandler &prm);
  };
} // namespace permeate
