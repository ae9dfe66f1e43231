// The entries of `Output' and the output directory; see
// include/permeate/io/output_parameters.h.
#include <permeate/core/parameter_handler.h>
#include <permeate/io/output_parameters.h>

namespace permeate
{
  namespace
  {
    using P = OutputParameters;

    void
    add_simulation_control_entries(ParameterTable<P> &t)
    {
      t.in("Simulation control")
        .add("Output directory",
             &P::output_directory,
             "Directory for time_series.csv, fields and "
             "run_summary.txt. Created at start (after all input "
             "is checked); the files an earlier run of permeate "
             "wrote there (time_series.csv, particles.csv, "
             "run_summary.txt, convergence.csv, body_fitted.csv, "
             "solution.pvd/.xdmf, solution_*.vtu/.pvtu, "
             "particles.pvd, particles_*.vtu, checkpoint-*/, "
             "solution-*.h5, particle_mesh.*) are removed first; "
             "other files are left alone.");
    }

    void
    add_output_entries(ParameterTable<P> &t)
    {
      t.in("Output")
        .add("Time series interval",
             &P::time_series_interval,
             pattern::integer(1),
             "Write a row of time_series.csv every this many "
             "time steps, >= 1.")
        .add("Field interval",
             &P::field_interval,
             pattern::integer(0),
             "Write velocity and pressure fields every this many "
             "time steps; 0: only the initial and final state "
             "(steady runs: the solution).")
        .add("Field format",
             &P::field_format,
             pattern::selection("vtu|hdf5|none"),
             "vtu: PVTU + PVD (ParaView); hdf5: HDF5 + XDMF; "
             "none. With particles, vtu and hdf5 also write "
             "particles_NNNN.vtu + particles.pvd at the same "
             "times (points with diameter, velocity, spin and "
             "forces: a Glyph filter shows them as disks).")
        .add("Energy diagnostics",
             &P::energy_diagnostics,
             "Add to time_series.csv: kinetic_energy = rho/2 "
             "int |u|^2 [J/m], dissipation = 2 rho nu int "
             "eps(u) : eps(u) [W/m], divergence_l2 = ||div u|| [m/s] and "
             "weak_divergence_max = max_i |(psi_i, div u)| / "
             "(psi_i, 1) over the pressure basis [1/s] (the "
             "discrete mass residual).")
        .add("Corner probe distance",
             &P::corner_probe_distance,
             pattern::real(0),
             "delta [m] > 0, below half the pore width and the "
             "membrane's distance from the inlet: tmp_corner is p(inlet "
             "corner + delta along its bisector) - p(outlet corner + "
             "delta along its bisector), at the lower pore "
             "corners. Default: the paper's grid spacing 21 "
             "um / 280.");
    }
  } // namespace

  PERMEATE_PARAMETER_TABLE(OutputParameters,
                           add_simulation_control_entries,
                           add_output_entries)
} // namespace permeate
