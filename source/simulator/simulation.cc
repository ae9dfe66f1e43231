// The run modes; see include/permeate/simulator/simulation.h.
#include <permeate/coupling/particle_coupling.h>
#include <permeate/coupling/refinement_band.h>
#include <permeate/fluid/navier_stokes.h>
#include <permeate/io/checkpoint.h>
#include <permeate/io/output.h>
#include <permeate/postprocess/flow_diagnostics.h>
#include <permeate/reference/body_fitted_particle.h>
#include <permeate/simulator/simulation.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/convergence_table.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <unistd.h>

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

    private:
      bool                                  enabled;
      unsigned int                          first_step;
      std::chrono::steady_clock::time_point start, last;
    };

    std::vector<double>
    values_of(const NamedValues &v)
    {
      std::vector<double> r;
      for (const auto &p : v)
        r.push_back(p.second);
      return r;
    }

    /// What the mesh must know of the scene's immersed particles: a static
    /// fine region around the initial ones (unless the band moves).
    MeshParticles
    mesh_particles(const Parameters &prm)
    {
      MeshParticles m;
      m.diameter = prm.particles.dem.material.particle_diameter;
      for (const auto &q : prm.particles.initial)
        m.initial.push_back({{q[0], q[1]}});
      return m;
    }

    /// The part of the scene the body-fitted reference reads.
    BodyFittedScene
    body_fitted_scene(const Parameters &prm)
    {
      BodyFittedScene s;
      static_cast<GeometryParameters &>(s) = prm;
      static_cast<FluidParameters &>(s)    = prm;
      static_cast<OutputParameters &>(s)   = prm;
      s.body_fitted                        = prm.body_fitted;
      s.particle_diameter = prm.particles.dem.material.particle_diameter;
      return s;
    }

    /// The state of one run: mesh, solver, diagnostics, outputs.
    template <int dim>
    class FlowRun
    {
    public:
      /// A run from the scene's initial state or, with @p checkpoint, from
      /// the state stream of a checkpoint in @p checkpoint_directory
      /// (io/checkpoint.h): the static mesh, particles and band are built
      /// as for a fresh run, then the checkpoint's mesh, solution, DEM,
      /// coupling and band state replace theirs.
      FlowRun(const Parameters   &prm,
              MPI_Comm            comm,
              TimerOutput        &timer,
              ConditionalOStream &pcout,
              BinaryIn           *checkpoint           = nullptr,
              const std::string  &checkpoint_directory = "")
          : prm(prm)
          , comm(comm)
          , pcout(pcout)
          , domain(prm, choose_scaling(prm, prm), mesh_particles(prm))
          , solver(prm, domain, comm, timer, pcout)
          , diagnostics(prm, domain, solver)
      {
        solver.setup(prm.global_refinements);
        // Particle code exists only when the scene has particles.
        if (prm.particles.active())
        {
          coupling = std::make_unique<ParticleCoupling<dim>>(prm.particles,
                                                             domain,
                                                             solver,
                                                             timer);
          if (prm.particle_band)
            band = std::make_unique<ParticleRefinementBand<dim>>(prm,
                                                                 domain,
                                                                 solver);
        }
        if (checkpoint)
        {
          TimerOutput::Scope t(timer, "checkpoint (read)");
          solver.load_checkpoint(
            CheckpointStore::mesh_file(checkpoint_directory), *checkpoint);
          if (coupling)
            coupling->load_state(*checkpoint);
          if (band)
            band->load_state(*checkpoint);
        }
        else if (band && band->update(coupling->particles(), true))
          coupling->update_geometry(true);
      }

      /// The run's state into a checkpoint: mesh and solution files in
      /// @p directory, the rest into @p state (read back by the
      /// constructor, in this order).
      void
      save(const std::string &directory, BinaryOut &state) const
      {
        solver.save_checkpoint(CheckpointStore::mesh_file(directory), state);
        if (coupling)
          coupling->save_state(state);
        if (band)
          band->save_state(state);
      }

      /// A hash of the exact state (the solution's locally owned values,
      /// rank by rank, and every particle's position, velocity and spin):
      /// equal for two runs on the same ranks only if they are bit for bit
      /// the same.
      std::uint64_t
      state_checksum() const
      {
        std::uint64_t h = fnv1a(nullptr, 0);
        for (unsigned int b = 0; b < 2; ++b)
          for (auto v = solver.get_solution().block(b).begin();
               v != solver.get_solution().block(b).end();
               ++v)
            h = fnv1a(&*v, sizeof(double), h);
        const auto all = Utilities::MPI::all_gather(comm, h);
        BinaryOut  bytes;
        for (const auto x : all)
          bytes.put(x);
        if (coupling)
          for (const auto &p : coupling->particles().particles())
          {
            bytes.put(p.id);
            bytes.put_doubles(p.position.data(), p.position.size());
            bytes.put_doubles(p.velocity.data(), p.velocity.size());
            bytes.put_doubles(p.angular_velocity.data(),
                              p.angular_velocity.size());
          }
        return fnv1a(bytes.bytes().data(), bytes.bytes().size());
      }

      /// Steady solve, with adaptive refinement cycles if asked for.
      void
      solve_steady()
      {
        for (unsigned int cycle = 0; cycle <= prm.adaptive_cycles; ++cycle)
        {
          if (cycle > 0)
          {
            solver.refine_adaptively();
            if (coupling)
              coupling->update_geometry(true);
          }
          const unsigned int it = solver.solve_steady();
          if (coupling)
            coupling->correct(); // the particles' forces of this flow
          pcout << "  steady solve"
                << (prm.adaptive_cycles
                      ? " (cycle " + std::to_string(cycle) + ")"
                      : std::string())
                << ": " << solver.description() << ", " << it
                << " Newton iterations" << std::endl;
        }
      }

      /// The initial state of the time stepping: the steady flow (or rest),
      /// with the particles (if any) moving at their initial velocities;
      /// then they are free.
      void
      start_unsteady(const double dt_si)
      {
        if (prm.start_from_steady_state)
          solve_steady();
        if (coupling)
        {
          if (prm.start_from_steady_state)
            coupling->correct();
          coupling->release();
        }
        solver.start_time_stepping(0, dt_si / domain.scaling().time());
      }

      /// Time stepping to the end time (the convergence study in Δt).
      void
      run_unsteady(const double dt_si)
      {
        start_unsteady(dt_si);
        const unsigned int n_steps
          = static_cast<unsigned int>(std::llround(prm.end_time / dt_si));
        for (unsigned int step = 1; step <= n_steps; ++step)
          advance(dt_si);
      }

      /// One step of the coupled problem (include/permeate/coupling/
      /// particle_coupling.h): the particles move (DEM, with the last
      /// hydrodynamic forces), the mesh follows them, the flow is solved on
      /// the fluid domain with the particles' rigid motion and momentum
      /// balance in the same system, and the particles take their new
      /// velocities and forces from it.
      void
      advance(const double dt_si)
      {
        if (coupling)
          coupling->predict_positions(dt_si);
        const bool remeshed = band && band->update(coupling->particles());
        if (coupling)
          coupling->update_geometry(remeshed);
        solver.advance();
        if (coupling)
          coupling->correct();
      }

      const Parameters                            &prm;
      MPI_Comm                                     comm;
      ConditionalOStream                          &pcout;
      Domain<dim>                                  domain;
      NavierStokesSolver<dim>                      solver;
      FlowDiagnostics<dim>                         diagnostics;
      std::unique_ptr<ParticleCoupling<dim>>       coupling;
      std::unique_ptr<ParticleRefinementBand<dim>> band; // moving band only
    };

    template <int dim>
    std::string
    particle_summary(const FlowRun<dim> &run)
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
        << run.prm.particles.ghost_penalty_pressure << ")\n  DEM force models:";
      for (const auto &n : ps.active_model_names())
        s << " " << n;
      if (ps.active_model_names().empty())
        s << " none";
      const auto &sub = ps.substep_info();
      s << "\n  DEM sub-steps: " << sub.justification << "\n";
      // The largest overlap of any contact at any DEM sub-step (the
      // particles.csv rows only sample the ends of the fluid steps).
      s << "  DEM max overlap: " << ps.max_overlap_fraction()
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
      s << "  force budget (largest magnitude over the run, N/m):\n";
      for (const auto &[name, value] : run.coupling->force_budget())
        s << "    " << name << ": " << value << "\n";
      return s.str();
    }

    template <int dim>
    void
    write_summary(const Parameters   &prm,
                  const std::string  &parameter_file,
                  const FlowRun<dim> &run,
                  const std::string  &timer_text,
                  const double        wall_time,
                  MPI_Comm            comm,
                  const NamedValues  &final_values,
                  const std::uint64_t checksum)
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
        << "dimension:        " << dim << "\n"
        << "MPI ranks:        " << Utilities::MPI::n_mpi_processes(comm) << "\n"
        << "Reynolds number:  " << sc.reynolds_number() << " (reference length "
        << sc.length << " m, velocity " << sc.velocity << " m/s)\n"
        << "effects active:\n"
        << "  fluid: Navier-Stokes, convection " << to_string(prm.convection)
        << (prm.grad_div > 0 ? ", grad-div " + std::to_string(prm.grad_div)
                             : std::string())
        << "\n"
        << "  manufactured solution: " << prm.manufactured_solution << "\n"
        << particle_summary(run)
        << "mesh and solver:  " << run.solver.description() << "\n"
        << "work:             " << st.nonlinear_solves << " nonlinear solves, "
        << st.nonlinear_iterations << " Newton iterations, " << st.linear_solves
        << " linear solves, " << st.linear_iterations << " Krylov iterations, "
        << st.matrix_assemblies << " matrix assemblies, "
        << st.preconditioner_builds << " factorisations/preconditioner builds\n"
        << "wall time:        " << wall_time << " s\n"
        << "state checksum:   " << std::hex << checksum << std::dec
        << " (the final solution and particles; equal only "
        << "for bit-identical runs on the same number of ranks)\n"
        << "final values (SI):\n";
      for (const auto &[name, value] : final_values)
        s << "  " << name << " = " << std::setprecision(12) << value << "\n";
      s << "\n" << timer_text;
    }

    template <int dim>
    void
    run_convergence_study(const Parameters   &prm,
                          MPI_Comm            comm,
                          TimerOutput        &timer,
                          ConditionalOStream &pcout)
    {
      struct Level
      {
        unsigned int       level;
        unsigned long long cells, dofs;
        double             wall_time, resolution;
        NamedValues        values;
      };
      std::vector<Level> levels;
      for (unsigned int l = prm.convergence_first; l <= prm.convergence_last;
           ++l)
      {
        Parameters p     = prm;
        double     dt_si = prm.time_step;
        switch (prm.convergence_parameter)
        {
          case ConvergenceParameter::refinement:
            p.global_refinements = l;
            break;
          case ConvergenceParameter::degree:
            p.pressure_degree = l;
            break;
          case ConvergenceParameter::time_step:
            dt_si = prm.time_step / std::pow(2., l);
            break;
        }
        Timer wall;
        wall.start();
        Level lv;
        if (!prm.body_fitted.positions.empty())
        {
          // The body-fitted particle (reference/body_fitted_particle.h).
          const BodyFittedResult r = solve_body_fitted_particle<dim>(
            body_fitted_scene(p), comm, timer, pcout);
          lv.values = r.values();
          lv.cells  = r.cells;
          lv.dofs   = r.dofs;
        }
        else
        {
          FlowRun<dim> run(p, comm, timer, pcout);
          if (prm.convergence_parameter == ConvergenceParameter::time_step)
            run.run_unsteady(dt_si);
          else
            run.solve_steady();
          lv.values = run.diagnostics.evaluate();
          lv.cells  = run.solver.get_triangulation().n_global_active_cells();
          const auto nd = run.solver.n_dofs();
          lv.dofs       = nd[0] + nd[1];
        }
        lv.wall_time = wall.wall_time();
        lv.level     = l;
        lv.resolution
          = prm.convergence_parameter == ConvergenceParameter::time_step
              ? dt_si
              : std::pow(static_cast<double>(lv.cells), -1. / dim);
        levels.push_back(lv);
        pcout << "  level " << l << ": " << lv.cells << " cells, " << lv.dofs
              << " DOFs, " << lv.wall_time << " s" << std::endl;
      }

      // Errors against the reference values, or else the finest level;
      // observed order from successive levels, in terms of the time step or
      // the mesh size h ~ cells^(-1/dim).
      const auto              &names = levels.back().values;
      ConvergenceTable         table;
      std::vector<std::string> header = {"level", "cells", "dofs", "wall_time"};
      for (const auto &[name, v] : names)
      {
        header.push_back(name);
        header.push_back(name + "_error");
        header.push_back(name + "_order");
      }
      CsvWriter csv(prm.output_directory + "/convergence.csv", header, comm);
      std::vector<double> previous_error(names.size(), 0);
      for (std::size_t i = 0; i < levels.size(); ++i)
      {
        const Level        &lv = levels[i];
        std::vector<double> row
          = {double(lv.level), double(lv.cells), double(lv.dofs), lv.wall_time};
        table.add_value("level", lv.level);
        table.add_value("cells", lv.cells);
        table.add_value("dofs", lv.dofs);
        for (std::size_t q = 0; q < names.size(); ++q)
        {
          const std::string &name  = names[q].first;
          const double       value = lv.values[q].second;
          const bool is_error      = name.find("_error") != std::string::npos;
          const auto ref           = prm.reference_values.find(name);
          double     error;
          if (is_error)
            error = value;
          else if (ref != prm.reference_values.end())
            error = std::abs(value - ref->second)
                    / (ref->second != 0 ? std::abs(ref->second) : 1.);
          else
            error
              = std::abs(value - levels.back().values[q].second)
                / std::max(std::abs(levels.back().values[q].second), 1e-300);
          double order = std::numeric_limits<double>::quiet_NaN();
          if (i > 0 && previous_error[q] > 0 && error > 0)
            order = std::log(previous_error[q] / error)
                    / std::log(levels[i - 1].resolution / lv.resolution);
          previous_error[q] = error;
          row.push_back(value);
          row.push_back(error);
          row.push_back(order);
          table.add_value(name, value);
          table.set_scientific(name, true);
          table.set_precision(name, 8);
          if (!is_error)
          {
            table.add_value(name + " err", error);
            table.set_scientific(name + " err", true);
            table.set_precision(name + " err", 2);
          }
          table.add_value(name + " order", order);
          table.set_precision(name + " order", 2);
        }
        table.add_value("wall time [s]", lv.wall_time);
        table.set_precision("wall time [s]", 3);
        csv.write_row(row);
      }
      if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::cout << "\nConvergence study (errors relative to the reference "
                     "value where given, else to the finest level):\n";
        table.write_text(std::cout,
                         TableHandler::TextOutputFormat::org_mode_table);
      }
    }
  } // namespace

  template <int dim>
  void
  run_simulation(const Parameters  &prm,
                 const std::string &parameter_file,
                 MPI_Comm           comm)
  {
    const bool         root = Utilities::MPI::this_mpi_process(comm) == 0;
    ConditionalOStream pcout(std::cout, root);
    Timer              wall;
    wall.start();

    // All input has been checked: only now does the output directory appear.
    if (root)
      std::filesystem::create_directories(prm.output_directory);
    MPI_Barrier(comm);

    std::ostringstream timer_text;
    ConditionalOStream timer_stream(timer_text, root);
    // The timer is local to each rank (MPI_COMM_SELF): its sections then
    // never synchronise the ranks, so an error on one rank cannot hang the
    // others in a timer, and its destructor stays silent when an exception
    // ends the run (rank 0's times are reported).
    TimerOutput timer(MPI_COMM_SELF,
                      timer_stream,
                      TimerOutput::never,
                      TimerOutput::wall_times);

    pcout << "permeate: " << to_string(prm.run_mode) << " run of "
          << parameter_file << " on " << Utilities::MPI::n_mpi_processes(comm)
          << " MPI rank(s)" << std::endl;

    if (prm.run_mode == RunMode::convergence_study)
    {
      run_convergence_study<dim>(prm, comm, timer, pcout);
      timer.print_summary();
      if (root)
      {
        std::ofstream s(prm.output_directory + "/run_summary.txt");
        s << "permeate convergence study of " << parameter_file << "\n"
          << "MPI ranks: " << Utilities::MPI::n_mpi_processes(comm)
          << "\nwall time: " << wall.wall_time() << " s\n\n"
          << timer_text.str();
      }
      return;
    }

    if (prm.run_mode == RunMode::body_fitted_particle)
    {
      run_body_fitted_particle<dim>(
        body_fitted_scene(prm), parameter_file, comm, timer, pcout);
      timer.print_summary();
      if (root)
      {
        std::ofstream s(prm.output_directory + "/run_summary.txt");
        s << "permeate body-fitted particle run of " << parameter_file
          << "\nMPI ranks: " << Utilities::MPI::n_mpi_processes(comm)
          << "\nwall time: " << wall.wall_time() << " s\n\n"
          << timer_text.str();
      }
      return;
    }

    // The run, fresh or from the newest checkpoint (Simulation control/
    // Resume); the writers then continue their files where it was written.
    const CheckpointStore         store(prm.output_directory, comm);
    std::unique_ptr<FlowRun<dim>> run;
    const auto from_checkpoint = [&](const CheckpointStore::Checkpoint &c)
    {
      BinaryIn state = store.read_state(c, prm.scene_fingerprint);
      run.reset(); // the old mesh and matrices go first
      run = std::make_unique<FlowRun<dim>>(
        prm, comm, timer, pcout, &state, c.directory);
      return state;
    };
    std::optional<BinaryIn> resumed;
    unsigned int            first_step = 1;
    if (prm.resume)
    {
      const CheckpointStore::Checkpoint c = *store.newest();
      resumed.emplace(from_checkpoint(c));
      first_step = c.step + 1;
      pcout << "  resumed from " << c.directory << " (after step " << c.step
            << ")" << std::endl;
    }
    else
      run = std::make_unique<FlowRun<dim>>(prm, comm, timer, pcout);

    const Scaling            sc = run->domain.scaling();
    FieldWriter<dim>         fields(prm.output_directory, prm.field_format, sc);
    ParticleWriter<dim>      particle_output(prm.output_directory, comm);
    std::vector<std::string> columns = {"time"};
    for (const auto &n : run->diagnostics.names())
      columns.push_back(n);
    const bool with_particles = run->coupling != nullptr;
    if (with_particles)
      columns.push_back("n_particles");
    if (with_particles && prm.energy_diagnostics)
      columns.push_back("particle_kinetic_energy");
    const std::string series_file = prm.output_directory + "/time_series.csv";
    const std::string particles_file = prm.output_directory + "/particles.csv";
    std::ofstream     particles_csv;
    std::unique_ptr<CsvWriter> series;
    if (resumed)
    {
      fields.load_state(*resumed);
      particle_output.load_state(*resumed);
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

    NamedValues last;
    const auto  record = [&](const double time_si)
    {
      TimerOutput::Scope t(timer, "diagnostics");
      last                    = run->diagnostics.evaluate();
      std::vector<double> row = {time_si};
      for (const double v : values_of(last))
        row.push_back(v);
      if (with_particles)
      {
        row.push_back(run->coupling->particles().particles().size());
        if (prm.energy_diagnostics)
          row.push_back(run->coupling->kinetic_energy());
        if (root)
          run->coupling->write_particles(particles_csv, time_si, time_si == 0);
      }
      series->write_row(row);
    };
    const auto write_fields = [&](const double time_si)
    {
      TimerOutput::Scope t(timer, "field output");
      if (with_particles)
        fields.write(run->solver,
                     time_si,
                     {{"particle_fraction", run->coupling->cell_fraction()}});
      else
        fields.write(run->solver, time_si);
      if (with_particles && prm.field_format != "none")
        particle_output.write(run->coupling->particles(), time_si);
    };
    // A checkpoint after @p step; the run then continues from it exactly as
    // a resumed run does (rebuilt from the files just written), so that
    // the two are the same bit for bit: the mesh's internal cell order and
    // the solver's reused factorisations would otherwise differ.
    const auto write_checkpoint
      = [&](const unsigned int step, const bool continue_after)
    {
      {
        TimerOutput::Scope t(timer, "checkpoint (write)");
        const std::string  directory = store.begin(step);
        BinaryOut          state;
        run->save(directory, state);
        fields.save_state(state);
        particle_output.save_state(state);
        state.put(series->size());
        state.put<std::uint64_t>(
          particles_csv.is_open() ? std::uint64_t(particles_csv.tellp()) : 0);
        store.commit(step, state, prm.scene_fingerprint);
      }
      if (continue_after)
        from_checkpoint(*store.newest());
    };

    if (prm.run_mode == RunMode::steady)
    {
      // A steady particle scene: held particles stay, prescribed ones move
      // at their given velocity, free ones are force- and torque-free (the
      // quasi-steady state at their positions).
      if (run->coupling)
        run->coupling->release();
      run->solve_steady();
      record(0);
      write_fields(0);
    }
    else
    {
      // One time step: the coupled step, the time series and fields at
      // their intervals, a checkpoint at its interval.
      const double dt_si = prm.time_step;
      if (!resumed)
      {
        run->start_unsteady(dt_si);
        record(0);
        write_fields(0);
      }
      const unsigned int n_steps
        = static_cast<unsigned int>(std::llround(prm.end_time / dt_si));
      ProgressLine progress(prm.progress, root, first_step);
      for (unsigned int step = first_step; step <= n_steps; ++step)
      {
        run->advance(dt_si);
        const double t_si = run->solver.get_time() * sc.time();
        if (step % prm.time_series_interval == 0 || step == n_steps)
          record(t_si);
        if ((prm.field_interval > 0 && step % prm.field_interval == 0)
            || step == n_steps)
          write_fields(t_si);
        if (prm.checkpoint_interval > 0 && step % prm.checkpoint_interval == 0)
          write_checkpoint(step, step < n_steps);
        progress.update(step, n_steps, t_si);
      }
      // A run resumed from its last step has nothing left to do: its
      // final values are those of the checkpoint's state.
      if (last.empty())
        last = run->diagnostics.evaluate();
    }

    pcout << "  final values (SI):";
    for (const auto &[name, value] : last)
      pcout << "  " << name << " = " << std::setprecision(10) << value;
    pcout << std::endl;
    timer.print_summary();
    write_summary(prm,
                  parameter_file,
                  *run,
                  timer_text.str(),
                  wall.wall_time(),
                  comm,
                  last,
                  run->state_checksum());
    pcout << "  output in " << prm.output_directory << "/ (wall time "
          << std::setprecision(3) << wall.wall_time() << " s)" << std::endl;
  }

  template void
  run_simulation<2>(const Parameters &, const std::string &, MPI_Comm);
} // namespace permeate
