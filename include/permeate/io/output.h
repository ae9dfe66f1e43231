// Output of permeate runs: the time series (CSV, SI units, stable column
// names), the fields (PVTU + PVD for ParaView, or HDF5 + XDMF), and the run
// summary.
#pragma once

#include <permeate/dem/particle_system.h>
#include <permeate/fluid/navier_stokes.h>

#include <deal.II/base/data_out_base.h>

#include <deal.II/lac/vector.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace permeate
{
  /// Opens @p filename for appending after cutting it to its first
  /// @p size bytes: a resumed run continues a file exactly where its
  /// checkpoint was written, dropping rows written after it.
  void
  reopen_at(std::ofstream     &out,
            const std::string &filename,
            std::uint64_t      size);

  /// CSV file with a header row; written by rank 0 only.
  class CsvWriter
  {
  public:
    CsvWriter(const std::string              &filename,
              const std::vector<std::string> &columns,
              MPI_Comm                        comm);
    /// Continue an existing file from its first @p size bytes (resume).
    CsvWriter(const std::string &filename,
              std::size_t        n_columns,
              MPI_Comm           comm,
              std::uint64_t      size);
    void
    write_row(const std::vector<double> &values);

    /// Bytes written so far (rank 0; 0 elsewhere), for a checkpoint.
    std::uint64_t
    size();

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

    /// Checkpoint: the file counter and the records of the PVD or XDMF
    /// index, so that a resumed run extends the same index.
    void
    save_state(BinaryOut &out) const;
    void
    load_state(BinaryIn &in);

  private:
    std::string                                 directory, format;
    Scaling                                     scaling;
    unsigned int                                counter = 0;
    std::vector<std::pair<double, std::string>> pvd_records;
    std::vector<dealii::XDMFEntry>              xdmf_entries;
  };
  /// The particles for ParaView: particles_NNNN.vtu (one point per
  /// particle, SI units: diameter, velocity, spin, hydrodynamic and DEM
  /// force, id) collected in particles.pvd. In ParaView, a Glyph filter
  /// with a sphere scaled by `diameter' shows them as disks. Rank 0 writes
  /// (every rank holds all particles).
  template <int dim>
  class ParticleWriter
  {
  public:
    ParticleWriter(const std::string &directory, MPI_Comm comm);

    void
    write(const dem::ParticleSystem<dim> &particles, double time_si);

    /// Checkpoint: the file counter and the PVD records.
    void
    save_state(BinaryOut &out) const;
    void
    load_state(BinaryIn &in);

  private:
    std::string                                 directory;
    bool                                        root;
    unsigned int                                counter = 0;
    std::vector<std::pair<double, std::string>> pvd_records;
  };
} // namespace permeate
