// Parameters, registry and input: validate() names the offending parameter
// and its range; the registry builds only the models named (case and blanks
// ignored), rejects unknown names listing the known ones, and rejects
// duplicates; gravity with buoyancy; motion types; particles from a
// parameter string and from a CSV file; a basic 3D run; the text table of
// parameter entries for the ParameterHandler glue.
#include <permeate/dem/force_models.h>
#include <permeate/dem/parameter_entries.h>
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace permeate::dem;

namespace
{
  template <typename F>
  std::string
  error_of(F &&f)
  {
    try
    {
      f();
    }
    catch (const std::invalid_argument &e)
    {
      return e.what();
    }
    return "";
  }
} // namespace

int
main()
{
  dem_test::Checker check;
  Parameters        defaults;
  check.truth("defaults validate",
              error_of([&] { defaults.validate(); }).empty());
  check.close("default E (Table 1)",
              defaults.material.youngs_modulus,
              3.83e9,
              0);
  check.close("default zeta potential (Table 1)",
              defaults.dlvo.zeta_potential,
              -0.040,
              0);

  struct Bad
  {
    const char *name;
    void (*set)(Parameters &);
  };
  const Bad bad[] = {
    {"Poisson ratio", [](Parameters &p) { p.material.poisson_ratio = 0.6; }},
    {"damping ratio", [](Parameters &p) { p.contact.damping_ratio = -1; }},
    {"electrolyte concentration",
     [](Parameters &p) { p.dlvo.electrolyte_concentration = 0; }},
    {"DLVO cutoff", [](Parameters &p) { p.dlvo.cutoff = 1e-11; }},
    {"feed volume fraction", [](Parameters &p) { p.feed.volume_fraction = 1; }},
    {"contact time fraction",
     [](Parameters &p) { p.integrator.contact_time_fraction = 0; }},
    {"depth", [](Parameters &p) { p.material.depth = -1; }},
  };
  for (const Bad &b : bad)
  {
    Parameters p = defaults;
    b.set(p);
    const std::string message = error_of([&] { p.validate(); });
    std::printf("  %s -> \"%s\"\n", b.name, message.c_str());
    check.truth(std::string("invalid ") + b.name
                  + " throws, naming it and its range",
                message.find(b.name) != std::string::npos
                  && message.find("must be") != std::string::npos);
  }

  // Registry.
  const auto models = create_force_models<2>(
    split_model_list("Contact,  van der waals , double_layer"), defaults);
  check.truth("three models from a list, case and blanks ignored",
              models.size() == 3 && models[0]->model_name() == "contact"
                && models[1]->model_name() == "van der Waals"
                && models[2]->model_name() == "double layer");
  const std::string unknown = error_of(
    [&] {
      create_force_models<2>({"contact", "lubrication"}, defaults);
    });
  std::printf("  unknown model -> \"%s\"\n", unknown.c_str());
  check.truth("unknown model rejected, known ones listed",
              unknown.find("lubrication") != std::string::npos
                && unknown.find("'van der Waals'") != std::string::npos
                && unknown.find("'gravity'") != std::string::npos);
  check.truth("duplicate model rejected",
              !error_of(
                 [&] {
                   create_force_models<2>({"contact", "CONTACT"}, defaults);
                 })
                 .empty());

  // Only the named models are active.
  MembraneGeometry<2> g;
  {
    Parameters p = defaults;
    p.forces     = {};
    ParticleSystem<2> s(p, g);
    check.truth("no model named: none active", s.active_model_names().empty());
    check.truth("summary says none",
                s.summary().find("none") != std::string::npos);
  }
  {
    Parameters p = defaults;
    p.forces     = {"gravity"};
    ParticleSystem<2> s(p, g);
    Particle<2>       q;
    q.position = Vector<2>(2e-6, 3e-6);
    s.add_particle(q);
    s.evaluate_forces();
    const double r = 0.5e-6;
    check.truth("gravity only", s.active_model_names().size() == 1);
    check.close("gravity with buoyancy per unit depth (rho_p - rho_f) pi r^2 g",
                s.particles()[0].dem_force(1),
                (1050.0 - 1000.0) * 3.14159265358979323846 * r * r * -9.81,
                1e-12);
  }

  // Motion types: prescribed moves at its velocity, fixed stays.
  {
    Parameters          p = defaults;
    MembraneGeometry<2> c;
    c.has_membrane = false;
    ParticleSystem<2> s(p, c);
    Particle<2>       a, b;
    a.position = Vector<2>(2e-6, 3e-6);
    a.motion   = MotionType::prescribed;
    a.velocity = Vector<2>(1.0, 0.0);
    b.position = Vector<2>(4e-6, 3e-6);
    b.motion   = MotionType::fixed;
    b.velocity = Vector<2>(5.0, 0.0); // ignored
    s.add_particle(a);
    s.add_particle(b);
    s.advance(1e-7);
    check.close("prescribed particle moved v dt",
                s.particles()[0].position(0),
                2e-6 + 1e-7,
                1e-12);
    check.close("fixed particle held", s.particles()[1].position(0), 4e-6, 0);
  }

  // The force budget stays aligned with the particles when some leave at
  // the outlet and others are fed.
  {
    Parameters p           = defaults;
    p.forces               = {"gravity", "contact"};
    p.feed.enabled         = true;
    p.feed.volume_fraction = 0.15;
    MembraneGeometry<2> c;
    c.has_membrane = false;
    ParticleSystem<2> s(p, c);
    for (const double x : {10e-6, 20.9e-6, 12e-6, 20.95e-6, 14e-6})
    {
      Particle<2> q;
      q.position = Vector<2>(x, 3e-6);
      q.velocity = Vector<2>(1.0, 0.0);
      q.radius   = x > 20e-6 ? 0.4e-6 : 0.5e-6; // different gravity
      s.add_particle(q);
    }
    bool aligned = true, removed = false;
    for (int step = 0; step < 300; ++step)
    {
      s.advance(1.88e-8);
      removed = removed || s.feed_statistics().n_removed_outlet > 0;
      for (std::size_t k = 0; k < s.particles().size(); ++k)
        aligned = aligned && s.model_forces(0).size() == s.particles().size()
                  && (s.model_forces(0)[k] + s.model_forces(1)[k]
                      - s.particles()[k].dem_force)
                         .norm()
                       <= 1e-12 * s.particles()[k].dem_force.norm();
    }
    std::printf("  budget: aligned %d, removed %d, fed %llu\n",
                aligned,
                removed,
                static_cast<unsigned long long>(s.feed_statistics().n_fed));
    check.truth("budget aligned with particles after removal and feed",
                aligned && removed && s.feed_statistics().n_fed > 0);
  }

  // Particles from a parameter string and a CSV file.
  {
    const auto list
      = parse_particle_list<2>("1e-6, 2e-6; 3e-6, 4e-6, 0.5, -0.5",
                               defaults.material);
    check.truth("parameter string: two particles",
                list.size() == 2 && list[1].velocity(1) == -0.5
                  && list[0].position(1) == 2e-6 && list[0].radius == 0.5e-6);
    const std::string file = "dem_particles_test.csv";
    {
      std::ofstream out(file);
      out << "id,x,y,vx,vy,omega,radius,density,motion\n"
          << "7,1e-6,2e-6,1,0,1000,0.4e-6,2000,free\n"
          << "# comment line\n"
          << "8,3e-6,2e-6,,,,,,fixed\n";
    }
    const auto csv = read_particles_csv<2>(file, defaults.material);
    check.truth("CSV: two particles with their columns and defaults",
                csv.size() == 2 && csv[0].id == 7 && csv[0].radius == 0.4e-6
                  && csv[0].density == 2000
                  && csv[0].angular_velocity(0) == 1000
                  && csv[1].motion == MotionType::fixed
                  && csv[1].radius == 0.5e-6 && csv[1].mass > 0);
    std::remove(file.c_str());
  }

  // 3D: a short run with all models in the membrane geometry.
  {
    Parameters p = defaults;
    p.forces     = {"contact", "van der Waals", "double layer", "gravity"};
    MembraneGeometry<3> g3;
    ParticleSystem<3>   s(p, g3);
    for (int k = 0; k < 8; ++k)
    {
      Particle<3> q;
      q.position
        = Vector<3>(1e-6 + 1.05e-6 * (k % 4), 1e-6 + 2e-6 * (k / 4), 3e-6);
      q.velocity = Vector<3>(1.0, 0.0, 0.1);
      s.add_particle(q);
    }
    for (int step = 0; step < 100; ++step)
      s.advance(1.88e-8);
    bool finite = true;
    for (const auto &q : s.particles())
      finite = finite && q.position.allFinite() && q.velocity.allFinite();
    check.truth("3D run finite", finite);
    check.less("3D run: max overlap / r",
               s.contact_statistics().max_overlap_fraction,
               0.01);
  }
  // Parameter entries: unique names, defaults round-trip, text parsing
  // errors name the entry, range errors come from validate().
  {
    const auto entries = parameter_entries();
    std::printf("  %zu parameter entries\n", entries.size());
    bool unique = true, round_trip = true;
    for (std::size_t a = 0; a < entries.size(); ++a)
    {
      for (std::size_t b = a + 1; b < entries.size(); ++b)
        unique = unique
                 && !(entries[a].subsection == entries[b].subsection
                      && entries[a].name == entries[b].name);
      Parameters p;
      entries[a].set(p, entries[a].default_value);
      round_trip = round_trip && entries[a].get(p) == entries[a].default_value
                   && error_of([&] { p.validate(); }).empty();
    }
    check.truth("entries: unique (subsection, name)", unique);
    check.truth("entries: every default parses back to itself and validates",
                round_trip && entries.size() > 30);
    Parameters p;
    for (const auto &e : entries)
    {
      if (e.name == "Young's modulus")
      {
        const std::string m = error_of([&] { e.set(p, "stiff"); });
        check.truth("entries: 'stiff' for Young's modulus rejected, named",
                    m.find("Young's modulus") != std::string::npos);
        e.set(p, "1e6");
      }
      if (e.name == "Forces")
        e.set(p, "contact, double layer");
      if (e.name == "contact law")
        e.set(p, "Hertz");
      if (e.name == "Seed")
        e.set(p, "18446744073709551615");
      if (e.name == "Volume fraction") // Particles/Feed: the feed's phi
        e.set(p, "1.5");
    }
    check.truth("entries: values set from text",
                p.material.youngs_modulus == 1e6 && p.forces.size() == 2
                  && p.contact.law == ContactLaw::hertz
                  && p.feed.seed == 18446744073709551615ull);
    check.truth("entries: out-of-range text value caught by validate()",
                error_of([&] { p.validate(); }).find("feed volume fraction")
                  != std::string::npos);
  }
  return check.result();
}
