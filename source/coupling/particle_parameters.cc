// The `Particles' subsection of the parameter file and its translation into
// the DEM's plain parameter structs (include/permeate/dem/parameters.h).
#include <permeate/core/input_error.h>
#include <permeate/coupling/particle_parameters.h>
#include <permeate/dem/force_model.h>

#include <deal.II/base/utilities.h>

namespace permeate
{
  using namespace dealii;
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  void
  ParticleParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Particles");
    {
      prm.declare_entry("Initial particles",
                        "",
                        Anything(),
                        "Particles present at t = 0, as `x, y' or `x, y, "
                        "vx, vy' [m, m/s] groups separated by semicolons "
                        "(e.g. `3e-6, 3e-6; 4e-6, 2e-6'). Empty: none. Each "
                        "must be finite and lie in the fluid, touching but "
                        "not overlapping walls, the membrane or another "
                        "particle (tolerance 1e-9 of the diameter). A "
                        "scene with no particle and no feed runs no particle "
                        "code.");
      prm.declare_entry("Initial particle file",
                        "",
                        Anything(),
                        "CSV file of initial particles (columns as the DEM "
                        "reader documents: x,y[,vx,vy,...]); empty: none. "
                        "Read and checked before the run as `Initial "
                        "particles' are: finite, in the fluid, not "
                        "overlapping a wall, the membrane or each other "
                        "(beyond 1e-9 of the diameter).");
      prm.declare_entry("Outlet removal distance",
                        "-1",
                        Double(-1),
                        "Particles are removed when their centre comes "
                        "within this distance [m] of the outlet x = L; -1: "
                        "one diameter; otherwise >= one diameter. The immersed "
                        "forcing must not reach "
                        "the open (do-nothing) outlet, where it drives a "
                        "spurious flow: keep it >= one diameter plus a cell "
                        "(measured: a phi = 0.15 run at dt/2 blew up with "
                        "particles removed only at x = L).");
      prm.declare_entry("Diameter",
                        "1e-6",
                        Double(0),
                        "Particle diameter d [m], > 0 (from 1e-6 times to "
                        "once the domain size). Paper: 1 um.");
      prm.declare_entry("Density",
                        "1050",
                        Double(0),
                        "Particle density [kg/m^3], > 0, within a factor "
                        "1e6 of the fluid density. Not in the paper; "
                        "1050 (polystyrene latex, nearly neutrally "
                        "buoyant in water).");
      prm.declare_entry("Motion",
                        "free",
                        Selection("free|fixed|prescribed"),
                        "free: the particles move under the hydrodynamic "
                        "and DEM forces; fixed: held in place (forces still "
                        "computed and reported), e.g. for drag validation; "
                        "prescribed: each moves with its initial velocity "
                        "(forces computed and reported).");
      prm.enter_subsection("Coupling");
      {
        prm.declare_entry(
          "Nitsche penalty",
          "30",
          Double(1),
          "gamma_N of the Nitsche term gamma_N nu / h "
          "(u - u_p, v) that imposes the particle's rigid "
          "motion on its surface, in [1, 1e6] (non-dimensional). "
          "It must exceed the inverse-inequality constant of "
          "the velocity element: 30 = 5 k (k + 1) for Q2, "
          "as deal.II's step-85 (doc/coupling.md: the drag "
          "changes by < 1e-3 between 20 and 80).");
        prm.declare_entry(
          "Ghost penalty velocity",
          "0.3",
          Double(0),
          "gamma_u of the velocity ghost penalty on the "
          "faces of cut cells (jumps of the normal "
          "derivatives, fluid/immersed_assembly.cc), in [0, 1e6]. "
          "0.3 (with the pressure's 0.3): no spurious "
          "pressure jumps when a moving particle's surface "
          "crosses mesh vertices at small time steps (0.1 "
          "gave jumps of 5% of the TMP at dt/4 of the "
          "paper's), drag within 2e-4 (doc/coupling.md).");
        prm.declare_entry("Ghost penalty pressure",
                          "0.3",
                          Double(0),
                          "gamma_p of the pressure ghost penalty, in [0, 1e6]. "
                          "Mainly this one removes the pressure jumps; "
                          "alone at 1 (velocity 0.1) it costs 2% of drag.");
        prm.declare_entry(
          "Extension factor",
          "3",
          Double(1),
          "The cells within delta = factor x |V| dt inside "
          "a particle's surface stay active (their solution "
          "is the ghost-penalty extension of the flow), so "
          "that the fluid the particle uncovers in the next "
          "two steps has a BDF history; in [1, 1000] (2 covers BDF2 "
          "at constant velocity).");
      }
      prm.leave_subsection();
      prm.enter_subsection("DEM");
      {
        prm.declare_entry("Forces",
                          "contact",
                          Anything(),
                          "Comma-separated list of the DEM force models "
                          "the scene uses; only these are built. Known: "
                          "contact, van der Waals, double layer, gravity. "
                          "Empty: none.");
        prm.declare_entry("Young's modulus",
                          "3.83e9",
                          Double(0),
                          "E [Pa], in [1e3, 1e13]. Paper Table 1: 3.83e9.");
        prm.declare_entry("Poisson ratio",
                          "0.34",
                          Double(0, 0.5),
                          "nu in [0, 0.5). Paper Table 1: 0.34.");
        prm.declare_entry("Friction coefficient",
                          "0.1",
                          Double(0),
                          "Coulomb friction in [0, 100]. Paper Table 1: 0.1.");
        prm.declare_entry(
          "Damping ratio",
          "1.0",
          Double(0),
          "Dashpot zeta in [0, 100] relative to critical damping "
          "(paper eq 18: eta = 2 sqrt(m K), zeta = 1).");
        prm.declare_entry("Depth",
                          "1e-6",
                          Double(0),
                          "2D: depth b [m] of the cylinder a disk stands "
                          "for (contact line length, eq 17; DLVO per unit "
                          "depth), > 0, within a factor 1e6 of d. Default: d "
                          "(not in the paper).");
        prm.declare_entry("Hamaker constant",
                          "1.4e-20",
                          Double(0),
                          "A [J], in [0, 1e-17). Paper: 1.4e-20.");
        prm.declare_entry("Zeta potential",
                          "-0.040",
                          Double(),
                          "zeta [V], in (-1, 1). Paper: -40 mV.");
        prm.declare_entry("Electrolyte concentration",
                          "1e-7",
                          Double(0),
                          "1:1 electrolyte [mol/L], in (0, 10]; sets the Debye "
                          "length (eq 23). Not in the paper; the default "
                          "puts the van der Waals/double layer crossover at "
                          "about 20 nm (paper Fig. 3), see doc/dem.md.");
        prm.declare_entry("Gravity",
                          "0, -9.81",
                          List(Double(), 2, 3),
                          "g [m/s^2], each component in [-1e6, 1e6], used by "
                          "the `gravity' force model "
                          "(with buoyancy).");
        prm.declare_entry("Contact time fraction",
                          "0.05",
                          Double(0, 1),
                          "DEM sub-step as a fraction of the contact "
                          "duration, in (0, 0.5].");
      }
      prm.leave_subsection();
      prm.enter_subsection("Feed");
      {
        prm.declare_entry("Enabled",
                          "false",
                          Bool(),
                          "Feed particles at the feed plane with the inflow "
                          "velocity, at the rate of the volume fraction.");
        prm.declare_entry("Volume fraction",
                          "0.05",
                          Double(0, 0.5),
                          "Feed area fraction phi in (0, 0.5). Paper: 0.05, "
                          "0.10, 0.15.");
        prm.declare_entry("Feed position",
                          "1e-6",
                          Double(0),
                          "x of the feed plane [m] (particle centres). "
                          "Paper: 1 um.");
        prm.declare_entry("Seed",
                          "20130225",
                          Integer(0),
                          "Seed of the lateral positions (reproducible).");
      }
      prm.leave_subsection();
    }
    prm.leave_subsection();
  }

  void
  ParticleParameters::parse(ParameterHandler &prm,
                            const double      fluid_density,
                            const double      inflow_velocity)
  {
    prm.enter_subsection("Particles");
    {
      initial.clear();
      for (const auto &group :
           Utilities::split_string_list(prm.get("Initial particles"), ';'))
      {
        if (group.empty())
          continue;
        const auto v = Utilities::split_string_list(group, ',');
        if (v.size() != 2 && v.size() != 4)
          throw InputError(
            "invalid value of `Particles/Initial particles': each particle "
            "is `x, y' or `x, y, vx, vy' [m, m/s]; got `"
            + group + "'");
        std::array<double, 4> p = {{0, 0, 0, 0}};
        try
        {
          for (unsigned int i = 0; i < v.size(); ++i)
            p[i] = Utilities::string_to_double(v[i]);
        }
        catch (...)
        {
          throw InputError("invalid value of `Particles/Initial "
                           "particles': not a number in `"
                           + group + "'");
        }
        initial.push_back(p);
      }
      initial_file            = prm.get("Initial particle file");
      fixed                   = prm.get("Motion") == "fixed";
      prescribed              = prm.get("Motion") == "prescribed";
      outlet_removal_distance = prm.get_double("Outlet removal distance");
      dem.material.particle_diameter = prm.get_double("Diameter");
      dem.material.particle_density  = prm.get_double("Density");

      prm.enter_subsection("Coupling");
      nitsche_penalty        = prm.get_double("Nitsche penalty");
      ghost_penalty_velocity = prm.get_double("Ghost penalty velocity");
      ghost_penalty_pressure = prm.get_double("Ghost penalty pressure");
      extension_factor       = prm.get_double("Extension factor");
      prm.leave_subsection();

      prm.enter_subsection("DEM");
      {
        dem.forces.clear();
        const auto known = dem::known_force_model_names();
        for (const auto &name :
             Utilities::split_string_list(prm.get("Forces"), ','))
        {
          if (std::find(known.begin(), known.end(), name) == known.end())
          {
            std::string list;
            for (const auto &k : known)
              list += (list.empty() ? "" : ", ") + k;
            throw InputError("invalid value of `Particles/DEM/Forces': "
                             "unknown force model `"
                             + name + "'; known: " + list);
          }
          dem.forces.push_back(name);
        }
        dem.material.youngs_modulus = prm.get_double("Young's modulus");
        dem.material.poisson_ratio  = prm.get_double("Poisson ratio");
        dem.material.depth          = prm.get_double("Depth");
        dem.contact.friction_coefficient
          = prm.get_double("Friction coefficient");
        dem.contact.damping_ratio = prm.get_double("Damping ratio");
        dem.dlvo.hamaker_constant = prm.get_double("Hamaker constant");
        dem.dlvo.zeta_potential   = prm.get_double("Zeta potential");
        dem.dlvo.electrolyte_concentration
          = prm.get_double("Electrolyte concentration");
        const auto g = Utilities::string_to_double(
          Utilities::split_string_list(prm.get("Gravity"), ','));
        for (unsigned int i = 0; i < g.size() && i < 3; ++i)
          dem.gravity.gravity[i] = g[i];
        dem.gravity.fluid_density = fluid_density;
        dem.integrator.contact_time_fraction
          = prm.get_double("Contact time fraction");
      }
      prm.leave_subsection();

      prm.enter_subsection("Feed");
      dem.feed.enabled         = prm.get_bool("Enabled");
      dem.feed.volume_fraction = prm.get_double("Volume fraction");
      dem.feed.feed_x          = prm.get_double("Feed position");
      dem.feed.seed            = prm.get_integer("Seed");
      dem.feed.inflow_velocity = inflow_velocity;
      prm.leave_subsection();
    }
    prm.leave_subsection();
    // The ranges (and dem.validate()) are checked in Parameters::validate.
  }
} // namespace permeate
