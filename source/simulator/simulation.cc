// The run modes; see include/permeate/simulator/simulation.h.
#include <permeate/coupling/particle_coupling.h>
#include <permeate/coupling/refinement_band.h>
#include <permeate/fluid/navier_stokes.h>
#include <permeate/io/checkpoint.h>
#include <permeate/io/output.h>
#include <permeate/postprocess/flow_diagnostics.h>
#include <permeate/reference/body_fitted_particle.h>
#include <permeate/simulator/simulation.h>
#include <permeate/simulator/simulator.h>

#include "flow_run.h"

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/convergence_table.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    /// One line on the terminal, rewritten in place: step, simulated time,
    /// estimated wall time to the end. Silent unless asked for, or `auto'
    /// and standard output is a terminal.
    class ProgressLine
    {
    public:
      ProgressLine(const std::string &mode,
                   const bool         root,
                   const unsigned int first_step = 1)
          : enabled(root && (mode == "on" || (mode == "auto" && isatty(1))))
          , first_step(first_step)
          , start(std::chrono::steady_clock::now())
          , last(start)
      {
      }

      void
      update(const unsigned int step,
             const unsigned int n_steps,
             const double       time_si)
      {
        if (!enabled)
          return;
        const auto now = std::chrono::steady_clock::now();
        if (step != n_steps
            && std::chrono::duration<double>(now - last).count() < 0.5)
          return;
        last = now;
        const double elapsed
          = std::chrono::duration<double>(now - start).count();
        const double eta = elapsed / (step + 1 - first_step) * (n_steps - step);
        std::cout << "\r  step " << step << "/" << n_steps
                  << "  t = " << std::setprecision(4) << std::scientific
                  << time_si << " s  ETA " << std::fixed << std::setprecision(0)
                  << eta << " s   " << std::defaultfloat << std::flush;
        if (step == n_steps)
          std::cout << std::endl;
      }

      /// Adaptive steps: the ETA from the simulated time.
      void
      update_by_time(const unsigned int step,
                     const double       time_si,
                     const double       end_time)
      {
        if (!enabled)
          return;
        const auto now  = std::chrono::steady_clock::now();
        const bool done = time_si >= end_time * (1 - 1e-12);
        if (!done && std::chrono::duration<double>(now - last).count() < 0.5)
          return;
        last = now;
        if (!started)
        {
          started    = true;
          start_time = time_si;
          start      = now;
        }
        const double elapsed
          = std::chrono::duration<double>(now - start).count();
        const double done_fraction
          = (time_si - start_time) / std::max(end_time - start_time, 1e-300);
        const double eta = done_fraction > 0
                             ? elapsed * (1 - done_fraction) / done_fraction
                             : 0;
        std::cout << "\r  step " << step << "  t = " << std::setprecision(4)
                  << std::scientific << time_si << " / " << end_time
                  << " s  ETA " << std::fixed << std::setprecision(0) << eta
                  << " s   " << std::defaultfloat << std::flush;
        if (done)
          std::cout << std::endl;
      }

    private:
      bool                                  enabled;
      unsigned int                          first_step;
      std::chrono::steady_clock::time_point start, last;
      bool                                  started    = false;
      double                                start_time = 0;
    };

    template <int dim>
    std::string
    time_summary(const simulator::FlowRun<dim> &run)
    {
      if (run.prm.run_mode != RunMode::unsteady)
        return "";
      const Clock       &c = run.clock;
      std::ostringstream s;
      s << std::setprecision(6) << "time steps:       " << c.step_number()
        << " steps";
      if (c.adaptive())
        s << " (adaptive, tolerance " << run.prm.time_tolerance << "), "
          << c.n_rejected() << " rejected, step " << c.smallest_step() << " .. "
          << c.largest_step() << " s";
      else if (c.random_step_ratios())
        s << " (random step ratios), step " << c.smallest_step() << " .. "
          << c.largest_step() << " s";
      else
        s << " of " << run.prm.time_step << " s (fixed)";
      s << "\n";
      return s.str();
    }

    /// How the flow is driven through the inlet (Inflow/Driving).
    std::string
    inflow_summary(const Parameters &prm)
    {
      std::ostringstream s;
      if (prm.pressure_driven)
        s << "constant pressure, pressure drop " << prm.inlet_pressure << " Pa";
      else
        s << "constant flux, " << prm.inflow().name << " profile";
      return s.str();
    }

    /// The membrane's pores (membrane pore scenes): their number, and each
    /// pore's lateral walls [m].
    std::string
    pore_summary(const Parameters &prm)
    {
      if (!prm.has_membrane())
        return "";
      std::ostringstream s;
      s << std::setprecision(10) << "pores:            " << prm.n_pores
        << " (walls";
      for (const PoreSpan &pore : prm.pores())
        s << " [" << pore.lower << ", " << pore.upper << "]";
      s << " m)\n";
      return s.str();
    }

    template <int dim>
    std::string
    particle_summary(const simulator::FlowRun<dim> &run)
    {
      std::ostringstream s;
      if (!run.coupling)
      {
        s << "  particles: none (no particle code constructed)\n";
        return s.str();
      }
      const auto &ps = run.coupling->particles();
      s << "  particles: " << ps.particles().size()
        << " at the end; cut-cell immersed boundary (Nitsche penalty "
        << run.prm.particles.nitsche_penalty << ", ghost penalty "
        << run.prm.particles.ghost_penalty_velocity << " / "
        << run.prm.particles.ghost_penalty_pressure << ", band "
        << run.prm.particles.ghost_penalty_band << " cells, extension region "
        << (run.prm.particles.extend_whole_body ? "body" : "strip")
        << ")\n  DEM force models:";
      for (const auto &n : ps.active_model_names())
        s << " " << n;
      if (ps.active_model_names().empty())
        s << " none";
      const auto &sub = ps.substep_info();
      s << "\n  DEM sub-steps: " << sub.justification << "\n";
      // The largest overlap of any contact at any DEM sub-step (the
      // particles.csv rows only sample the ends of the fluid steps).
      s << "  DEM max overlap: " << ps.contact_statistics().max_overlap_fraction
        << " of the radius (largest over every DEM sub-step of the run)\n";
      if (run.band)
        s << "  mesh: moving refinement band (" << run.prm.particle_refinements
          << " levels, margin " << run.prm.particle_refinement_margin
          << " m), adapted " << run.band->n_adaptations() << " times\n";
      const auto feed = ps.feed_statistics();
      if (run.prm.particles.dem.feed.enabled)
        s << "  feed: " << feed.n_fed << " fed, " << feed.n_removed_outlet
          << " left through the outlet, realised fraction "
          << feed.realised_fraction << " (requested " << feed.requested_fraction
          << ")\n";
      if (run.prm.particles.dem.feed.remove_at_inlet)
        s << "  backflush: " << feed.n_removed_inlet
          << " particles left through the inlet\n";
      if (run.prm.has_membrane())
      {
        // Where the particles are at the end (Domain::place_of), and how
        // many passed the membrane over the run: those downstream now and
        // those the outlet removed (it lies downstream of the membrane).
        std::array<unsigned int, 4> n{};
        std::vector<unsigned int>   in_pore(run.prm.n_pores, 0);
        const double                L = run.domain.scaling().length;
        for (const auto &p : ps.particles())
        {
          Point<dim> centre;
          for (unsigned int i = 0; i < dim; ++i)
            centre[i] = p.position(i) / L;
          const auto [place, pore] = run.domain.place_of(centre, p.radius / L);
          ++n[static_cast<unsigned int>(place)];
          if (place == ParticlePlace::in_pore && pore >= 1
              && pore <= in_pore.size())
            ++in_pore[pore - 1]; // place_of numbers the pores from 1
        }
        s << "  places at the end: " << n[0] << " suspended, " << n[1]
          << " at the face, " << n[2] << " in the pores (";
        for (unsigned int k = 0; k < in_pore.size(); ++k)
          s << (k ? ", " : "") << in_pore[k];
        s << "), " << n[3] << " downstream; passed the membrane over the run: "
          << n[3] + feed.n_removed_outlet << "\n";
      }
      s << "  force budget (largest magnitude over the run, N/m):\n";
      for (const auto &[name, value] : run.coupling->force_budget())
        s << "    " << name << ": " << value << "\n";
      return s.str();
    }

    /// " a, b" (or " none"): the names of the flow terms or the
    /// postprocessors built.
    std::string
    name_list(const std::vector<std::string> &names)
    {
      std::string list;
      for (const auto &n : names)
        list += (list.empty() ? " " : ", ") + n;
      return list.empty() ? " none" : list;
    }

    template <int dim>
    void
    write_summary(const Parameters              &prm,
                  const std::string             &parameter_file,
                  const simulator::FlowRun<dim> &run,
                  const std::string             &timer_text,
                  const double                   wall_time,
                  MPI_Comm                       comm,
                  const NamedValues             &final_values,
                  const std::uint64_t            checksum)
    {
      if (Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      std::ofstream  s(prm.output_directory + "/run_summary.txt");
      const auto    &st = run.solver.statistics();
      const Scaling &sc = run.domain.scaling();
      s << "permeate run summary\n"
        << "scene:            " << parameter_file << "\n"
        << "run mode:         " << to_string(prm.run_mode) << "\n"
        << "geometry:         " << to_string(prm.geometry_type) << "\n"
        << pore_summary(prm) << "dimension:        " << dim << "\n"
        << "MPI ranks:        " << Utilities::MPI::n_mpi_processes(comm) << "\n"
        << "Reynolds number:  " << sc.reynolds_number() << " (reference length "
        << sc.length << " m, velocity " << sc.velocity << " m/s)\n"
        << "inflow:           " << inflow_summary(prm) << "\n"
        << "effects active:\n"
        << "  fluid: Navier-Stokes, convection " << to_string(prm.convection)
        << (prm.grad_div > 0 ? ", grad-div " + std::to_string(prm.grad_div)
                             : std::string())
        << "\n"
        << "  manufactured solution: " << prm.manufactured_solution << "\n"
        << particle_summary(run)
        << "  flow terms:" << name_list(run.solver.term_names()) << "\n"
        << "  postprocessors:"
        << name_list(run.diagnostics.postprocessor_names()) << "\n"
        << "mesh and solver:  " << run.solver.description() << "\n"
        << time_summary(run) << "work:             " << st.nonlinear_solves
        << " nonlinear solves, " << st.nonlinear_iterations
        << " Newton iterations, " << st.linear_solves << " linear solves, "
        << st.linear_iterations << " Krylov iterations, "
        << st.matrix_assemblies << " matrix assemblies, "
        << st.preconditioner_builds << " factorisations/preconditioner builds"
        << (prm.particles.active() && prm.particle_operator_update
              ? ", " + std::to_string(st.local_update_fallbacks)
                  + " local-update fallbacks"
              : std::string())
        << (prm.convection == ConvectionTreatment::implicit
                && prm.jacobian_reuse
              ? ", " + std::to_string(st.newton_backtracks)
                  + " Newton steps undone"
              : std::string())
        << "\n"
        << "wall time:        " << wall_time << " s\n"
        << "state checksum:   " << std::hex << checksum << std::dec
        << " (the final solution and particles; equal only "
        << "for bit-identical runs on the same number of ranks)\n"
        << "final values (SI):\n";
      for (const auto &[name, value] : final_values)
        s << "  " << name << " = " << std::setprecision(12) << value << "\n";
      s << "\n" << timer_text;
    }

  } // namespace

  template <int dim>
  Simulator<dim>::Simulator(const Parameters  &prm,
                            const std::string &parameter_file,
                            MPI_Comm           comm)
      : prm(prm)
      , parameter_file(parameter_file)
      , comm(comm)
      , root(Utilities::MPI::this_mpi_process(comm) == 0)
      , pcout(std::cout, root)
      , timer_stream(timer_text, root)
      // The timer is local to each rank (MPI_COMM_SELF): its sections
      // then never synchronise the ranks, so an error on one rank cannot
      // hang the others in a timer, and its destructor stays silent when
      // an exception ends the run (rank 0's times are reported).
      , timer(MPI_COMM_SELF,
              timer_stream,
              TimerOutput::never,
              TimerOutput::wall_times)
      , store(prm.output_directory, comm)
  {
    wall.start();
  }

  template <int dim>
  void
  Simulator<dim>::run()
  {
    // All input has been checked: only now does the output directory
    // appear.
    if (root)
      std::filesystem::create_directories(prm.output_directory);
    MPI_Barrier(comm);
    pcout << "permeate: " << to_string(prm.run_mode) << " run of "
          << parameter_file << " on " << Utilities::MPI::n_mpi_processes(comm)
          << " MPI rank(s)" << std::endl;

    if (prm.run_mode == RunMode::convergence_study)
    {
      simulator::run_convergence_study<dim>(prm, comm, timer, pcout);
      finish_study("convergence study");
      return;
    }
    if (prm.run_mode == RunMode::body_fitted_particle)
    {
      // (2D only: Parameters::validate() refuses it in 3D.)
      if constexpr (dim == 2)
        run_body_fitted_particle<dim>(simulator::body_fitted_scene(prm),
                                      parameter_file,
                                      comm,
                                      timer,
                                      pcout);
      finish_study("body-fitted particle run");
      return;
    }

    // The run, fresh or from the newest checkpoint (Simulation control/
    // Resume); the writers then continue their files where it was
    // written.
    unsigned int first_step = 1;
    if (prm.resume)
    {
      const CheckpointStore::Checkpoint c = *store.newest();
      resumed.emplace(restore(c));
      first_step = c.step + 1;
      pcout << "  resumed from " << c.directory << " (after step " << c.step
            << ")" << std::endl;
    }
    else
      flow = std::make_unique<simulator::FlowRun<dim>>(prm, comm, timer, pcout);
    open_outputs();

    if (prm.run_mode == RunMode::steady)
      run_steady();
    else
      run_unsteady(first_step);
    finish();
  }

  template <int dim>
  void
  Simulator<dim>::finish_study(const std::string &what)
  {
    timer.print_summary();
    if (root)
    {
      std::ofstream s(prm.output_directory + "/run_summary.txt");
      s << "permeate " << what << " of " << parameter_file << "\n"
        << "MPI ranks: " << Utilities::MPI::n_mpi_processes(comm)
        << "\nwall time: " << wall.wall_time() << " s\n\n"
        << timer_text.str();
    }
  }

  template <int dim>
  BinaryIn
  Simulator<dim>::restore(const CheckpointStore::Checkpoint &c)
  {
    BinaryIn state = store.read_state(c, prm.scene_fingerprint);
    flow.reset(); // the old mesh and matrices go first
    flow = std::make_unique<simulator::FlowRun<dim>>(
      prm, comm, timer, pcout, &state, c.directory);
    return state;
  }

  template <int dim>
  void
  Simulator<dim>::open_outputs()
  {
    fields = std::make_unique<FieldWriter<dim>>(prm.output_directory,
                                                prm.field_format,
                                                flow->domain.scaling());
    particle_output
      = std::make_unique<ParticleWriter<dim>>(prm.output_directory, comm);
    std::vector<std::string> columns = {"time"};
    for (const auto &n : flow->diagnostics.names())
      columns.push_back(n);
    with_particles = flow->coupling != nullptr;
    if (with_particles)
      columns.push_back("n_particles");
    if (with_particles && prm.energy_diagnostics)
      columns.push_back("particle_kinetic_energy");
    const std::string series_file = prm.output_directory + "/time_series.csv";
    const std::string particles_file = prm.output_directory + "/particles.csv";
    if (resumed)
    {
      fields->load_state(*resumed);
      particle_output->load_state(*resumed);
      const auto series_bytes    = resumed->get<std::uint64_t>();
      const auto particles_bytes = resumed->get<std::uint64_t>();
      series                     = std::make_unique<CsvWriter>(series_file,
                                           columns.size(),
                                           comm,
                                           series_bytes);
      if (with_particles && root)
        reopen_at(particles_csv, particles_file, particles_bytes);
    }
    else
    {
      series = std::make_unique<CsvWriter>(series_file, columns, comm);
      if (with_particles && root)
        particles_csv.open(particles_file);
    }
  }

  template <int dim>
  void
  Simulator<dim>::record(const double time_si)
  {
    TimerOutput::Scope t(timer, "diagnostics");
    last                    = flow->diagnostics.evaluate();
    std::vector<double> row = {time_si};
    for (const double v : simulator::values_of(last))
      row.push_back(v);
    if (with_particles)
    {
      row.push_back(flow->coupling->particles().particles().size());
      if (prm.energy_diagnostics)
        row.push_back(flow->coupling->kinetic_energy());
      if (root)
        flow->coupling->write_particles(particles_csv, time_si, time_si == 0);
    }
    series->write_row(row);
  }

  template <int dim>
  void
  Simulator<dim>::write_fields(const double time_si)
  {
    TimerOutput::Scope t(timer, "field output");
    if (with_particles)
      fields->write(flow->solver,
                    time_si,
                    {{"particle_fraction", flow->coupling->cell_fraction()}});
    else
      fields->write(flow->solver, time_si);
    if (with_particles && prm.field_format != "none")
      particle_output->write(flow->coupling->particles(), time_si);
  }

  template <int dim>
  void
  Simulator<dim>::write_checkpoint(const unsigned int step,
                                   const bool         continue_after)
  {
    {
      TimerOutput::Scope t(timer, "checkpoint (write)");
      const std::string  directory = store.begin(step);
      BinaryOut          state;
      flow->save(directory, state);
      fields->save_state(state);
      particle_output->save_state(state);
      state.put(series->size());
      state.put<std::uint64_t>(
        particles_csv.is_open() ? std::uint64_t(particles_csv.tellp()) : 0);
      store.commit(step, state, prm.scene_fingerprint);
    }
    if (continue_after)
      restore(*store.newest());
  }

  template <int dim>
  void
  Simulator<dim>::run_steady()
  {
    if (flow->coupling)
      flow->coupling->release();
    flow->solve_steady();
    record(0);
    write_fields(0);
  }

  template <int dim>
  void
  Simulator<dim>::run_unsteady(const unsigned int first_step)
  {
    if (!resumed)
    {
      flow->start_unsteady();
      record(0);
      write_fields(0);
    }
    // flow->clock, not a reference to it: a checkpoint replaces the
    // flow run (write_checkpoint() restores from what it wrote).
    const bool   fixed = !flow->clock.variable();
    ProgressLine progress(prm.progress, root, first_step);
    while (!flow->clock.finished())
    {
      flow->advance();
      const Clock       &clock     = flow->clock;
      const unsigned int step      = clock.step_number();
      const double       t_si      = clock.time();
      const bool         last_step = clock.finished();
      if (step % prm.time_series_interval == 0 || last_step)
        record(t_si);
      if ((prm.field_interval > 0 && step % prm.field_interval == 0)
          || last_step)
        write_fields(t_si);
      if (prm.checkpoint_interval > 0 && step % prm.checkpoint_interval == 0)
        write_checkpoint(step, !last_step);
      if (fixed)
        progress.update(step, flow->clock.n_fixed_steps(), t_si);
      else
        progress.update_by_time(step, t_si, prm.end_time);
    }
    // A run resumed from its last step has nothing left to do: its
    // final values are those of the checkpoint's state.
    if (last.empty())
      last = flow->diagnostics.evaluate();
  }

  template <int dim>
  void
  Simulator<dim>::finish()
  {
    pcout << "  final values (SI):";
    for (const auto &[name, value] : last)
      pcout << "  " << name << " = " << std::setprecision(10) << value;
    pcout << std::endl;
    timer.print_summary();
    write_summary(prm,
                  parameter_file,
                  *flow,
                  timer_text.str(),
                  wall.wall_time(),
                  comm,
                  last,
                  flow->state_checksum());
    pcout << "  output in " << prm.output_directory << "/ (wall time "
          << std::setprecision(3) << wall.wall_time() << " s)" << std::endl;
  }

  template <int dim>
  Simulator<dim>::~Simulator() = default;

  template class Simulator<2>;
  template class Simulator<3>;

  template <int dim>
  void
  run_simulation(const Parameters  &prm,
                 const std::string &parameter_file,
                 MPI_Comm           comm)
  {
    Simulator<dim>(prm, parameter_file, comm).run();
  }

  template void
  run_simulation<2>(const Parameters &, const std::string &, MPI_Comm);
  template void
  run_simulation<3>(const Parameters &, const std::string &, MPI_Comm);
} // namespace permeate
