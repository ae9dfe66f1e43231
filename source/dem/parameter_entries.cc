// The table of DEM parameter entries (see parameter_entries.h). Defaults are
// those of parameters.h; the documentation strings carry units and sources.
#include <permeate/dem/force_model.h>
#include <permeate/dem/parameter_entries.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace permeate
{
  namespace dem
  {
    namespace
    {
      std::string
      trimmed(const std::string &s)
      {
        const auto b = s.find_first_not_of(" \t\r\n");
        if (b == std::string::npos)
          return "";
        return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
      }

      std::string
      format(const double v)
      {
        char buffer[64];
        std::snprintf(buffer, sizeof(buffer), "%.10g", v);
        return buffer;
      }

      double
      parse_double(const std::string &name, const std::string &text)
      {
        const std::string t = trimmed(text);
        try
        {
          std::size_t  used = 0;
          const double v    = std::stod(t, &used);
          if (used == t.size())
            return v;
        }
        catch (const std::exception &)
        {
        }
        throw std::invalid_argument("DEM parameter '" + name + "': '" + text
                                    + "' is not a number.");
      }

      bool
      parse_bool(const std::string &name, const std::string &text)
      {
        std::string t;
        for (const char c : trimmed(text))
          t.push_back(
            static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
        if (t == "true" || t == "yes" || t == "1")
          return true;
        if (t == "false" || t == "no" || t == "0")
          return false;
        throw std::invalid_argument("DEM parameter '" + name + "': '" + text
                                    + "' is not true or false.");
      }

      template <typename Struct>
      ParameterEntry
      real_entry(const std::string &subsection,
                 const std::string &name,
                 Struct Parameters::*group,
                 double Struct::   *member,
                 const std::string &documentation)
      {
        ParameterEntry e;
        e.subsection    = subsection;
        e.name          = name;
        e.documentation = documentation;
        e.set           = [=](Parameters &p, const std::string &text)
        { (p.*group).*member = parse_double(name, text); };
        e.get = [=](const Parameters &p) { return format((p.*group).*member); };
        e.default_value = e.get(Parameters());
        return e;
      }

      template <typename Struct>
      ParameterEntry
      bool_entry(const std::string &subsection,
                 const std::string &name,
                 Struct Parameters::*group,
                 bool Struct::     *member,
                 const std::string &documentation)
      {
        ParameterEntry e;
        e.subsection    = subsection;
        e.name          = name;
        e.documentation = documentation;
        e.set           = [=](Parameters &p, const std::string &text)
        { (p.*group).*member = parse_bool(name, text); };
        e.get = [=](const Parameters &p)
        { return std::string((p.*group).*member ? "true" : "false"); };
        e.default_value = e.get(Parameters());
        return e;
      }

      template <typename Struct, typename Integer>
      ParameterEntry
      integer_entry(const std::string &subsection,
                    const std::string &name,
                    Struct Parameters::*group,
                    Integer Struct::  *member,
                    const std::string &documentation)
      {
        ParameterEntry e;
        e.subsection    = subsection;
        e.name          = name;
        e.documentation = documentation;
        e.set           = [=](Parameters &p, const std::string &text)
        {
          const std::string  t    = trimmed(text);
          std::size_t        used = 0;
          unsigned long long v    = 0;
          try
          {
            v = std::stoull(t, &used);
          }
          catch (const std::exception &)
          {
            used = 0;
          }
          if (t.empty() || used != t.size() || t[0] == '-'
              || v != static_cast<unsigned long long>(static_cast<Integer>(v)))
            throw std::invalid_argument("DEM parameter '" + name + "': '" + text
                                        + "' is not a non-negative integer.");
          (p.*group).*member = static_cast<Integer>(v);
        };
        e.get = [=](const Parameters &p)
        { return std::to_string((p.*group).*member); };
        e.default_value = e.get(Parameters());
        return e;
      }
    } // namespace

    std::vector<ParameterEntry>
    parameter_entries()
    {
      using P = Parameters;
      std::vector<ParameterEntry> e;

      {
        ParameterEntry f;
        f.subsection    = "";
        f.name          = "Forces";
        f.documentation = "Force models, comma separated: contact, van der "
                          "Waals, double layer, gravity. Models not named are "
                          "never constructed.";
        f.set           = [](Parameters &p, const std::string &text)
        { p.forces = split_model_list(text); };
        f.get = [](const Parameters &p)
        {
          std::string s;
          for (const auto &n : p.forces)
            s += (s.empty() ? "" : ", ") + n;
          return s;
        };
        f.default_value = f.get(Parameters());
        e.push_back(f);
      }

      const std::string M = "Material";
      e.push_back(real_entry(M,
                             "particle diameter",
                             &P::material,
                             &MaterialParameters::particle_diameter,
                             "Particle diameter d [m]; paper: 1.0 um."));
      e.push_back(real_entry(M,
                             "particle density",
                             &P::material,
                             &MaterialParameters::particle_density,
                             "Particle density [kg/m^3]; not in the paper "
                             "(polystyrene-like latex)."));
      e.push_back(real_entry(M,
                             "Young's modulus",
                             &P::material,
                             &MaterialParameters::youngs_modulus,
                             "Young's modulus E [Pa]; paper Table 1."));
      e.push_back(real_entry(M,
                             "Poisson ratio",
                             &P::material,
                             &MaterialParameters::poisson_ratio,
                             "Poisson ratio [-]; paper Table 1."));
      e.push_back(real_entry(M,
                             "depth",
                             &P::material,
                             &MaterialParameters::depth,
                             "Depth b [m] of the cylinder a 2D disk stands "
                             "for (contact line length of eq 17; sphere "
                             "formulas per unit depth); default d."));

      const std::string C = "Contact";
      {
        ParameterEntry law;
        law.subsection    = C;
        law.name          = "contact law";
        law.documentation = "linear (paper eqs 17-20) or Hertz.";
        law.set           = [](Parameters &p, const std::string &text)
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
            throw std::invalid_argument("DEM parameter 'contact law': '" + text
                                        + "' is not linear or Hertz.");
        };
        law.get = [](const Parameters &p)
        {
          return std::string(p.contact.law == ContactLaw::linear ? "linear"
                                                                 : "Hertz");
        };
        law.default_value = law.get(Parameters());
        e.push_back(law);
      }
      e.push_back(real_entry(C,
                             "friction coefficient",
                             &P::contact,
                             &ContactParameters::friction_coefficient,
                             "Coulomb friction coefficient [-]; paper "
                             "Table 1."));
      e.push_back(real_entry(C,
                             "damping ratio",
                             &P::contact,
                             &ContactParameters::damping_ratio,
                             "zeta in eta_n = 2 zeta sqrt(m* K_n); the "
                             "paper's eq 18 is zeta = 1 at a wall."));
      e.push_back(bool_entry(C,
                             "paper pair damping",
                             &P::contact,
                             &ContactParameters::paper_pair_damping,
                             "true: the dashpot of a particle pair uses the "
                             "particle mass as eq 18 is written (2 m*); "
                             "false: the effective mass m*."));
      e.push_back(real_entry(C,
                             "tangential stiffness ratio",
                             &P::contact,
                             &ContactParameters::tangential_ratio,
                             "c = K_s/K_n = eta_s/eta_n (eqs 19-20); not in "
                             "the paper."));
      e.push_back(real_entry(C,
                             "Hertz reference velocity",
                             &P::contact,
                             &ContactParameters::hertz_reference_velocity,
                             "Smallest impact speed [m/s] for the Hertz "
                             "contact-duration estimate."));

      const std::string D = "DLVO";
      e.push_back(real_entry(D,
                             "Hamaker constant",
                             &P::dlvo,
                             &DLVOParameters::hamaker_constant,
                             "A [J]; paper Table 1."));
      e.push_back(real_entry(D,
                             "zeta potential",
                             &P::dlvo,
                             &DLVOParameters::zeta_potential,
                             "Zeta potential [V] of particles and membrane; "
                             "paper Table 1."));
      e.push_back(real_entry(D,
                             "relative permittivity",
                             &P::dlvo,
                             &DLVOParameters::relative_permittivity,
                             "eps_r [-]; paper Table 1."));
      e.push_back(real_entry(D,
                             "electrolyte ionic valency",
                             &P::dlvo,
                             &DLVOParameters::valency,
                             "z [-]; paper Table 1."));
      e.push_back(real_entry(D,
                             "temperature",
                             &P::dlvo,
                             &DLVOParameters::temperature,
                             "T [K]; paper Table 1."));
      e.push_back(real_entry(D,
                             "electrolyte concentration",
                             &P::dlvo,
                             &DLVOParameters::electrolyte_concentration,
                             "[mol/L]; not in the paper: 1e-7 (pure water) "
                             "reproduces its Fig. 3 (double layer dominant "
                             "beyond about 20 nm)."));
      e.push_back(real_entry(D,
                             "minimum separation",
                             &P::dlvo,
                             &DLVOParameters::minimum_separation,
                             "H_min [m]: forces at max(H, H_min); "
                             "Israelachvili 2011: 0.165 nm."));
      e.push_back(real_entry(D,
                             "DLVO cutoff",
                             &P::dlvo,
                             &DLVOParameters::cutoff,
                             "Surface separation [m] beyond which DLVO "
                             "forces are zero."));
      e.push_back(real_entry(D,
                             "taper fraction",
                             &P::dlvo,
                             &DLVOParameters::taper_fraction,
                             "Fraction of the cutoff over which the force "
                             "tapers to zero."));
      e.push_back(bool_entry(D,
                             "lateral walls",
                             &P::dlvo,
                             &DLVOParameters::lateral_walls,
                             "Whether lateral walls also interact by DLVO."));

      const std::string G = "Gravity";
      {
        ParameterEntry g;
        g.subsection    = G;
        g.name          = "gravity";
        g.documentation = "Gravitational acceleration gx, gy, gz [m/s^2].";
        g.set           = [](Parameters &p, const std::string &text)
        {
          std::istringstream    in(text);
          std::string           item;
          int                   k = 0;
          std::array<double, 3> v{{0, 0, 0}};
          while (std::getline(in, item, ','))
          {
            if (k == 3)
              throw std::invalid_argument(
                "DEM parameter 'gravity': more than three components.");
            v[k++] = parse_double("gravity", item);
          }
          if (k < 2)
            throw std::invalid_argument(
              "DEM parameter 'gravity': give two or three components.");
          p.gravity.gravity = v;
        };
        g.get = [](const Parameters &p)
        {
          return format(p.gravity.gravity[0]) + ", "
                 + format(p.gravity.gravity[1]) + ", "
                 + format(p.gravity.gravity[2]);
        };
        g.default_value = g.get(Parameters());
        e.push_back(g);
      }
      e.push_back(real_entry(G,
                             "fluid density",
                             &P::gravity,
                             &GravityParameters::fluid_density,
                             "Fluid density for buoyancy [kg/m^3]."));

      const std::string I = "Integrator";
      e.push_back(real_entry(I,
                             "contact time fraction",
                             &P::integrator,
                             &IntegratorParameters::contact_time_fraction,
                             "Sub-step as a fraction of the contact "
                             "duration."));
      e.push_back(real_entry(I,
                             "maximum displacement fraction",
                             &P::integrator,
                             &IntegratorParameters::max_displacement_fraction,
                             "Largest displacement per sub-step as a "
                             "fraction of the smallest radius."));
      e.push_back(real_entry(I,
                             "neighbour skin",
                             &P::integrator,
                             &IntegratorParameters::neighbour_skin,
                             "Verlet-list skin [m]."));
      e.push_back(integer_entry(I,
                                "maximum sub-steps",
                                &P::integrator,
                                &IntegratorParameters::max_substeps,
                                "Safety limit of sub-steps per fluid step."));

      const std::string F = "Feed";
      e.push_back(bool_entry(F,
                             "enabled",
                             &P::feed,
                             &FeedParameters::enabled,
                             "Feed particles at the inlet and remove them at "
                             "the outlet."));
      e.push_back(real_entry(F,
                             "feed volume fraction",
                             &P::feed,
                             &FeedParameters::volume_fraction,
                             "phi [-] (area fraction in 2D)."));
      e.push_back(real_entry(F,
                             "inflow velocity",
                             &P::feed,
                             &FeedParameters::inflow_velocity,
                             "U [m/s] of fed particles (x direction)."));
      e.push_back(real_entry(F,
                             "feed x",
                             &P::feed,
                             &FeedParameters::feed_x,
                             "x of the feed plane [m]; paper: 1.0 um."));
      e.push_back(real_entry(F,
                             "outlet x",
                             &P::feed,
                             &FeedParameters::outlet_x,
                             "Removal plane [m]; negative: Lx."));
      e.push_back(real_entry(F,
                             "feed minimum gap",
                             &P::feed,
                             &FeedParameters::minimum_gap,
                             "Smallest surface gap [m] of a fed particle."));
      e.push_back(integer_entry(F,
                                "feed attempts",
                                &P::feed,
                                &FeedParameters::attempts,
                                "Random positions tried per particle and "
                                "step."));
      e.push_back(integer_entry(F,
                                "seed",
                                &P::feed,
                                &FeedParameters::seed,
                                "Seed of the feed's random numbers."));
      return e;
    }
  } // namespace dem
} // namespace permeate
