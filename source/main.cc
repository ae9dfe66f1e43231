// permeate: direct numerical simulation of particles permeating a membrane
// pore (dead-end, constant-flux microfiltration; Ishigami et al., Ind. Eng.
// Chem. Res. 2013, 52, 4650) with Taylor-Hood finite elements.
//
// The program only reads the parameter file, checks it, and dispatches on
// the dimension; everything else lives in the libraries.
#include <permeate/core/parameters.h>
#include <permeate/core/simulation.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fstream>
#include <iostream>

namespace
{
  const char *usage
    = "Usage: permeate FILE.prm            run the scene in FILE.prm\n"
      "       mpirun -np N permeate FILE.prm\n"
      "       permeate --print-parameters  print every parameter with its\n"
      "                                    default, unit and allowed range\n"
      "       permeate --help              this text\n"
      "\n"
      "permeate simulates the flow (and, in later versions, the particles) in "
      "a\nmembrane pore. The scene is a deal.II parameter file; start from\n"
      "parameters/default.prm. Output: time_series.csv, fields (PVTU/PVD) and\n"
      "run_summary.txt in the scene's `Simulation control/Output directory'.\n";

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
} // namespace

int
main(int argc, char *argv[])
{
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

  try
  {
    permeate::run_simulation<2>(prm, arg, MPI_COMM_WORLD);
  }
  catch (const std::exception &e)
  {
    std::cerr << "permeate: the run stopped: " << short_message(e.what())
              << std::endl;
    return 1;
  }
  return 0;
}
