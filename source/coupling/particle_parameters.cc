// The `Particles' subsection of the parameter file and its translation into
// the DEM's plain parameter structs (include/permeate/dem/parameters.h).
#include <permeate/core/parameters.h>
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
                        "(e.g. `3e-6, 3e-6; 4e-6, 2e-6'). Empty: none. A "
                        "scene with no particle and no feed runs no particle "
                        "code.");
      prm.declare_entry("Initial particle file",
                        "",
                        Anything(),
                        "CSV file of initial particles (columns as the DEM "
                        "reader documents: x,y[,vx,vy,...]); empty: none.");
      prm.declare_entry("Outlet removal distance",
                        "-1",
                        Double(-1),
                        "Particles are removed when their centre comes "
                        "within this distance [m] of the outlet x = L; -1: "
                        "one diameter. The immersed forcing must not reach "
                        "the open (do-nothing) outlet, where it drives a "
                        "spurious flow: keep it >= one diameter plus a cell "
                        "(measured: a phi = 0.15 run at dt/2 blew up with "
                        "particles removed only at x = L).");
      prm.declare_entry("Diameter",
                        "1e-6",
                        Double(0),
                        "Particle diameter d [m], > 0. Paper: 1 um.");
      prm.declare_entry("Density",
                        "1050",
                        Double(0),
                        "Particle density [kg/m^3], > 0. Not in the paper; "
                        "1050 (polystyrene latex, nearly neutrally "
                        "buoyant in water).");
      prm.declare_entry("Motion",
                        "free",
                        Selection("free|fixed"),
                        "free: the particles move under the hydrodynamic "
                        "and DEM forces; fixed: held in place (forces still "
                        "computed and reported), e.g. for drag validation.");
      prm.enter_subsection("Coupling");
      {
        prm.declare_entry("Indicator",
                          "cut cell",
                          Selection("sampled|smoothed|cut cell"),
                          "Particle indicator chi of the immersed-boundary "
                          "forcing: sampled (1 inside the disk, 0 outside, "
                          "at the quadrature points), smoothed (a cosine "
                          "ramp across the surface over the width below), or "
                          "cut cell (exact quadrature of the disk in each "
                          "cell it cuts, deal.II NonMatching; axis-aligned "
                          "cells).");
        prm.declare_entry("Smoothing width",
                          "1.5",
                          Double(0),
                          "Width of the smoothed indicator in units of the "
                          "smallest cell size h_min of the mesh, > 0.");
        prm.declare_entry("Penalty time ratio",
                          "0",
                          Double(0),
                          "epsilon / dt >= 0 of the volume penalty (1/eps) "
                          "chi (u - u_p): the forcing step relaxes the fluid "
                          "velocity toward the rigid motion by the factor "
                          "1 - exp(-chi dt / eps). 0: the infinitely stiff "
                          "limit (direct forcing, Ishigami et al. eq 12).");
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
                          "E [Pa], > 0. Paper Table 1: 3.83e9.");
        prm.declare_entry("Poisson ratio",
                          "0.34",
                          Double(0, 0.5),
                          "nu in [0, 0.5). Paper Table 1: 0.34.");
        prm.declare_entry("Friction coefficient",
                          "0.1",
                          Double(0),
                          "Coulomb friction >= 0. Paper Table 1: 0.1.");
        prm.declare_entry("Damping ratio",
                          "1.0",
                          Double(0),
                          "Dashpot zeta >= 0 relative to critical damping "
                          "(paper eq 18: eta = 2 sqrt(m K), zeta = 1).");
        prm.declare_entry("Depth",
                          "1e-6",
                          Double(0),
                          "2D: depth b [m] of the cylinder a disk stands "
                          "for (contact line length, eq 17; DLVO per unit "
                          "depth), > 0. Default: d (not in the paper).");
        prm.declare_entry("Hamaker constant",
                          "1.4e-20",
                          Double(0),
                          "A [J] >= 0. Paper: 1.4e-20.");
        prm.declare_entry("Zeta potential",
                          "-0.040",
                          Double(),
                          "zeta [V]. Paper: -40 mV.");
        prm.declare_entry("Electrolyte concentration",
                          "1e-7",
                          Double(0),
                          "1:1 electrolyte [mol/L], > 0; sets the Debye "
                          "length (eq 23). Not in the paper; the default "
                          "puts the van der Waals/double layer crossover at "
                          "about 20 nm (paper Fig. 3), see doc/dem.md.");
        prm.declare_entry("Gravity",
                          "0, -9.81",
                          List(Double(), 2, 3),
                          "g [m/s^2], used by the `gravity' force model "
                          "(with buoyancy).");
        prm.declare_entry("Contact time fraction",
                          "0.05",
                          Double(0, 1),
                          "DEM sub-step as a fraction of the contact "
                          "duration, in (0, 1].");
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
      outlet_removal_distance = prm.get_double("Outlet removal distance");
      dem.material.particle_diameter = prm.get_double("Diameter");
      dem.material.particle_density  = prm.get_double("Density");

      prm.enter_subsection("Coupling");
      {
        const std::string ind = prm.get("Indicator");
        indicator             = ind == "sampled"    ? IndicatorType::sampled
                                : ind == "smoothed" ? IndicatorType::smoothed
                                                    : IndicatorType::cut_cell;
      }
      smoothing_width    = prm.get_double("Smoothing width");
      penalty_time_ratio = prm.get_double("Penalty time ratio");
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

    try
    {
      dem.validate();
    }
    catch (const std::invalid_argument &e)
    {
      throw InputError(std::string("invalid DEM parameter: ") + e.what());
    }
  }
} // namespace permeate
