// Output writers; see include/permeate/io/output.h.
#include <permeate/io/output.h>

#include <deal.II/base/utilities.h>

#include <deal.II/numerics/data_component_interpretation.h>
#include <deal.II/numerics/data_out.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/vector.hpp>

#include <filesystem>
#include <iomanip>
#include <sstream>

namespace permeate
{
  using namespace dealii;

  CsvWriter::CsvWriter(const std::string              &filename,
                       const std::vector<std::string> &columns,
                       MPI_Comm                        comm)
      : n_columns(columns.size())
  {
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    out.open(filename);
    if (!out)
      throw std::runtime_error("cannot write " + filename);
    for (std::size_t i = 0; i < columns.size(); ++i)
      out << (i ? "," : "") << columns[i];
    out << '\n';
    out << std::setprecision(12);
  }

  void
  reopen_at(std::ofstream &out, const std::string &filename, std::uint64_t size)
  {
    if (!std::filesystem::exists(filename)
        || std::filesystem::file_size(filename) < size)
      throw std::runtime_error("cannot resume: " + filename
                               + " is missing or shorter than at the "
                                 "checkpoint");
    std::filesystem::resize_file(filename, size);
    out.open(filename, std::ios::app);
    if (!out)
      throw std::runtime_error("cannot write " + filename);
    out << std::setprecision(12);
  }

  CsvWriter::CsvWriter(const std::string  &filename,
                       const std::size_t   n_columns,
                       MPI_Comm            comm,
                       const std::uint64_t size)
      : n_columns(n_columns)
  {
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      reopen_at(out, filename, size);
  }

  std::uint64_t
  CsvWriter::size()
  {
    return out.is_open() ? static_cast<std::uint64_t>(out.tellp()) : 0;
  }

  void
  CsvWriter::write_row(const std::vector<double> &values)
  {
    if (!out.is_open())
      return;
    AssertThrow(values.size() == n_columns, ExcInternalError());
    for (std::size_t i = 0; i < values.size(); ++i)
      out << (i ? "," : "") << values[i];
    out << '\n';
    out.flush();
  }

  namespace
  {
    /// DataOut whose patches are in SI coordinates: the solver's mesh is
    /// non-dimensional, ParaView should show metres.
    template <int dim>
    class ScaledDataOut : public DataOut<dim>
    {
    public:
      void
      scale_patches(const double length)
      {
        scaled = DataOut<dim>::get_patches();
        for (auto &patch : scaled)
        {
          for (auto &v : patch.vertices)
            v *= length;
          // With curved cells the point coordinates are the last dim rows
          // of the data table (after the data fields).
          if (patch.points_are_available)
            for (unsigned int r = patch.data.n_rows() - dim;
                 r < patch.data.n_rows();
                 ++r)
              for (unsigned int c = 0; c < patch.data.n_cols(); ++c)
                patch.data(r, c) *= length;
        }
      }

      const std::vector<typename DataOut<dim>::Patch> &
      get_patches() const override
      {
        return scaled;
      }

    private:
      std::vector<typename DataOut<dim>::Patch> scaled;
    };
  } // namespace

  template <int dim>
  FieldWriter<dim>::FieldWriter(const std::string &directory,
                                const std::string &format,
                                const Scaling     &scaling)
      : directory(directory)
      , format(format)
      , scaling(scaling)
  {
  }

  template <int dim>
  void
  FieldWriter<dim>::write(
    const NavierStokesSolver<dim>                            &solver,
    const double                                              time_si,
    const std::vector<std::pair<std::string, Vector<float>>> &cell_fields)
  {
    if (format == "none")
      return;
    const auto &dh   = solver.get_space().dof_handler;
    MPI_Comm    comm = dh.get_communicator();

    // Fields in SI units.
    BlockVector si(solver.get_solution());
    si.block(0) *= scaling.velocity;
    si.block(1) *= scaling.pressure();

    std::vector<std::string> names(dim, "velocity");
    names.emplace_back("pressure");
    std::vector<DataComponentInterpretation::DataComponentInterpretation>
      interpretation(dim,
                     DataComponentInterpretation::component_is_part_of_vector);
    interpretation.push_back(DataComponentInterpretation::component_is_scalar);

    ScaledDataOut<dim> data_out;
    data_out.attach_dof_handler(dh);
    data_out.add_data_vector(si,
                             names,
                             DataOut<dim>::type_dof_data,
                             interpretation);
    Vector<float> subdomain(solver.get_space().triangulation.n_active_cells());
    for (auto &s : subdomain)
      s = solver.get_space().triangulation.locally_owned_subdomain();
    data_out.add_data_vector(subdomain, "subdomain");
    for (const auto &[name, values] : cell_fields)
      data_out.add_data_vector(values, name);
    const unsigned int degree = dh.get_fe().degree;
    data_out.build_patches(solver.get_space().get_mapping(),
                           degree,
                           DataOut<dim>::curved_inner_cells);
    data_out.scale_patches(scaling.length);

    DataOutBase::VtkFlags flags;
    flags.time                     = time_si;
    flags.write_higher_order_cells = true;
    data_out.set_flags(flags);

    if (format == "vtu")
    {
      const std::string pvtu = data_out.write_vtu_with_pvtu_record(
        directory + "/", "solution", counter, comm, 4, 0);
      pvd_records.emplace_back(time_si, pvtu);
      if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ofstream pvd(directory + "/solution.pvd");
        DataOutBase::write_pvd_record(pvd, pvd_records);
      }
    }
    else
    {
      const std::string h5
        = "solution-" + Utilities::int_to_string(counter, 4) + ".h5";
      DataOutBase::DataOutFilter filter(
        DataOutBase::DataOutFilterFlags(true, true));
      data_out.write_filtered_data(filter);
      data_out.write_hdf5_parallel(filter, directory + "/" + h5, comm);
      xdmf_entries.push_back(
        data_out.create_xdmf_entry(filter, h5, time_si, comm));
      data_out.write_xdmf_file(xdmf_entries,
                               directory + "/solution.xdmf",
                               comm);
    }
    ++counter;
  }

  template <int dim>
  void
  FieldWriter<dim>::save_state(BinaryOut &out) const
  {
    out.put(counter);
    out.put(pvd_records);
    std::ostringstream              xdmf;
    boost::archive::binary_oarchive archive(xdmf);
    archive << xdmf_entries;
    out.put(xdmf.str());
  }

  template <int dim>
  void
  FieldWriter<dim>::load_state(BinaryIn &in)
  {
    in.get(counter);
    in.get(pvd_records);
    std::string bytes;
    in.get(bytes);
    std::istringstream              xdmf(bytes);
    boost::archive::binary_iarchive archive(xdmf);
    archive >> xdmf_entries;
  }

  namespace
  {
    /// Points with data, as deal.II's output writers take them (patches
    /// of dimension 0, as Particles::DataOut makes).
    template <int dim>
    class PointOutput : public DataOutInterface<0, dim>
    {
    public:
      std::vector<DataOutBase::Patch<0, dim>> patches;
      std::vector<std::string>                names;
      std::vector<
        std::tuple<unsigned int,
                   unsigned int,
                   std::string,
                   DataComponentInterpretation::DataComponentInterpretation>>
        vectors;

    private:
      const std::vector<DataOutBase::Patch<0, dim>> &
      get_patches() const override
      {
        return patches;
      }
      std::vector<std::string>
      get_dataset_names() const override
      {
        return names;
      }
      std::vector<
        std::tuple<unsigned int,
                   unsigned int,
                   std::string,
                   DataComponentInterpretation::DataComponentInterpretation>>
      get_nonscalar_data_ranges() const override
      {
        return vectors;
      }
    };
  } // namespace

  template <int dim>
  ParticleWriter<dim>::ParticleWriter(const std::string &directory,
                                      MPI_Comm           comm)
      : directory(directory)
      , root(Utilities::MPI::this_mpi_process(comm) == 0)
  {
  }

  template <int dim>
  void
  ParticleWriter<dim>::write(const dem::ParticleSystem<dim> &particles,
                             const double                    time_si)
  {
    const std::string name
      = "particles_" + Utilities::int_to_string(counter++, 4) + ".vtu";
    if (!root)
      return;
    PointOutput<dim> out;
    out.names = {"diameter", "id", "spin"};
    for (const std::string v : {"velocity", "hydrodynamic_force", "dem_force"})
    {
      out.vectors.emplace_back(
        out.names.size(),
        out.names.size() + dim - 1,
        v,
        DataComponentInterpretation::component_is_part_of_vector);
      for (unsigned int d = 0; d < dim; ++d)
        out.names.push_back(v);
    }
    const auto &list = particles.particles();
    for (unsigned int k = 0; k < list.size(); ++k)
    {
      const auto                &p = list[k];
      DataOutBase::Patch<0, dim> patch;
      for (unsigned int d = 0; d < dim; ++d)
        patch.vertices[0][d] = p.position(d);
      patch.patch_index = k;
      patch.data.reinit(out.names.size(), 1);
      unsigned int row     = 0;
      patch.data(row++, 0) = 2 * p.radius;
      patch.data(row++, 0) = p.id;
      patch.data(row++, 0) = p.angular_velocity(0);
      for (const auto *v : {&p.velocity, &p.hydrodynamic_force, &p.dem_force})
        for (unsigned int d = 0; d < dim; ++d)
          patch.data(row++, 0) = (*v)(d);
      out.patches.push_back(patch);
    }
    DataOutBase::VtkFlags flags;
    flags.time = time_si;
    out.set_flags(flags);
    std::ofstream file(directory + "/" + name);
    out.write_vtu(file);
    pvd_records.emplace_back(time_si, name);
    std::ofstream pvd(directory + "/particles.pvd");
    DataOutBase::write_pvd_record(pvd, pvd_records);
  }

  template <int dim>
  void
  ParticleWriter<dim>::save_state(BinaryOut &out) const
  {
    out.put(counter);
    out.put(pvd_records);
  }

  template <int dim>
  void
  ParticleWriter<dim>::load_state(BinaryIn &in)
  {
    in.get(counter);
    in.get(pvd_records);
  }

  template class ParticleWriter<2>;
  template class ParticleWriter<3>;
  template class FieldWriter<2>;
  template class FieldWriter<3>;
} // namespace permeate
