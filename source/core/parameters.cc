// Declaration, parsing and validation of the scene parameters (SI units).
#include <permeate/core/binary_stream.h>
#include <permeate/core/parameters.h>
#include <permeate/dem/particle_system.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace permeate
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Map;
  using dealii::Patterns::Selection;

  namespace
  {
    [[noreturn]] void
    fail(const std::string &entry, const std::string &what)
    {
      throw InputError("invalid value of `" + entry + "': " + what);
    }

    std::string
    num(const double v)
    {
      std::ostringstream s;
      s << std::setprecision(10) << v;
      return s.str();
    }

    /// Refuses @p v unless it is finite and in the interval from @p lo to
    /// @p hi (open or closed ends), naming the entry and the allowed range.
    void
    require_range(const std::string &entry,
                  const double       v,
                  const double       lo,
                  const double       hi,
                  const std::string &unit,
                  const bool         lo_open = false,
                  const bool         hi_open = false,
                  const std::string &why     = "")
    {
      const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo)
                      && (hi_open ? v < hi : v <= hi);
      if (!ok)
        fail(entry,
             num(v) + " is out of range; allowed range " + (lo_open ? "(" : "[")
               + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]")
               + (unit.empty() ? "" : " " + unit) + (why.empty() ? "" : why));
    }

    /// A particle of the initial list, the initial file or the feed, for the
    /// common checks (SI).
    struct Candidate
    {
      double      x, y, vx, vy, r, density;
      std::string entry; ///< the entry it comes from
      std::string label; ///< e.g. "particle 2 (x, y) = ..."
    };

    std::string
    describe(const Candidate &c)
    {
      std::ostringstream s;
      s << std::setprecision(10) << c.label << " at (" << c.x << ", " << c.y
        << ") m with diameter " << 2 * c.r << " m";
      return s.str();
    }

    /// Relative tolerance (of the diameter) of the wall and overlap checks:
    /// a particle exactly touching a wall or another particle is accepted.
    constexpr double contact_tolerance = 1e-9;
    /// The scene's fingerprint: a hash of every entry's value (deal.II's
    /// short PRM listing), leaving out the entries a resumed run may
    /// change.
    std::string
    fingerprint(ParameterHandler &prm)
    {
      std::ostringstream listing;
      prm.print_parameters(listing, ParameterHandler::ShortPRM);
      std::istringstream lines(listing.str());
      std::string        line, kept;
      while (std::getline(lines, line))
      {
        std::istringstream words(line);
        std::string        set, name;
        words >> set;
        std::getline(words, name, '=');
        while (!name.empty() && name.front() == ' ')
          name.erase(0, 1);
        while (!name.empty() && name.back() == ' ')
          name.pop_back();
        if (set == "set"
            && (name == "Resume" || name == "Checkpoint interval"
                || name == "Progress" || name == "End time"
                || name == "Output directory"))
          continue;
        kept += line + "\n";
      }
      std::ostringstream hex;
      hex << std::hex << fnv1a(kept.data(), kept.size());
      return hex.str();
    }
  } // namespace

  std::string
  to_string(ConvectionTreatment c)
  {
    switch (c)
    {
      case ConvectionTreatment::implicit:
        return "implicit";
      case ConvectionTreatment::semi_implicit:
        return "semi-implicit";
      case ConvectionTreatment::explicit_:
        return "explicit";
      case ConvectionTreatment::off:
        return "off";
    }
    return "?";
  }

  std::string
  to_string(GeometryType g)
  {
    switch (g)
    {
      case GeometryType::membrane_pore:
        return "membrane pore";
      case GeometryType::channel:
        return "channel";
      case GeometryType::cylinder_in_channel:
        return "cylinder in channel";
    }
    return "?";
  }

  std::string
  to_string(RunMode m)
  {
    switch (m)
    {
      case RunMode::steady:
        return "steady";
      case RunMode::unsteady:
        return "unsteady";
      case RunMode::convergence_study:
        return "convergence study";
      case RunMode::body_fitted_particle:
        return "body-fitted particle";
    }
    return "?";
  }

  void
  Parameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Dimension",
                      "2",
                      Integer(2, 3),
                      "Space dimension of the scene. Allowed: 2 (3 is "
                      "reserved for the 3D extension and refused for now).");

    prm.enter_subsection("Simulation control");
    {
      prm.declare_entry("Run mode",
                        "steady",
                        Selection("steady|unsteady|convergence study|"
                                  "body-fitted particle"),
                        "steady: one steady (Newton) solve of the flow. "
                        "unsteady: time stepping from the initial condition "
                        "to the end time. convergence study: the steady "
                        "problem (or the unsteady one, when the study varies "
                        "the time step) at successive resolutions, written "
                        "to convergence.csv with DOFs and wall time. "
                        "body-fitted particle: one disk cut out of a gmsh "
                        "mesh at each of Body-fitted particle/Positions, "
                        "steady solve, body_fitted.csv.");
      prm.declare_entry("Output directory",
                        "output",
                        Anything(),
                        "Directory for time_series.csv, fields and "
                        "run_summary.txt. Created at start (after all input "
                        "is checked); the files an earlier run of permeate "
                        "wrote there (time_series.csv, particles.csv, "
                        "run_summary.txt, convergence.csv, body_fitted.csv, "
                        "solution.pvd/.xdmf, solution_*.vtu/.pvtu, "
                        "particles.pvd, particles_*.vtu, checkpoint-*/, "
                        "solution-*.h5, particle_mesh.*) are removed first; "
                        "other files are left alone.");
      prm.declare_entry("Progress",
                        "auto",
                        Selection("auto|on|off"),
                        "Progress line (step, simulated time, ETA) on the "
                        "terminal. auto: only when standard output is a "
                        "terminal.");
      prm.declare_entry(
        "Checkpoint interval",
        "0",
        Integer(0),
        "Unsteady runs: write a checkpoint every this many time steps "
        "(0: never), into Output directory/checkpoint-<step>/ (the mesh "
        "with the solution and its BDF history, the DEM and coupling "
        "state, the feed's random state, the output files' positions); "
        "the newest two are kept. The run continues from each checkpoint "
        "as a resumed run would, so that a resumed run is bit for bit the "
        "uninterrupted one (doc/reliability.md).");
      prm.declare_entry(
        "Resume",
        "false",
        Bool(),
        "Continue an unsteady run from the newest complete checkpoint in "
        "the output directory, appending to its time_series.csv and "
        "particles.csv; any number of MPI ranks. Only Resume, Checkpoint "
        "interval, Progress and Time stepping/End time may differ from the "
        "run that wrote it (and the Output directory, so a run can be "
        "copied).");
    }
    prm.leave_subsection();

    prm.enter_subsection("Physical properties");
    {
      prm.declare_entry(
        "Fluid density",
        "1000",
        Double(0),
        "Fluid density rho [kg/m^3], in [1e-6, 1e9]. Water: 1000.");
      prm.declare_entry("Kinematic viscosity",
                        "1e-6",
                        Double(0),
                        "Kinematic viscosity nu [m^2/s], in [1e-12, 1e6], "
                        "and the Reynolds number U L / nu of the reference "
                        "scales in [1e-9, 1e6]. Water at 20 C: 1e-6.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Geometry");
    {
      prm.declare_entry(
        "Type",
        "membrane pore",
        Selection("membrane pore|channel|cylinder in channel"),
        "membrane pore: channel [0,L]x[0,H] with a membrane of a given "
        "thickness across it, pierced by a straight slit pore (Ishigami "
        "et al. 2013, Fig. 2). channel: plain channel [0,L]x[0,H]. "
        "cylinder in channel: the DFG benchmark geometry of Schaefer & "
        "Turek 1996 ([0,2.2]x[0,0.41] m, cylinder of radius 0.05 m at "
        "(0.2,0.2)); Length and Height are ignored.");
      prm.declare_entry("Length",
                        "21e-6",
                        Double(0),
                        "Streamwise length L of the domain [m], > 0, within a "
                        "factor 1e6 of the reference length. Paper: "
                        "21 d = 21 um.");
      prm.declare_entry("Height",
                        "6e-6",
                        Double(0),
                        "Lateral height H of the domain [m], > 0, within a "
                        "factor 1e6 of the reference length. Paper: "
                        "6 d = 6 um.");
      prm.declare_entry("Lateral boundary",
                        "slip",
                        Selection("slip|no-slip|periodic"),
                        "Condition on the lateral sides y = 0 and y = H: "
                        "slip (symmetry: no normal flow, no shear stress), "
                        "no-slip (walls), or periodic (a membrane of many "
                        "pores).");
      prm.declare_entry("Reference length",
                        "0",
                        Double(0),
                        "Length scale [m] of the internal non-dimensional "
                        "problem; 0 or within a factor 1e6 of the domain size. "
                        "0 chooses it from the geometry (pore "
                        "scene: 1 um, channel: the height, DFG: 1 m).");
      prm.enter_subsection("Membrane");
      {
        prm.declare_entry("Position",
                          "10.5e-6",
                          Double(),
                          "Streamwise position of the membrane's centre "
                          "plane [m]; the membrane must lie inside (0, L). "
                          "Paper: the middle of the domain.");
        prm.declare_entry("Thickness",
                          "10e-6",
                          Double(0),
                          "Membrane thickness [m], > 0. Paper: 10 um.");
        prm.declare_entry("Pore width",
                          "2e-6",
                          Double(0),
                          "Width D of the slit pore [m], > 0 and the pore "
                          "must fit inside (0, H). Paper: 2, 3, 5 um.");
        prm.declare_entry("Pore centre",
                          "3e-6",
                          Double(),
                          "Lateral position of the pore's centre line [m]. "
                          "Paper: H/2.");
      }
      prm.leave_subsection();
    }
    prm.leave_subsection();

    prm.enter_subsection("Mesh");
    {
      prm.declare_entry(
        "Coarse cell size",
        "0",
        Double(0),
        "Target edge length [m] of the coarse mesh before "
        "refinement; 0 or in (0, domain size], at most 4000 "
        "coarse cells along the domain. 0: automatic (half the pore "
        "width; a quarter of the height for a channel).");
      prm.declare_entry("Global refinements",
                        "2",
                        Integer(0, 12),
                        "Uniform refinements of the coarse mesh, 0..12.");
      prm.declare_entry("Corner refinements",
                        "3",
                        Integer(0, 20),
                        "Graded refinements toward the four pore corners, "
                        "0..20: refinement i refines the cells within "
                        "radius R/2^i of a corner.");
      prm.declare_entry("Corner refinement radius",
                        "1e-6",
                        Double(0),
                        "Radius R [m] of the outermost corner-refinement "
                        "disk, in (0, domain size].");
      prm.declare_entry("Pore refinements",
                        "1",
                        Integer(0, 10),
                        "Extra uniform refinements, 0..10, of the cells in "
                        "the pore and within the margin of its inlet and "
                        "outlet planes.");
      prm.declare_entry("Pore refinement margin",
                        "1e-6",
                        Double(0),
                        "Distance [m] upstream of the pore inlet and "
                        "downstream of its outlet included in the pore "
                        "refinement, in [0, domain size].");
      prm.declare_entry("Obstacle refinements",
                        "0",
                        Integer(0, 10),
                        "Cylinder scene: extra refinements, 0..10, of the "
                        "cells within one diameter of the cylinder.");
      prm.declare_entry("Particle refinements",
                        "0",
                        Integer(0, 10),
                        "Extra refinements, 0..10, of the cells within the "
                        "margin below of the particles: of the initial "
                        "particles (a static fine region, e.g. around a "
                        "fixed particle) or of every particle as it moves "
                        "(Particle refinement region).");
      prm.declare_entry("Particle refinement margin",
                        "1e-6",
                        Double(0),
                        "Distance [m] from the initial particles' surfaces "
                        "within which the particle refinements apply, in [0, "
                        "domain size].");
      prm.declare_entry("Particle refinement region",
                        "initial positions",
                        Selection("initial positions|moving band"),
                        "initial positions: the particle refinements are "
                        "made once, around the initial particles. moving "
                        "band: they follow every particle (fed ones too): "
                        "cells within the margin are refined, cells left "
                        "behind are coarsened back to the static mesh, and "
                        "the solution is transferred (unsteady runs).");
      prm.declare_entry("Band update fraction",
                        "0.5",
                        Double(0.01, 1),
                        "Moving band: the mesh is adapted when a particle "
                        "has moved this fraction of the margin since the "
                        "last adaptation (or particles entered or left), "
                        "in [0.01, 1]. The band then always reaches at "
                        "least (1 - fraction) x margin beyond a particle.");
      prm.enter_subsection("Adaptive refinement");
      {
        prm.declare_entry("Cycles",
                          "0",
                          Integer(0, 20),
                          "Steady runs: solve-estimate-refine cycles with "
                          "the Kelly error indicator of the velocity, "
                          "0..20. 0 switches adaptivity off.");
        prm.declare_entry("Refine fraction",
                          "0.3",
                          Double(0, 1),
                          "Fraction of cells refined per cycle, in [0,1].");
        prm.declare_entry("Coarsen fraction",
                          "0.0",
                          Double(0, 1),
                          "Fraction of cells coarsened per cycle, in [0,1].");
        prm.declare_entry("Maximum cells",
                          "400000",
                          Integer(1),
                          "Adaptive refinement stops growing the mesh "
                          "beyond this number of cells, >= 1.");
      }
      prm.leave_subsection();
    }
    prm.leave_subsection();

    prm.enter_subsection("Inflow");
    {
      prm.declare_entry("Profile",
                        "uniform",
                        Selection("uniform|parabolic|shear"),
                        "Velocity profile at the inlet x = 0: uniform "
                        "(constant flux, the paper's condition), "
                        "parabolic with the given mean, or shear: simple "
                        "shear (plane Couette) flow u = U (2y/H - 1) with "
                        "the lateral walls moving at -U (y = 0) and +U "
                        "(y = H), U = Mean velocity here (channel scene, "
                        "no-slip sides).");
      prm.declare_entry("Mean velocity",
                        "1.0",
                        Double(0),
                        "Mean inflow velocity U [m/s], in [0, 1e6] (0 needs "
                        "a Reference velocity). Paper: Re = U "
                        "d / nu = 1 with d = 1 um: 1 m/s. DFG 2D-1: 0.2 "
                        "(U_max = 0.3).");
      prm.declare_entry(
        "Reference velocity",
        "0",
        Double(0),
        "Velocity scale U [m/s] of the non-dimensional "
        "problem (Re = U L / nu), in [0, 1e6]. 0: the mean inflow "
        "velocity. Needed (> 0) when the mean velocity is 0: "
        "a closed inlet, e.g. a particle released in fluid "
        "at rest.");
      prm.declare_entry("Time dependence",
                        "constant",
                        Selection("constant|sine"),
                        "constant, or sine: U(t) = U sin(2 pi t / period) "
                        "(DFG 2D-3: period 16 s, U = 1.0 for U_max = 1.5).");
      prm.declare_entry("Period",
                        "16",
                        Double(0),
                        "Period [s] of the sine inflow, > 0.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Fluid solver");
    {
      prm.declare_entry("Pressure degree",
                        "1",
                        Integer(1, 4),
                        "k of the Taylor-Hood pair Q(k+1)/Q(k), 1..4.");
      prm.declare_entry("Mapping degree",
                        "0",
                        Integer(0, 6),
                        "Polynomial degree of the geometry mapping, 0..6. "
                        "0: automatic, the velocity degree k+1 where the "
                        "boundary is curved (cylinder), 1 (exact) for "
                        "straight-sided meshes.");
      prm.declare_entry(
        "Convection",
        "implicit",
        Selection("implicit|semi-implicit|explicit|off"),
        "Treatment of the convection term u.grad(u): implicit (Newton), "
        "semi-implicit (Oseen, extrapolated convecting velocity; one "
        "linear solve per step), explicit (extrapolated, on the right-hand "
        "side; constant operator, factorised once), off (Stokes; constant "
        "operator). Steady runs accept implicit or off.");
      prm.declare_entry("Grad-div stabilization",
                        "0",
                        Double(0),
                        "gamma >= 0 of the consistent term gamma "
                        "(div u, div v), relative to the non-dimensional "
                        "viscosity scale (gamma = 1: as strong as the "
                        "viscous term at Re = 1); in [0, 1e6].");
      prm.declare_entry("Linear solver",
                        "direct",
                        Selection("direct|iterative"),
                        "direct: sparse LU (MUMPS through Trilinos "
                        "Amesos), distributed. iterative: FGMRES with a "
                        "block-triangular preconditioner (AMG on the "
                        "velocity block, pressure mass matrix for the Schur "
                        "complement).");
      prm.declare_entry("Particle operator",
                        "local update",
                        Selection("local update|refactorise"),
                        "How the direct solver copes with the flow operator "
                        "that the moving particles change every step. "
                        "local update: the particle-free operator is "
                        "factorised once; each step FGMRES solves the true "
                        "system, preconditioned by that factorisation and "
                        "an exact solve on the patch of cells around the "
                        "particles (fluid/immersed_solver.cc). refactorise: "
                        "a new factorisation every step (the reference; "
                        "slower).");
      prm.declare_entry("Particle patch layers",
                        "2",
                        Integer(0, 20),
                        "local update: the patch of the exact local solve "
                        "reaches this many cell sizes beyond each particle's "
                        "surface, in [0, 20].");
      prm.declare_entry("Velocity preconditioner",
                        "auto",
                        Selection("auto|AMG|ILU"),
                        "Iterative solver: approximate inverse of the "
                        "velocity block. AMG (Trilinos ML, one V-cycle), ILU "
                        "(incomplete LU with the fill below), or auto: AMG "
                        "for constant symmetric operators (Stokes, explicit "
                        "convection), ILU for Newton/Oseen Jacobians.");
      prm.declare_entry("ILU fill",
                        "1",
                        Integer(0, 10),
                        "Fill level of the ILU velocity preconditioner, "
                        "0..10.");
      prm.declare_entry("Direct solver package",
                        "Amesos_Mumps",
                        Selection("Amesos_Mumps|Amesos_Klu"),
                        "Amesos package of every direct factorisation (the "
                        "flow operator and, with particles, the "
                        "particle-free operator of the local update). "
                        "Amesos_Mumps: distributed, the fastest; on several "
                        "ranks not bit-reproducible from run to run. "
                        "Amesos_Klu: serial (gathered on one rank), "
                        "bit-reproducible, much slower on large meshes.");
      prm.declare_entry("Linear tolerance",
                        "1e-10",
                        Double(1e-16, 1),
                        "Iterative solver: relative residual reduction, in "
                        "[1e-16, 1].");
      prm.declare_entry("Linear max iterations",
                        "1000",
                        Integer(1),
                        "Iterative solver: maximum iterations, >= 1.");
      prm.declare_entry("Nonlinear tolerance",
                        "1e-10",
                        Double(1e-16, 1),
                        "Newton: stop when the l2 norm of the "
                        "non-dimensional residual falls below this, in "
                        "[1e-16, 1].");
      prm.declare_entry("Nonlinear max iterations",
                        "25",
                        Integer(1),
                        "Newton: maximum iterations per solve, >= 1; "
                        "exceeding them stops the run with an error.");
      prm.declare_entry("Jacobian reuse",
                        "true",
                        Bool(),
                        "Implicit convection: keep the factorised Jacobian "
                        "of an earlier Newton iteration or time step while "
                        "the residual falls by a factor 4 or more per "
                        "iteration (modified Newton); false rebuilds it "
                        "every iteration (full Newton).");
      prm.declare_entry(
        "Outlet backflow stabilization",
        "auto",
        Selection("auto|on|off"),
        "Directional do-nothing outlet: where fluid enters through the "
        "outlet (u.n < 0) the condition is nu du/dn - p n = 1/2 (u.n) u, "
        "so that backflow brings no kinetic energy in (Braack & Mucha "
        "2014); where it leaves, the do-nothing condition. Needed once a "
        "recirculation reaches the outlet (the pore scene at Re = 50 blew "
        "up without it). auto: on, except for Inflow/Profile = shear "
        "(plane Couette flow enters through half the outlet, where "
        "do-nothing is exact). Never with a manufactured solution.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Time stepping");
    {
      prm.declare_entry("Scheme",
                        "BDF2",
                        Selection("BDF1|BDF2"),
                        "Backward differentiation formula of order 1 "
                        "(implicit Euler) or 2 (started with one BDF1 "
                        "step).");
      prm.declare_entry("Time step",
                        "1.88e-8",
                        Double(0),
                        "Time step [s], > 0 and within 1e-12..1e6 reference "
                        "times L / U. Paper: 1.88e-8 s.");
      prm.declare_entry("End time",
                        "1e-6",
                        Double(0),
                        "End of the simulated interval [s], > 0.");
      prm.declare_entry("Initial condition",
                        "steady",
                        Selection("steady|rest"),
                        "steady: the steady flow at t = 0 (the paper's "
                        "initial condition); rest: u = 0.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Output");
    {
      prm.declare_entry("Time series interval",
                        "1",
                        Integer(1),
                        "Write a row of time_series.csv every this many "
                        "time steps, >= 1.");
      prm.declare_entry("Field interval",
                        "0",
                        Integer(0),
                        "Write velocity and pressure fields every this many "
                        "time steps; 0: only the initial and final state "
                        "(steady runs: the solution).");
      prm.declare_entry("Field format",
                        "vtu",
                        Selection("vtu|hdf5|none"),
                        "vtu: PVTU + PVD (ParaView); hdf5: HDF5 + XDMF; "
                        "none. With particles, vtu and hdf5 also write "
                        "particles_NNNN.vtu + particles.pvd at the same "
                        "times (points with diameter, velocity, spin and "
                        "forces: a Glyph filter shows them as disks).");
      prm.declare_entry(
        "Energy diagnostics",
        "false",
        Bool(),
        "Add to time_series.csv: kinetic_energy = rho/2 "
        "int |u|^2 [J/m], dissipation = 2 rho nu int "
        "eps(u) : eps(u) [W/m], divergence_l2 = ||div u|| [m/s] and "
        "weak_divergence_max = max_i |(psi_i, div u)| / "
        "(psi_i, 1) over the pressure basis [1/s] (the "
        "discrete mass residual).");
      prm.declare_entry(
        "Corner probe distance",
        "7.5e-8",
        Double(0),
        "delta [m] > 0, below half the pore width and the "
        "membrane's distance from the inlet: tmp_corner is p(inlet corner + "
        "delta along its bisector) - p(outlet corner + "
        "delta along its bisector), at the lower pore "
        "corners. Default: the paper's grid spacing 21 "
        "um / 280.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Convergence study");
    {
      prm.declare_entry("Parameter",
                        "refinement",
                        Selection("refinement|degree|time step"),
                        "What varies between levels: refinement (global "
                        "refinements = level), degree (pressure degree k = "
                        "level), time step (time step / 2^level, unsteady "
                        "runs).");
      prm.declare_entry("First level",
                        "0",
                        Integer(0, 12),
                        "First level of the study, 0..12.");
      prm.declare_entry("Last level",
                        "3",
                        Integer(0, 12),
                        "Last level of the study, >= First level.");
      prm.declare_entry("Reference values",
                        "",
                        Map(Anything(), Double()),
                        "Reference values of reported quantities, as "
                        "name:value pairs (e.g. drag_coefficient:5.5795). "
                        "A quantity without a reference is compared with "
                        "the finest level.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Manufactured solution");
    {
      prm.declare_entry(
        "Name",
        "none",
        Selection("none|stokes trig|navier-stokes trig|unsteady quadratic"),
        "An exact solution on the channel that replaces the inflow and "
        "wall data and adds the body force that makes it a solution; "
        "errors against it are reported. stokes trig / navier-stokes "
        "trig: u = (pi sin(pi x) cos(pi y), -pi cos(pi x) sin(pi y)), "
        "p = cos(pi x) sin(pi y). unsteady quadratic: u = cos(t) (y^2, "
        "x^2), p = cos(t)(x + y), in the finite element space, so only "
        "the time error remains. Coordinates and time are "
        "non-dimensional (reference length and velocity 1 m, 1 m/s).");
    }
    prm.leave_subsection();

    ParticleParameters::declare(prm);
    BodyFittedParameters::declare(prm);
  }

  void
  Parameters::parse(ParameterHandler &prm)
  {
    dimension = prm.get_integer("Dimension");

    prm.enter_subsection("Simulation control");
    {
      const std::string m = prm.get("Run mode");
      run_mode            = m == "steady"              ? RunMode::steady
                            : m == "unsteady"          ? RunMode::unsteady
                            : m == "convergence study" ? RunMode::convergence_study
                                                       : RunMode::body_fitted_particle;
      output_directory    = prm.get("Output directory");
      progress            = prm.get("Progress");
      checkpoint_interval = prm.get_integer("Checkpoint interval");
      resume              = prm.get_bool("Resume");
    }
    prm.leave_subsection();

    prm.enter_subsection("Physical properties");
    fluid_density       = prm.get_double("Fluid density");
    kinematic_viscosity = prm.get_double("Kinematic viscosity");
    prm.leave_subsection();

    prm.enter_subsection("Geometry");
    {
      const std::string t = prm.get("Type");
      geometry_type       = t == "membrane pore" ? GeometryType::membrane_pore
                            : t == "channel"     ? GeometryType::channel
                                             : GeometryType::cylinder_in_channel;
      length              = prm.get_double("Length");
      height              = prm.get_double("Height");
      const std::string l = prm.get("Lateral boundary");
      lateral_boundary    = l == "slip"      ? LateralBoundary::slip
                            : l == "no-slip" ? LateralBoundary::no_slip
                                             : LateralBoundary::periodic;
      reference_length    = prm.get_double("Reference length");
      prm.enter_subsection("Membrane");
      membrane_position  = prm.get_double("Position");
      membrane_thickness = prm.get_double("Thickness");
      pore_width         = prm.get_double("Pore width");
      pore_centre        = prm.get_double("Pore centre");
      prm.leave_subsection();
    }
    prm.leave_subsection();

    prm.enter_subsection("Mesh");
    {
      coarse_cell_size           = prm.get_double("Coarse cell size");
      global_refinements         = prm.get_integer("Global refinements");
      corner_refinements         = prm.get_integer("Corner refinements");
      corner_refinement_radius   = prm.get_double("Corner refinement radius");
      pore_refinements           = prm.get_integer("Pore refinements");
      pore_refinement_margin     = prm.get_double("Pore refinement margin");
      obstacle_refinements       = prm.get_integer("Obstacle refinements");
      particle_refinements       = prm.get_integer("Particle refinements");
      particle_refinement_margin = prm.get_double("Particle refinement margin");
      particle_band = prm.get("Particle refinement region") == "moving band";
      particle_band_update = prm.get_double("Band update fraction");
      prm.enter_subsection("Adaptive refinement");
      adaptive_cycles           = prm.get_integer("Cycles");
      adaptive_refine_fraction  = prm.get_double("Refine fraction");
      adaptive_coarsen_fraction = prm.get_double("Coarsen fraction");
      adaptive_max_cells        = prm.get_integer("Maximum cells");
      prm.leave_subsection();
    }
    prm.leave_subsection();

    prm.enter_subsection("Inflow");
    {
      const std::string profile = prm.get("Profile");
      inflow_profile            = profile == "uniform" ? InflowProfile::uniform
                                  : profile == "parabolic" ? InflowProfile::parabolic
                                                           : InflowProfile::shear;
    }
    mean_inflow_velocity   = prm.get_double("Mean velocity");
    reference_velocity     = prm.get_double("Reference velocity");
    inflow_time_dependence = prm.get("Time dependence");
    inflow_period          = prm.get_double("Period");
    prm.leave_subsection();

    prm.enter_subsection("Fluid solver");
    {
      pressure_degree          = prm.get_integer("Pressure degree");
      mapping_degree           = prm.get_integer("Mapping degree");
      const std::string c      = prm.get("Convection");
      convection               = c == "implicit" ? ConvectionTreatment::implicit
                                 : c == "semi-implicit" ? ConvectionTreatment::semi_implicit
                                 : c == "explicit" ? ConvectionTreatment::explicit_
                                                   : ConvectionTreatment::off;
      grad_div                 = prm.get_double("Grad-div stabilization");
      linear_solver            = prm.get("Linear solver") == "direct"
                                   ? LinearSolverType::direct
                                   : LinearSolverType::iterative;
      direct_solver_package    = prm.get("Direct solver package");
      particle_operator_update = prm.get("Particle operator") == "local update";
      particle_patch_layers    = prm.get_integer("Particle patch layers");
      velocity_preconditioner  = prm.get("Velocity preconditioner");
      ilu_fill                 = prm.get_integer("ILU fill");
      linear_tolerance         = prm.get_double("Linear tolerance");
      linear_max_iterations    = prm.get_integer("Linear max iterations");
      nonlinear_tolerance      = prm.get_double("Nonlinear tolerance");
      nonlinear_max_iterations = prm.get_integer("Nonlinear max iterations");
      jacobian_reuse           = prm.get_bool("Jacobian reuse");
      const std::string backflow = prm.get("Outlet backflow stabilization");
      outlet_backflow_stabilization
        = backflow == "on"
          || (backflow == "auto" && inflow_profile != InflowProfile::shear);
    }
    prm.leave_subsection();

    prm.enter_subsection("Time stepping");
    bdf_order               = prm.get("Scheme") == "BDF1" ? 1 : 2;
    time_step               = prm.get_double("Time step");
    end_time                = prm.get_double("End time");
    start_from_steady_state = prm.get("Initial condition") == "steady";
    prm.leave_subsection();

    prm.enter_subsection("Output");
    time_series_interval  = prm.get_integer("Time series interval");
    energy_diagnostics    = prm.get_bool("Energy diagnostics");
    field_interval        = prm.get_integer("Field interval");
    field_format          = prm.get("Field format");
    corner_probe_distance = prm.get_double("Corner probe distance");
    prm.leave_subsection();

    prm.enter_subsection("Convergence study");
    {
      const std::string p   = prm.get("Parameter");
      convergence_parameter = p == "refinement"
                                ? ConvergenceParameter::refinement
                              : p == "degree" ? ConvergenceParameter::degree
                                              : ConvergenceParameter::time_step;
      convergence_first     = prm.get_integer("First level");
      convergence_last      = prm.get_integer("Last level");
      reference_values.clear();
      const std::string refs = prm.get("Reference values");
      for (const auto &pair : dealii::Utilities::split_string_list(refs, ','))
      {
        const auto kv = dealii::Utilities::split_string_list(pair, ':');
        if (kv.size() == 2)
          reference_values[kv[0]] = dealii::Utilities::string_to_double(kv[1]);
      }
    }
    prm.leave_subsection();

    prm.enter_subsection("Manufactured solution");
    manufactured_solution = prm.get("Name");
    prm.leave_subsection();

    particles.parse(prm, fluid_density, mean_inflow_velocity);
    body_fitted.parse(prm);
    {
      const double d              = particles.outlet_removal_distance < 0
                                      ? particles.dem.material.particle_diameter
                                      : particles.outlet_removal_distance;
      particles.dem.feed.outlet_x = length - d;
    }

    scene_fingerprint = fingerprint(prm);
    validate();
  }

  namespace
  {
    /// The scene's reference length and velocity as the domain chooses them
    /// (geometry/domain.cc) and its extent: the scales the ranges of the
    /// other entries are relative to.
    struct SceneScales
    {
      double length, velocity, extent;
    };

    SceneScales
    scene_scales(const Parameters &p)
    {
      SceneScales s;
      s.velocity = p.reference_velocity > 0 ? p.reference_velocity
                                            : p.mean_inflow_velocity;
      s.length   = p.reference_length;
      if (p.manufactured_solution != "none")
        s.length = s.velocity = 1;
      else if (s.length == 0)
        s.length = p.geometry_type == GeometryType::membrane_pore ? 1e-6
                   : p.geometry_type == GeometryType::channel     ? p.height
                                                                  : 1.;
      s.extent = p.geometry_type == GeometryType::cylinder_in_channel
                   ? 2.2
                   : std::max(p.length, p.height);
      return s;
    }

    void
    require_positive(const std::string &entry,
                     const double       v,
                     const std::string &unit)
    {
      if (!(std::isfinite(v) && v > 0))
        fail(entry, num(v) + " must be finite and > 0 " + unit);
    }

    /// Single entries against the ranges their help texts state, and
    /// physically absurd magnitudes (more than about 1e6 away from the
    /// scene's scales), before any cross-entry check.
    void
    check_entries(const Parameters &p)
    {
      const bool dfg = p.geometry_type == GeometryType::cylinder_in_channel;
      require_range("Physical properties/Fluid density",
                    p.fluid_density,
                    1e-6,
                    1e9,
                    "kg/m^3 (water: 1000)");
      require_range("Physical properties/Kinematic viscosity",
                    p.kinematic_viscosity,
                    1e-12,
                    1e6,
                    "m^2/s (water: 1e-6)");
      require_range(
        "Inflow/Mean velocity", p.mean_inflow_velocity, 0, 1e6, "m/s");
      require_range(
        "Inflow/Reference velocity", p.reference_velocity, 0, 1e6, "m/s");
      require_positive("Inflow/Period", p.inflow_period, "s");
      require_range("Fluid solver/Grad-div stabilization",
                    p.grad_div,
                    0,
                    1e6,
                    "(non-dimensional)");

      if (!dfg)
      {
        require_positive("Geometry/Length", p.length, "m");
        require_positive("Geometry/Height", p.height, "m");
      }
      const SceneScales sc = scene_scales(p);
      const double      E  = sc.extent;
      if (p.reference_length != 0)
        require_range("Geometry/Reference length",
                      p.reference_length,
                      1e-6 * E,
                      1e6 * E,
                      "m (0: automatic), within a factor 1e6 of the domain "
                      "size "
                        + num(E) + " m");
      if (!dfg && p.manufactured_solution == "none")
        for (const auto &[entry, v] :
             {std::pair<std::string, double>{"Geometry/Length", p.length},
              {"Geometry/Height", p.height}})
          require_range(entry,
                        v,
                        1e-6 * sc.length,
                        1e6 * sc.length,
                        "m, within a factor 1e6 of the reference length "
                          + num(sc.length) + " m");

      // Mesh lengths: relative to the domain.
      require_range("Mesh/Coarse cell size",
                    p.coarse_cell_size,
                    0,
                    E,
                    "m (0: automatic), at most the domain size");
      require_range("Mesh/Corner refinement radius",
                    p.corner_refinement_radius,
                    0,
                    E,
                    "m, at most the domain size",
                    true);
      require_range("Mesh/Pore refinement margin",
                    p.pore_refinement_margin,
                    0,
                    E,
                    "m, at most the domain size");
      require_range("Mesh/Particle refinement margin",
                    p.particle_refinement_margin,
                    0,
                    E,
                    "m, at most the domain size");
      require_range("Output/Corner probe distance",
                    p.corner_probe_distance,
                    0,
                    E,
                    "m, at most the domain size",
                    true);

      // The velocity scale and the Reynolds number.
      if (sc.velocity > 0)
      {
        const double re = sc.velocity * sc.length / p.kinematic_viscosity;
        if (!(re >= 1e-9 && re <= 1e6))
          fail("Physical properties/Kinematic viscosity",
               "with `Inflow/Mean velocity' (or `Inflow/Reference "
               "velocity') U = "
                 + num(sc.velocity) + " m/s and the reference length L = "
                 + num(sc.length) + " m the Reynolds number U L / nu is "
                 + num(re) + "; allowed range [1e-09, 1e+06]");
      }

      // Time stepping: positive, and the time step within 1e-12..1e6
      // reference times L / U.
      require_positive("Time stepping/Time step", p.time_step, "s");
      require_positive("Time stepping/End time", p.end_time, "s");
      if (sc.velocity > 0
          && (p.run_mode == RunMode::unsteady
              || (p.run_mode == RunMode::convergence_study
                  && p.convergence_parameter
                       == ConvergenceParameter::time_step)))
      {
        const double T = sc.length / sc.velocity;
        require_range("Time stepping/Time step",
                      p.time_step,
                      1e-12 * T,
                      1e6 * T,
                      "s, 1e-12 to 1e6 reference times L / U = " + num(T)
                        + " s");
      }

      // Particles: their entries are relative to the scene's scales, and
      // checked when the scene has particles (or a feed).
      if (!p.particles.active())
        return;
      const auto  &pp = p.particles;
      const auto  &m  = pp.dem.material;
      const double d  = m.particle_diameter;
      require_range("Particles/Diameter",
                    d,
                    1e-6 * E,
                    E,
                    "m, from 1e-6 times to once the domain size",
                    true);
      require_range("Particles/Density",
                    m.particle_density,
                    1e-6 * p.fluid_density,
                    1e6 * p.fluid_density,
                    "kg/m^3, within a factor 1e6 of the fluid density");
      if (pp.outlet_removal_distance != -1
          && !(std::isfinite(pp.outlet_removal_distance)
               && pp.outlet_removal_distance >= d * (1 - contact_tolerance)))
        fail("Particles/Outlet removal distance",
             num(pp.outlet_removal_distance)
               + " m; allowed: -1 (one diameter) or at least one particle "
                 "diameter (d = "
               + num(d)
               + " m), so that the immersed forcing never reaches the open "
                 "outlet");
      require_range(
        "Particles/Coupling/Nitsche penalty", pp.nitsche_penalty, 1, 1e6, "");
      require_range("Particles/Coupling/Ghost penalty velocity",
                    pp.ghost_penalty_velocity,
                    0,
                    1e6,
                    "");
      require_range("Particles/Coupling/Ghost penalty pressure",
                    pp.ghost_penalty_pressure,
                    0,
                    1e6,
                    "");
      require_range(
        "Particles/Coupling/Extension factor", pp.extension_factor, 1, 1e3, "");
      require_range(
        "Particles/DEM/Young's modulus", m.youngs_modulus, 1e3, 1e13, "Pa");
      require_range("Particles/DEM/Poisson ratio",
                    m.poisson_ratio,
                    0,
                    0.5,
                    "",
                    false,
                    true);
      require_range("Particles/DEM/Friction coefficient",
                    pp.dem.contact.friction_coefficient,
                    0,
                    100,
                    "");
      require_range("Particles/DEM/Damping ratio",
                    pp.dem.contact.damping_ratio,
                    0,
                    100,
                    "");
      require_range("Particles/DEM/Depth",
                    m.depth,
                    1e-6 * d,
                    1e6 * d,
                    "m, within a factor 1e6 of the particle diameter");
      require_range("Particles/DEM/Hamaker constant",
                    pp.dem.dlvo.hamaker_constant,
                    0,
                    1e-17,
                    "J",
                    false,
                    true);
      require_range("Particles/DEM/Zeta potential",
                    pp.dem.dlvo.zeta_potential,
                    -1,
                    1,
                    "V",
                    true,
                    true);
      require_range("Particles/DEM/Electrolyte concentration",
                    pp.dem.dlvo.electrolyte_concentration,
                    0,
                    10,
                    "mol/L",
                    true);
      for (const double g : pp.dem.gravity.gravity)
        require_range("Particles/DEM/Gravity", g, -1e6, 1e6, "m/s^2");
      require_range("Particles/DEM/Contact time fraction",
                    pp.dem.integrator.contact_time_fraction,
                    0,
                    0.5,
                    "",
                    true);
      require_range("Particles/Feed/Volume fraction",
                    pp.dem.feed.volume_fraction,
                    0,
                    0.5,
                    "",
                    true,
                    true);
    }

    /// Every particle (initial list, initial file, feed) is checked the same
    /// way: finite, inside the fluid, not overlapping a wall, the membrane
    /// or another particle by more than contact_tolerance of the diameter.
    void
    check_particles(const Parameters &p)
    {
      const auto       &pp  = p.particles;
      const double      d   = pp.dem.material.particle_diameter;
      const SceneScales sc  = scene_scales(p);
      const bool   periodic = p.lateral_boundary == LateralBoundary::periodic;
      const double H        = p.height;
      const double x0       = p.membrane_position - p.membrane_thickness / 2;
      const double x1       = p.membrane_position + p.membrane_thickness / 2;
      const double py0      = p.pore_centre - p.pore_width / 2;
      const double py1      = p.pore_centre + p.pore_width / 2;

      std::vector<Candidate> all;
      for (std::size_t i = 0; i < pp.initial.size(); ++i)
      {
        const auto &q = pp.initial[i];
        all.push_back({q[0],
                       q[1],
                       q[2],
                       q[3],
                       d / 2,
                       pp.dem.material.particle_density,
                       "Particles/Initial particles",
                       "particle " + std::to_string(i + 1) + " of the list"});
      }
      if (!pp.initial_file.empty())
      {
        std::vector<dem::Particle<2>> file;
        try
        {
          file = dem::read_particles_csv<2>(pp.initial_file, pp.dem.material);
        }
        catch (const std::exception &e)
        {
          fail("Particles/Initial particle file", e.what());
        }
        for (std::size_t i = 0; i < file.size(); ++i)
        {
          const auto &q = file[i];
          all.push_back({q.position(0),
                         q.position(1),
                         q.velocity(0),
                         q.velocity(1),
                         q.radius,
                         q.density,
                         "Particles/Initial particle file",
                         "particle " + std::to_string(i + 1) + " of `"
                           + pp.initial_file + "'"});
        }
      }

      for (const auto &c : all)
      {
        if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.vx)
              && std::isfinite(c.vy)))
          fail(c.entry,
               describe(c) + ": the position and velocity must be finite");
        if (!(std::isfinite(c.r) && c.r > 0 && 2 * c.r <= sc.extent))
          fail(c.entry,
               describe(c)
                 + ": the diameter must be > 0 and at most the domain size");
        require_range(c.entry,
                      c.density,
                      1e-6 * p.fluid_density,
                      1e6 * p.fluid_density,
                      "kg/m^3 (density of " + c.label
                        + "), within a factor 1e6 of the fluid density");
        const double v_max = 1e6 * sc.velocity;
        if (!(std::hypot(c.vx, c.vy) <= v_max))
          fail(c.entry,
               describe(c)
                 + ": its speed is more than 1e6 times the "
                   "velocity scale; allowed at most "
                 + num(v_max) + " m/s");
        const double tol = contact_tolerance * 2 * c.r;
        // Periodic sides: a particle may straddle them (its image is forced
        // across), its centre must lie in [0, H].
        bool inside = c.x - c.r >= -tol && c.x + c.r <= p.length + tol
                      && (periodic ? c.y >= 0 && c.y <= H
                                   : c.y - c.r >= -tol && c.y + c.r <= H + tol);
        if (inside && p.has_membrane())
        {
          // Distance of the centre to the solid blocks of the membrane,
          // [x0, x1] x (-inf, y0] and [x0, x1] x [y1, inf).
          const double dx = std::max({x0 - c.x, 0., c.x - x1});
          const double dl = std::hypot(dx, std::max(c.y - py0, 0.));
          const double du = std::hypot(dx, std::max(py1 - c.y, 0.));
          if (std::min(dl, du) < c.r - tol)
            inside = false;
        }
        if (!inside)
          fail(c.entry,
               describe(c)
                 + " does not lie in the fluid: it overlaps a boundary or "
                   "the membrane (tolerance 1e-9 of the diameter)");
      }
      for (std::size_t i = 0; i < all.size(); ++i)
        for (std::size_t j = i + 1; j < all.size(); ++j)
        {
          const auto  &a  = all[i];
          const auto  &b  = all[j];
          const double dx = a.x - b.x;
          double       dy = std::abs(a.y - b.y);
          if (periodic)
            dy = std::min(dy, H - dy);
          const double reach = a.r + b.r;
          const double dist  = std::hypot(dx, dy);
          if (dist < reach * (1 - contact_tolerance))
          {
            std::string entry = a.entry;
            if (b.entry != a.entry)
              entry += "' and `" + b.entry;
            fail(entry,
                 describe(a) + " and " + describe(b) + " overlap by "
                   + num(reach - dist)
                   + " m; particles may touch but not overlap (tolerance "
                     "1e-9 of the diameter)");
          }
        }

      if (pp.dem.feed.enabled)
      {
        const double r   = d / 2;
        const double tol = contact_tolerance * d;
        const double xf  = pp.dem.feed.feed_x;
        const double hi  = p.has_membrane() ? x0 - r : p.length - r;
        if (!(xf >= r - tol && xf <= hi + tol))
          fail("Particles/Feed/Feed position",
               num(xf) + " m puts the fed particles (diameter " + num(d)
                 + " m) outside the fluid"
                 + (p.has_membrane() ? " upstream of the membrane" : "")
                 + "; allowed range [" + num(r) + ", " + num(hi)
                 + "] m (one radius from the inlet"
                 + (p.has_membrane() ? " and from the membrane face)"
                                     : " and from the outlet)"));
        if (!periodic && !(d < H))
          fail("Particles/Diameter",
               "the fed particles (diameter " + num(d)
                 + " m) must be narrower than the channel (Geometry/Height "
                   "= "
                 + num(H) + " m)");
      }
    }
  } // namespace

  void
  Parameters::validate() const
  {
    if (dimension != 2)
      fail("Dimension",
           "only 2 is available in this version (3D is planned); got "
             + std::to_string(dimension));
    check_entries(*this);

    if (!(fluid_density > 0))
      fail("Physical properties/Fluid density", "must be > 0 kg/m^3");
    if (!(kinematic_viscosity > 0))
      fail("Physical properties/Kinematic viscosity", "must be > 0 m^2/s");
    if (!(mean_inflow_velocity >= 0))
      fail("Inflow/Mean velocity", "must be >= 0 m/s");
    if (!(mean_inflow_velocity > 0) && !(reference_velocity > 0))
      fail("Inflow/Reference velocity",
           "must be > 0 m/s when Inflow/Mean velocity is 0 (it sets the "
           "velocity scale)");

    if (geometry_type != GeometryType::cylinder_in_channel)
    {
      if (!(length > 0))
        fail("Geometry/Length", "must be > 0 m");
      if (!(height > 0))
        fail("Geometry/Height", "must be > 0 m");
    }

    if (has_membrane())
    {
      const double x0 = membrane_position - membrane_thickness / 2;
      const double x1 = membrane_position + membrane_thickness / 2;
      if (!(membrane_thickness > 0))
        fail("Geometry/Membrane/Thickness", "must be > 0 m");
      if (!(x0 > 0 && x1 < length))
      {
        std::ostringstream s;
        s << "the membrane [" << x0 << ", " << x1
          << "] m (Position -+ Thickness/2) must lie strictly inside the "
             "domain (0, Length = "
          << length << ") m";
        fail("Geometry/Membrane/Position", s.str());
      }
      if (!(pore_width > 0))
        fail("Geometry/Membrane/Pore width", "must be > 0 m");
      if (!(pore_width < height))
      {
        std::ostringstream s;
        s << "the pore (" << pore_width
          << " m) must be narrower than the channel (Geometry/Height = "
          << height << " m)";
        fail("Geometry/Membrane/Pore width", s.str());
      }
      const double y0 = pore_centre - pore_width / 2;
      const double y1 = pore_centre + pore_width / 2;
      if (!(y0 > 0 && y1 < height))
      {
        std::ostringstream s;
        s << "the pore [" << y0 << ", " << y1
          << "] m (Pore centre -+ Pore width/2) must lie strictly inside "
             "(0, Height = "
          << height << ") m";
        fail("Geometry/Membrane/Pore centre", s.str());
      }
      if (!(corner_probe_distance > 0
            && corner_probe_distance < 0.5 * std::min(pore_width, x0)))
        fail("Output/Corner probe distance",
             "must be > 0 and below half the pore width and the membrane's "
             "distance from the inlet");
    }

    if (inflow_profile == InflowProfile::shear
        && (geometry_type != GeometryType::channel
            || lateral_boundary != LateralBoundary::no_slip))
      fail("Inflow/Profile",
           "the shear profile is simple shear between moving walls: it needs "
           "Geometry/Type = channel and Geometry/Lateral boundary = no-slip");

    if (geometry_type == GeometryType::cylinder_in_channel
        && lateral_boundary != LateralBoundary::no_slip)
      fail("Geometry/Lateral boundary",
           "the cylinder-in-channel (DFG) scene has channel walls: use "
           "no-slip");

    if (geometry_type != GeometryType::cylinder_in_channel)
    {
      // The automatic size as the domain chooses it (geometry/domain.cc).
      const double h = coarse_cell_size > 0 ? coarse_cell_size
                       : has_membrane()     ? pore_width / 2
                                            : height / 4;
      const double n = std::max(length, height) / h;
      if (!(n <= 4000))
        fail("Mesh/Coarse cell size",
             "gives more than 4000 coarse cells along the domain ("
               + std::string(coarse_cell_size > 0 ? "" : "automatic size, ")
               + num(h) + " m for a domain of " + num(std::max(length, height))
               + " m); use a larger value and Global refinements");
    }

    if (run_mode == RunMode::steady
        && !(convection == ConvectionTreatment::implicit
             || convection == ConvectionTreatment::off))
      fail("Fluid solver/Convection",
           "a steady run needs implicit (Newton) or off (Stokes); "
             + to_string(convection) + " is a time-stepping choice");

    if (run_mode == RunMode::unsteady
        || (run_mode == RunMode::convergence_study
            && convergence_parameter == ConvergenceParameter::time_step))
    {
      if (!(time_step > 0))
        fail("Time stepping/Time step", "must be > 0 s");
      if (!(end_time >= time_step))
        fail("Time stepping/End time", "must be >= the time step");
      if (end_time / time_step > 1e8)
        fail("Time stepping/End time",
             "more than 1e8 time steps; raise the time step");
    }

    if (resume && run_mode != RunMode::unsteady)
      fail("Simulation control/Resume",
           "only an unsteady run can be resumed (Run mode is `"
             + to_string(run_mode) + "')");
    if (checkpoint_interval > 0 && run_mode != RunMode::unsteady)
      fail("Simulation control/Checkpoint interval",
           "checkpoints are written by unsteady runs only; set 0 for a `"
             + to_string(run_mode) + "' run");

    if (particle_band && particle_refinements == 0)
      fail("Mesh/Particle refinement region",
           "a moving band needs Mesh/Particle refinements >= 1");
    if (particle_band && run_mode != RunMode::unsteady)
      fail("Mesh/Particle refinement region",
           "the moving band is for unsteady runs; use initial positions");
    if (particle_band && !(particle_refinement_margin > 0))
      fail("Mesh/Particle refinement margin",
           "must be > 0 m for a moving band");

    if (convergence_last < convergence_first)
      fail("Convergence study/Last level", "must be >= First level");
    if (run_mode == RunMode::convergence_study
        && convergence_parameter == ConvergenceParameter::degree
        && (convergence_first < 1 || convergence_last > 4))
      fail("Convergence study/First level",
           "a degree study needs levels (pressure degrees) in 1..4");

    if (manufactured_solution != "none")
    {
      if (geometry_type != GeometryType::channel)
        fail("Manufactured solution/Name",
             "manufactured solutions are defined on the channel geometry "
             "(Geometry/Type = channel)");
      if (lateral_boundary == LateralBoundary::periodic)
        fail("Geometry/Lateral boundary",
             "manufactured solutions need slip or no-slip lateral sides "
             "(their exact values are imposed there)");
      if (manufactured_solution == "stokes trig"
          && convection != ConvectionTreatment::off)
        fail("Fluid solver/Convection",
             "the `stokes trig' solution needs Convection = off");
      if (manufactured_solution == "navier-stokes trig"
          && convection == ConvectionTreatment::off)
        fail("Fluid solver/Convection",
             "the `navier-stokes trig' solution needs convection on");
    }

    if (particles.active())
    {
      if (run_mode == RunMode::convergence_study)
        fail("Simulation control/Run mode",
             "a convergence study of a particle scene is not available; "
             "run `steady' (particles held at their initial velocities) or "
             "`unsteady' at each resolution");
      if (geometry_type == GeometryType::cylinder_in_channel)
        fail("Geometry/Type",
             "particles are available in the membrane pore and channel "
             "scenes");
      if (linear_solver != LinearSolverType::direct)
        fail("Fluid solver/Linear solver",
             "immersed particles need `direct' (the rigid-body unknowns are "
             "eliminated with the factorised operator)");
      if (!(particles.dem.feed.outlet_x
            > particles.dem.feed.feed_x
                + particles.dem.material.particle_diameter))
        fail("Particles/Outlet removal distance",
             "removes particles before they pass the feed position plus one "
             "diameter; must be below Geometry/Length - Particles/Feed/Feed "
             "position - one diameter");
      check_particles(*this);
    }

    try
    {
      particles.dem.validate();
    }
    catch (const std::invalid_argument &e)
    {
      throw InputError(std::string("invalid DEM parameter: ") + e.what());
    }

    body_fitted.validate(*this);
  }
} // namespace permeate
