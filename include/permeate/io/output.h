// Output of permeate runs: the time series (CSV, SI units, stable column
// names), the fields (PVTU + PVD for ParaView, or HDF5 + XDMF), and the run
// summary.
#pragma once

#include <permeate/fluid/navier_stokes.h>

#include <deal.II/base/data_out_base.h>

#include <deal.II/lac/vector.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace permeate
{
  /// CSV file with a header row; written by rank 0 only.
  class CsvWriter
  {
  public:
    CsvWriter(const std::string              &filename,
              const std::vector<std::string> &columns,
              MPI_Comm                        comm);
    void
    write_row(const std::vector<double> &values);

  private:
    std::ofstream out;
    std::size_t   n_columns;
  };

  /// Velocity and pressure fields in SI units, as PVTU files collected in a
  /// PVD record, or HDF5 files with an XDMF description.
  template <int dim>
  class FieldWriter
  {
  public:
    FieldWriter(const std::string &directory,
                const std::string &format,
                const Scaling     &scaling);

    /// Write the fields, with optional cell-wise fields (name, values).
    void
    write(const NavierStokesSolver<dim> &solver,
          double                         time_si,
          const std::vector<std::pair<std::string, dealii::Vector<float>>>
            &cell_fields
          = {});

  private:
    std::string                                 directory, format;
    Scaling                                     scaling;
    unsigned int                                counter = 0;
    std::vector<std::pair<double, std::string>> pvd_records;
    std::vector<dealii::XDMFEntry>              xdmf_entries;
  };
} // namespace permeate
