// The run modes of permeate: steady, unsteady, convergence study.
//
// A run reads as the algorithm: check the input, prepare the output
// directory, build the mesh and the flow solver, solve (steady, or step in
// time), evaluate the diagnostics, write the time series, the fields and the
// run summary.
#pragma once

#include <permeate/simulator/parameters.h>

#include <mpi.h>

#include <string>

namespace permeate
{
  /// Run the scene described by @p prm (read from @p parameter_file).
  template <int dim>
  void
  run_simulation(const Parameters  &prm,
                 const std::string &parameter_file,
                 MPI_Comm           comm);
} // namespace permeate
