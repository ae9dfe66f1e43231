// The table of DEM parameter entries (see parameter_entries.h). Defaults are
// those of parameters.h, printed as the shortest text that reads back to the
// same double; the documentation strings carry units, ranges and sources.
// The entries are built group by group (one helper per part of the table),
// so that no builder grows into one long list.
#include <permeate/dem/force_model.h>
#include <permeate/dem/parameter_entries.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace permeate
{
  namespace dem
  {
    namespace
    {
      using entry_text::format;
      using entry_text::joined;
      using entry_text::list_items;
      using entry_text::parse_bool;
      using entry_text::parse_double;
      using entry_text::trimmed;
      using pattern::real;

      /// Marks @p e as an entry of the parameter file, checked by @p pattern.
      ParameterEntry
      in_file(ParameterEntry e, const EntryPattern &pattern)
      {
        e.in_parameter_file = true;
        e.pattern           = pattern;
        return e;
      }

      /// The entry @p subsection / @p name (core/parameter_table.h), not
      /// in the parameter file until in_file() says so.
      ParameterEntry
      make_entry(const std::string &subsection,
                 const std::string &name,
                 const std::string &documentation,
                 std::function<void(Parameters &, const std::string &)> set,
                 std::function<std::string(const Parameters &)>         get)
      {
        ParameterEntry e = permeate::make_entry<Parameters>(
          subsection, name, documentation, pattern::anything(), set, get);
        e.in_parameter_file = false;
        return e;
      }

      /// A value (a number, a switch, a whole number) of the struct @p group,
      /// read and written as core/parameter_table.h reads its type.
      template <typename Struct, typename Value>
      ParameterEntry
      value_entry(const std::string &subsection,
                  const std::string &name,
                  Struct Parameters::*group,
                  Value Struct::    *member,
                  const std::string &documentation)
      {
        ParameterEntry e = make_entry(
          subsection,
          name,
          documentation,
          [=](Parameters &p, const std::string &text)
          { (p.*group).*member = entry_text::from_text<Value>(name, text); },
          [=](const Parameters &p)
          { return entry_text::to_text((p.*group).*member); });
        if constexpr (std::is_arithmetic_v<Value>)
          e.number = [=](const Parameters &p)
          { return static_cast<double>((p.*group).*member); };
        return e;
      }

      /// Size distribution of the feed: monodisperse, log-normal or list.
      ParameterEntry
      size_distribution_entry()
      {
        const std::string documentation
          = "Diameters of the fed particles (no unit): "
            "monodisperse (all Particles/Diameter), log-normal "
            "(number mean Particles/Diameter, spread Diameter "
            "spread, truncated at 3 spreads), or list "
            "(Diameters drawn with their Number fractions).";
        const std::array<std::pair<const char *, SizeDistribution>, 3> names{
          {{"monodisperse", SizeDistribution::monodisperse},
           {"log-normal", SizeDistribution::log_normal},
           {"list", SizeDistribution::list}}};
        const auto set = [names](Parameters &p, const std::string &text)
        {
          for (const auto &[name, value] : names)
            if (trimmed(text) == name)
            {
              p.feed.size_distribution = value;
              return;
            }
          throw std::invalid_argument(
            "parameter 'Size distribution': `" + trimmed(text)
            + "' is not one of monodisperse, log-normal, list");
        };
        const auto get = [names](const Parameters &p)
        {
          for (const auto &[name, value] : names)
            if (p.feed.size_distribution == value)
              return std::string(name);
          return std::string();
        };
        return in_file(
          make_entry("Feed", "Size distribution", documentation, set, get),
          pattern::anything());
      }

      /// Forces: exact model names (the registry itself also accepts other
      /// spellings, the parameter file never did).
      ParameterEntry
      forces_entry()
      {
        const std::string documentation
          = "Comma-separated list of the DEM force models the "
            "scene uses; only these are built (no unit). "
            "Allowed: the known models contact, van der Waals, "
            "double layer, gravity, spelled so. Empty: none.";
        const auto set = [](Parameters &p, const std::string &text)
        {
          const auto               known = known_force_model_names();
          std::vector<std::string> names;
          for (const auto &name : list_items(text))
          {
            if (std::find(known.begin(), known.end(), name) == known.end())
            {
              throw std::invalid_argument(
                "parameter 'Forces': unknown force model `" + name
                + "'; known: "
                + joined(known, [](const std::string &k) { return k; }));
            }
            // A model named twice would act twice: refused here, as input,
            // rather than when the particle system is built.
            if (std::find(names.begin(), names.end(), name) != names.end())
              throw std::invalid_argument(
                "parameter 'Forces': force model `" + name
                + "' is named twice; name each model once");
            names.push_back(name);
          }
          p.forces = names;
        };
        const auto get = [](const Parameters &p)
        { return joined(p.forces, [](const std::string &n) { return n; }); };
        return in_file(make_entry("DEM", "Forces", documentation, set, get),
                       pattern::anything());
      }

      /// Gravity: two or three components; a zero third one is not printed
      /// (the 2D scenes give gx, gy).
      ParameterEntry
      gravity_entry()
      {
        const std::string documentation
          = "Gravitational acceleration g = gx, gy[, gz] "
            "[m/s^2], each component in [-1e6, 1e6], used by "
            "the `gravity' force model (with buoyancy).";
        const auto set = [](Parameters &p, const std::string &text)
        {
          std::istringstream    in(text);
          std::string           item;
          int                   k = 0;
          std::array<double, 3> v{{0, 0, 0}};
          while (std::getline(in, item, ','))
          {
            if (k == 3)
              throw std::invalid_argument(
                "parameter 'Gravity': more than three components.");
            v[k++] = parse_double("Gravity", item);
          }
          if (k < 2)
            throw std::invalid_argument(
              "parameter 'Gravity': give two or three components.");
          p.gravity.gravity = v;
        };
        const auto get = [](const Parameters &p)
        {
          const auto &v = p.gravity.gravity;
          return format(v[0]) + ", " + format(v[1])
                 + (v[2] == 0.0 ? "" : ", " + format(v[2]));
        };
        return in_file(make_entry("DEM", "Gravity", documentation, set, get),
                       pattern::real_list(2, 3));
      }

      ParameterEntry
      contact_law_entry()
      {
        const auto set = [](Parameters &p, const std::string &text)
        {
          std::string t;
          for (const char c : trimmed(text))
            t.push_back(
              static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
          if (t == "linear")
            p.contact.law = ContactLaw::linear;
          else if (t == "hertz")
            p.contact.law = ContactLaw::hertz;
          else
            throw std::invalid_argument("parameter 'contact law': '" + text
                                        + "' is not linear or Hertz.");
        };
        const auto get = [](const Parameters &p)
        {
          return std::string(p.contact.law == ContactLaw::linear ? "linear"
                                                                 : "Hertz");
        };
        return make_entry("DEM/Contact",
                          "contact law",
                          "linear (paper eqs 17-20) or Hertz (no unit).",
                          set,
                          get);
      }

      using P = Parameters;

      /// `Particles/Diameter', `Particles/Density' and the material and
      /// contact entries of `Particles/DEM', in the parameter file's order.
      void
      add_file_material_entries(std::vector<ParameterEntry> &e)
      {
        const auto nonnegative = real(0);
        e.push_back(
          in_file(value_entry("",
                              "Diameter",
                              &P::material,
                              &MaterialParameters::particle_diameter,
                              "Particle diameter d [m], > 0 (from 1e-6 times "
                              "to once the domain size). Paper: 1 um."),
                  nonnegative));
        e.push_back(
          in_file(value_entry("",
                              "Density",
                              &P::material,
                              &MaterialParameters::particle_density,
                              "Particle density [kg/m^3], > 0, within a factor "
                              "1e6 of the fluid density. Not in the paper; "
                              "1050 (polystyrene latex, nearly neutrally "
                              "buoyant in water)."),
                  nonnegative));
        e.push_back(forces_entry());
        const std::string D = "DEM";
        e.push_back(
          with_range(in_file(value_entry(D,
                                         "Young's modulus",
                                         &P::material,
                                         &MaterialParameters::youngs_modulus,
                                         "Young's modulus E [Pa], in [1e3, "
                                         "1e13]. Paper Table 1: 3.83e9."),
                             nonnegative),
                     1e3,
                     1e13,
                     "Pa"));
        e.push_back(
          with_range(in_file(value_entry(D,
                                         "Poisson ratio",
                                         &P::material,
                                         &MaterialParameters::poisson_ratio,
                                         "Poisson ratio nu [-], in [0, 0.5). "
                                         "Paper Table 1: 0.34."),
                             real(0, 0.5)),
                     0,
                     0.5,
                     "",
                     false,
                     true));
        e.push_back(with_range(
          in_file(value_entry(D,
                              "Friction coefficient",
                              &P::contact,
                              &ContactParameters::friction_coefficient,
                              "Coulomb friction coefficient [-], in [0, 100]. "
                              "Paper Table 1: 0.1."),
                  nonnegative),
          0,
          100,
          ""));
        e.push_back(with_range(
          in_file(value_entry(D,
                              "Damping ratio",
                              &P::contact,
                              &ContactParameters::damping_ratio,
                              "Dashpot damping ratio zeta [-] relative to "
                              "critical damping, eta_n = 2 zeta sqrt(m* K_n), "
                              "in [0, 100] (paper eq 18: eta = 2 sqrt(m K), "
                              "zeta = 1 at a wall)."),
                  nonnegative),
          0,
          100,
          ""));
        e.push_back(
          in_file(value_entry(D,
                              "Depth",
                              &P::material,
                              &MaterialParameters::depth,
                              "2D: depth b [m] of the cylinder a disk "
                              "stands for (contact line length, eq "
                              "17; DLVO per unit depth), > 0, within "
                              "a factor 1e6 of d. Default: d (not in "
                              "the paper)."),
                  nonnegative));
      }

      /// The DLVO, gravity and integrator entries of `Particles/DEM', in
      /// the parameter file's order.
      void
      add_file_interaction_entries(std::vector<ParameterEntry> &e)
      {
        const std::string D = "DEM";
        e.push_back(
          with_range(in_file(value_entry(D,
                                         "Hamaker constant",
                                         &P::dlvo,
                                         &DLVOParameters::hamaker_constant,
                                         "Hamaker constant A [J], in [0, "
                                         "1e-17). Paper Table 1: 1.4e-20."),
                             real(0)),
                     0,
                     1e-17,
                     "J",
                     false,
                     true));
        e.push_back(
          with_range(in_file(value_entry(D,
                                         "Zeta potential",
                                         &P::dlvo,
                                         &DLVOParameters::zeta_potential,
                                         "Zeta potential [V] of particles and "
                                         "membrane, in (-1, 1). Paper Table 1: "
                                         "-40 mV."),
                             real()),
                     -1,
                     1,
                     "V",
                     true,
                     true));
        e.push_back(with_range(
          in_file(value_entry(D,
                              "Electrolyte concentration",
                              &P::dlvo,
                              &DLVOParameters::electrolyte_concentration,
                              "1:1 electrolyte [mol/L], in (0, 10]; sets the "
                              "Debye length (eq 23). Not in the paper; the "
                              "default (pure water) puts the van der "
                              "Waals/double layer crossover at about 20 nm "
                              "(paper Fig. 3), see doc/dem.md."),
                  real(0)),
          0,
          10,
          "mol/L",
          true));
        e.push_back(gravity_entry());
        e.push_back(with_range(
          in_file(value_entry(D,
                              "Contact time fraction",
                              &P::integrator,
                              &IntegratorParameters::contact_time_fraction,
                              "DEM sub-step as a fraction [-] of the contact "
                              "duration, in (0, 0.5]."),
                  real(0, 1)),
          0,
          0.5,
          "",
          true));
      }

      /// `Particles/Feed', in the parameter file's order.
      void
      add_file_feed_entries(std::vector<ParameterEntry> &e)
      {
        const std::string F = "Feed";
        e.push_back(in_file(value_entry(F,
                                        "Enabled",
                                        &P::feed,
                                        &FeedParameters::enabled,
                                        "Feed particles at the feed plane with "
                                        "the inflow velocity, at the rate of "
                                        "the volume fraction (true or false)."),
                            pattern::boolean()));
        e.push_back(
          with_range(in_file(value_entry(F,
                                         "Volume fraction",
                                         &P::feed,
                                         &FeedParameters::volume_fraction,
                                         "Feed area fraction phi [-] in (0, "
                                         "0.5). Paper: 0.05, 0.10, 0.15."),
                             real(0, 0.5)),
                     0,
                     0.5,
                     "",
                     true,
                     true));
        e.push_back(in_file(value_entry(F,
                                        "Feed position",
                                        &P::feed,
                                        &FeedParameters::feed_x,
                                        "x of the feed plane [m] (particle "
                                        "centres), at least one radius from "
                                        "the inlet and from the membrane face "
                                        "(or the outlet). Paper: 1 um."),
                            real(0)));
        e.push_back(in_file(value_entry(F,
                                        "Seed",
                                        &P::feed,
                                        &FeedParameters::seed,
                                        "Seed of the lateral positions "
                                        "and of the sizes (reproducible), "
                                        "an integer in [0, 2147483647] "
                                        "(no unit)."),
                            pattern::integer(0)));
        e.push_back(size_distribution_entry());
        e.push_back(in_file(value_entry(F,
                                        "Diameter spread",
                                        &P::feed,
                                        &FeedParameters::diameter_spread,
                                        "Standard deviation sigma of ln d [-] "
                                        "of the log-normal size distribution, "
                                        "in (0, 1]; the diameters lie within "
                                        "d_m exp(-sigma^2/2 -+ 3 sigma)."),
                            real(0)));
        e.push_back(in_file(value_entry(F,
                                        "Diameters",
                                        &P::feed,
                                        &FeedParameters::diameters,
                                        "Diameters [m] of the list size "
                                        "distribution, each > 0, "
                                        "comma-separated."),
                            pattern::real_list(0, 100)));
        e.push_back(in_file(value_entry(F,
                                        "Number fractions",
                                        &P::feed,
                                        &FeedParameters::number_fractions,
                                        "Fraction by number of each of the "
                                        "Diameters, each in (0, 1], summing "
                                        "to 1 (no unit)."),
                            pattern::real_list(0, 100)));
      }

      /// The contact and DLVO entries the parameter file does not declare.
      void
      add_internal_interaction_entries(std::vector<ParameterEntry> &e)
      {
        const std::string C = "DEM/Contact";
        e.push_back(contact_law_entry());
        e.push_back(value_entry(C,
                                "paper pair damping",
                                &P::contact,
                                &ContactParameters::paper_pair_damping,
                                "true: the dashpot of a particle pair uses the "
                                "particle mass as eq 18 is written (2 m*); "
                                "false: the effective mass m* (no unit)."));
        e.push_back(value_entry(C,
                                "tangential stiffness ratio",
                                &P::contact,
                                &ContactParameters::tangential_ratio,
                                "c = K_s/K_n = eta_s/eta_n [-] (eqs 19-20), in "
                                "(0, 10]; not in the paper."));
        e.push_back(value_entry(C,
                                "Hertz reference velocity",
                                &P::contact,
                                &ContactParameters::hertz_reference_velocity,
                                "Smallest impact speed [m/s] for the Hertz "
                                "contact-duration estimate, > 0."));
        const std::string D = "DEM/DLVO";
        e.push_back(value_entry(D,
                                "relative permittivity",
                                &P::dlvo,
                                &DLVOParameters::relative_permittivity,
                                "eps_r [-], >= 1; paper Table 1."));
        e.push_back(value_entry(D,
                                "electrolyte ionic valency",
                                &P::dlvo,
                                &DLVOParameters::valency,
                                "z [-], > 0; paper Table 1."));
        e.push_back(value_entry(D,
                                "temperature",
                                &P::dlvo,
                                &DLVOParameters::temperature,
                                "T [K], > 0; paper Table 1."));
        e.push_back(value_entry(D,
                                "minimum separation",
                                &P::dlvo,
                                &DLVOParameters::minimum_separation,
                                "H_min [m] in (0, 1e-7): forces at max(H, "
                                "H_min); Israelachvili 2011: 0.165 nm."));
        e.push_back(value_entry(D,
                                "DLVO cutoff",
                                &P::dlvo,
                                &DLVOParameters::cutoff,
                                "Surface separation [m], > minimum "
                                "separation, beyond which DLVO forces are "
                                "zero."));
        e.push_back(value_entry(D,
                                "taper fraction",
                                &P::dlvo,
                                &DLVOParameters::taper_fraction,
                                "Fraction [-] of the cutoff over which the "
                                "force tapers to zero, in [0, 1)."));
        e.push_back(value_entry(D,
                                "lateral walls",
                                &P::dlvo,
                                &DLVOParameters::lateral_walls,
                                "Whether lateral walls also interact by DLVO "
                                "(true or false, no unit)."));
      }

      /// The gravity, integrator and feed entries the parameter file does
      /// not declare (the fluid density and the inflow velocity come from
      /// the scene's fluid, the outlet from `Particles/Outlet removal
      /// distance').
      void
      add_internal_other_entries(std::vector<ParameterEntry> &e)
      {
        e.push_back(value_entry("DEM/Gravity",
                                "fluid density",
                                &P::gravity,
                                &GravityParameters::fluid_density,
                                "Fluid density for buoyancy [kg/m^3], >= 0."));
        const std::string I = "DEM/Integrator";
        e.push_back(
          value_entry(I,
                      "maximum displacement fraction",
                      &P::integrator,
                      &IntegratorParameters::max_displacement_fraction,
                      "Largest displacement per sub-step as a "
                      "fraction [-] of the smallest radius, in (0, "
                      "0.5]."));
        e.push_back(value_entry(I,
                                "neighbour skin",
                                &P::integrator,
                                &IntegratorParameters::neighbour_skin,
                                "Verlet-list skin [m], > 0."));
        e.push_back(value_entry(I,
                                "maximum sub-steps",
                                &P::integrator,
                                &IntegratorParameters::max_substeps,
                                "Safety limit of sub-steps per fluid step, "
                                ">= 1 (no unit)."));
        const std::string F = "DEM/Feed";
        e.push_back(value_entry(F,
                                "inflow velocity",
                                &P::feed,
                                &FeedParameters::inflow_velocity,
                                "U [m/s] of fed particles (x direction), "
                                "finite, > 0 when the feed is enabled."));
        e.push_back(value_entry(F,
                                "outlet x",
                                &P::feed,
                                &FeedParameters::outlet_x,
                                "Removal plane [m], any value; negative: Lx."));
        e.push_back(value_entry(F,
                                "feed minimum gap",
                                &P::feed,
                                &FeedParameters::minimum_gap,
                                "Smallest surface gap [m] of a fed particle, "
                                ">= 0."));
        e.push_back(value_entry(F,
                                "feed attempts",
                                &P::feed,
                                &FeedParameters::attempts,
                                "Random positions tried per particle and "
                                "step, >= 1 (no unit)."));
      }
    } // namespace

    std::vector<ParameterEntry>
    parameter_entries()
    {
      std::vector<ParameterEntry> e;
      add_file_material_entries(e);
      add_file_interaction_entries(e);
      add_file_feed_entries(e);
      add_internal_interaction_entries(e);
      add_internal_other_entries(e);
      return e;
    }
  } // namespace dem
} // namespace permeate
