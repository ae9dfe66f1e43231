// permeate: direct numerical simulation of particles permeating a membrane
// pore (dead-end, constant-flux microfiltration; Ishigami et al., Ind. Eng.
// Chem. Res. 2013, 52, 4650) with Taylor-Hood finite elements.
//
// The program only reads the parameter file, checks all of it before it
// writes anything, and runs the scene (run_simulation<dim> for its
// `Dimension'); everything else lives in the libraries.
#include <permeate/io/checkpoint.h>
#include <permeate/simulator/parameters.h>
#include <permeate/simulator/prm_text.h>
#include <permeate/simulator/simulation.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

namespace
{
  const char *usage
    = "Usage: permeate FILE.prm            run the scene in FILE.prm\n"
      "       mpirun -np N permeate FILE.prm\n"
      "       permeate --print-parameters  print every parameter with its\n"
      "                                    default, unit and allowed range\n"
      "       permeate --help              this text\n"
      "\n"
      "permeate simulates the flow and the particles (immersed cut-cell\n"
      "boundary, DEM with contact and DLVO forces) in a membrane pore. The\n"
      "scene is a deal.II parameter file; start from parameters/default.prm\n"
      "(a particle through the pore). Output: time_series.csv, "
      "particles.csv,\nfields (PVTU/PVD) and run_summary.txt in the scene's "
      "`Simulation\ncontrol/Output directory'.\n";

  /// The useful part of a deal.II exception text ("Additional information").
  std::string
  short_message(const std::string &what)
  {
    const std::string key = "Additional information:";
    const auto        pos = what.find(key);
    std::string       m
      = pos == std::string::npos ? what : what.substr(pos + key.size());
    const auto end = m.find("Stacktrace:");
    if (end != std::string::npos)
      m = m.substr(0, end);
    std::string out;
    bool        space = false;
    for (const char c : m)
    {
      if (c == '\n' || c == ' ' || c == '\t')
        space = !out.empty();
      else
      {
        if (space)
          out += ' ';
        out += c;
        space = false;
      }
    }
    return out;
  }

  /// deal.II's ParameterHandler keeps the last of two `set' lines of the
  /// same entry without a word; a duplicated entry is almost always a
  /// mistake (an override appended to a scene), so it is refused, naming
  /// the entry and both lines.
  void
  check_duplicate_entries(const std::string &file)
  {
    std::ifstream                      in(file);
    std::map<std::string, std::size_t> seen;
    for (const auto &s : permeate::read_prm_settings(in))
    {
      const auto it = seen.find(s.entry);
      if (it != seen.end())
        throw permeate::InputError(
          "invalid value of `" + s.entry + "': set twice, on lines "
          + std::to_string(it->second) + " and " + std::to_string(s.line)
          + "; each entry may be set once (deal.II would silently keep "
            "the last value)");
      seen[s.entry] = s.line;
    }
  }

  /// The names of the files permeate writes into the output directory.
  bool
  is_permeate_output(const std::string &name)
  {
    for (const char *n : {"time_series.csv",
                          "particles.csv",
                          "run_summary.txt",
                          "convergence.csv",
                          "body_fitted.csv",
                          "solution.pvd",
                          "particles.pvd",
                          "solution.xdmf",
                          "particle_mesh.geo",
                          "particle_mesh.msh",
                          "particle_mesh.log"})
      if (name == n)
        return true;
    const auto ends = [&](const std::string &e)
    {
      return name.size() > e.size()
             && name.compare(name.size() - e.size(), e.size(), e) == 0;
    };
    return (name.rfind("solution_", 0) == 0 && (ends(".vtu") || ends(".pvtu")))
           || (name.rfind("particles_", 0) == 0 && ends(".vtu"))
           || (name.rfind("solution-", 0) == 0 && ends(".h5"));
  }

  /// Creates the output directory and removes the files of an earlier run
  /// (only the names permeate writes), on the root rank; every rank learns
  /// the outcome, so that a failure ends all ranks with the message.
  std::string
  prepare_output_directory(const std::string &directory,
                           const bool         root,
                           const bool         resume)
  {
    std::string error;
    if (root)
    {
      try
      {
        namespace fs = std::filesystem;
        fs::create_directories(directory);
        if (!fs::is_directory(directory))
          throw std::runtime_error("it is not a directory");
        // A resumed run continues the files that are there; a fresh run
        // removes an earlier run's files and checkpoints.
        if (!resume)
        {
          std::vector<fs::path> stale;
          for (const auto &e : fs::directory_iterator(directory))
            if (e.is_regular_file()
                && is_permeate_output(e.path().filename().string()))
              stale.push_back(e.path());
          for (const auto &f : stale)
            fs::remove(f);
          permeate::remove_checkpoints(directory);
        }
        // Writable?
        const std::string probe = directory + "/.permeate_write_test";
        if (!std::ofstream(probe))
          throw std::runtime_error("it is not writable");
        fs::remove(probe);
      }
      catch (const std::exception &e)
      {
        error = "invalid value of `Simulation control/Output directory': "
                "cannot use `"
                + directory + "': " + e.what();
      }
    }
    return dealii::Utilities::MPI::broadcast(MPI_COMM_WORLD, error, 0);
  }

  /// A run-time stop: the reason, into run_summary.txt (if the directory
  /// exists) and on the terminal.
  void
  report_stop(const std::string &directory, const std::string &message)
  {
    std::cerr << "permeate: the run stopped: " << message << std::endl;
    if (std::filesystem::is_directory(directory))
    {
      std::ofstream s(directory + "/run_summary.txt");
      s << "permeate run summary\n"
        << "status: the run STOPPED with an error before its end\n"
        << "reason: " << message << "\n"
        << "(time_series.csv and particles.csv hold the steps before the "
           "stop)\n";
    }
  }
  /// With `Simulation control/Resume': whether there is a whole checkpoint
  /// of this scene (else the refusal is printed, naming the entry). Checked
  /// before the run starts, like any other input.
  bool
  resumable(const permeate::Parameters &prm,
            const std::string          &arg,
            const bool                  root)
  {
    const permeate::CheckpointStore store(prm.output_directory, MPI_COMM_WORLD);
    const auto checkpoint = prm.resume ? store.newest() : std::nullopt;
    if (prm.resume && !checkpoint)
    {
      if (root)
        std::cerr << "permeate: error in " << arg
                  << ": invalid value of `Simulation control/Resume': there is "
                     "no complete checkpoint (checkpoint-<step>/) in `"
                  << prm.output_directory
                  << "'; run with Resume = false and a Checkpoint interval "
                     "first"
                  << std::endl;
      return false;
    }
    if (checkpoint)
    {
      // The checkpoint must be whole and of this scene: checked before the
      // run starts, like any other input.
      try
      {
        store.read_state(*checkpoint, prm.scene_fingerprint);
      }
      catch (const std::exception &e)
      {
        if (root)
          std::cerr << "permeate: error in " << arg
                    << ": invalid value of `Simulation control/Resume': "
                    << e.what() << std::endl;
        return false;
      }
    }
    return true;
  }
} // namespace

int
main(int argc, char *argv[])
{
  // Open MPI 4.1's shared-file-pointer component `sm' (chosen by MPI-IO's
  // ompio whenever a file is opened, as the checkpoint's mesh files are by
  // Triangulation::save and load) keys a named POSIX semaphore on the file's
  // base name (/dev/shm/sem.OMPIO_mesh_fixed.data): a run killed while it
  // held it, or another run opening a file of the same name at the same
  // time, left the next two-rank restart waiting in MPI_File_open for ever
  // (seen 2026-12-24 in program.restart under ctest -j 2). permeate uses no
  // shared file pointers; the component is excluded unless the user set
  // the parameter. Read by MPI_Init, so set before it.
  setenv("OMPI_MCA_sharedfp", "^sm", 0);
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root
    = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  if (argc != 2)
  {
    if (root)
      std::cerr << usage;
    return 2;
  }
  const std::string arg = argv[1];
  if (arg == "--help" || arg == "-h")
  {
    if (root)
      std::cout << usage;
    return 0;
  }

  dealii::ParameterHandler handler;
  permeate::Parameters::declare(handler);
  if (arg == "--print-parameters")
  {
    if (root)
      handler.print_parameters(
        std::cout,
        dealii::ParameterHandler::PRM
          | dealii::ParameterHandler::KeepDeclarationOrder);
    return 0;
  }

  permeate::Parameters prm;
  try
  {
    if (!std::ifstream(arg))
      throw permeate::InputError("cannot open the parameter file `" + arg
                                 + "'");
    check_duplicate_entries(arg);
    handler.parse_input(arg);
    prm.parse(handler);
  }
  catch (const permeate::InputError &e)
  {
    if (root)
      std::cerr << "permeate: error in " << arg << ": " << e.what()
                << std::endl;
    return 2;
  }
  catch (const std::exception &e)
  {
    if (root)
      std::cerr << "permeate: error in " << arg << ": "
                << short_message(e.what()) << std::endl;
    return 2;
  }

  // A resumed run needs a whole checkpoint of this scene: checked with the
  // rest of the input, before the output directory is touched.
  if (!resumable(prm, arg, root))
    return 2;

  // All input is checked (on every rank alike): only now is anything
  // written.
  const std::string dir_error
    = prepare_output_directory(prm.output_directory, root, prm.resume);
  if (!dir_error.empty())
  {
    if (root)
      std::cerr << "permeate: error in " << arg << ": " << dir_error
                << std::endl;
    return 2;
  }
  try
  {
    if (prm.dimension == 3)
      permeate::run_simulation<3>(prm, arg, MPI_COMM_WORLD);
    else
      permeate::run_simulation<2>(prm, arg, MPI_COMM_WORLD);
  }
  catch (const std::exception &e)
  {
    const unsigned int n_ranks
      = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    // An error may arise on one rank only, while the others wait in a
    // collective operation: report it and end all ranks. When every rank
    // stops alike, the root reports first (the others wait a moment and
    // are normally ended by its MPI_Abort before they print).
    if (!root)
      std::this_thread::sleep_for(std::chrono::seconds(2));
    report_stop(prm.output_directory, short_message(e.what()));
    if (n_ranks > 1)
      MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
  return 0;
}
