// The `Particles' subsection of the parameter file and its translation into
// the DEM's plain parameter structs (include/permeate/dem/parameters.h).
#include <permeate/core/input_error.h>
#include <permeate/core/parameter_handler.h>
#include <permeate/coupling/particle_parameters.h>
#include <permeate/dem/force_model.h>

#include <cmath>

namespace permeate
{
  namespace
  {
    using P = ParticleParameters;

    /// `Initial particles': `x, y' or `x, y, vx, vy' groups separated by
    /// semicolons.
    void
    read_initial_particles(P &p, const std::string &text)
    {
      p.initial.clear();
      for (const std::string &group : entry_text::list_items(text, ';'))
      {
        if (group.empty())
          continue;
        const auto v = entry_text::list_items(group);
        if (v.size() != 2 && v.size() != 4)
          throw std::invalid_argument(
            "parameter 'Initial particles': each particle is `x, y' or `x, "
            "y, vx, vy' [m, m/s]; got `"
            + group + "'");
        std::array<double, 4> x = {{0, 0, 0, 0}};
        for (unsigned int i = 0; i < v.size(); ++i)
          x[i] = entry_text::parse_double("Initial particles", v[i]);
        p.initial.push_back(x);
      }
    }

    std::string
    join_initial_particles(const P &p)
    {
      return entry_text::joined(
        p.initial, [](const auto &x) { return entry_text::to_text(x); }, "; ");
    }

    /// The entries of the DEM table (include/permeate/dem/parameter_entries.h)
    /// in its subsection @p subsection of `Particles', in the table's order,
    /// as entries of the particles' table that set ParticleParameters::dem.
    void
    add_dem_entries(ParameterTable<P> &t, const std::string &subsection)
    {
      // Built once for the three subsections that lift from it.
      static const std::vector<dem::ParameterEntry> dem_entries
        = dem::parameter_entries();
      t.in(subsection.empty() ? "Particles" : "Particles/" + subsection);
      for (const auto &e : dem_entries)
        if (e.in_parameter_file && e.subsection == subsection)
        {
          t.add(
            e.name,
            e.documentation,
            e.pattern,
            [set = e.set](P &p, const std::string &text) { set(p.dem, text); },
            [get = e.get](const P &p) { return get(p.dem); });
          if (e.check)
            t.checked_by([check = e.check](const P &p, const std::string &path)
                         { check(p.dem, path); });
        }
    }
    void
    add_dem_entries(ParameterTable<P> &t)
    {
      add_dem_entries(t, "DEM");
      add_dem_entries(t, "Feed");
    }

    void
    add_particles_entries(ParameterTable<P> &t)
    {
      t.in("Particles")
        .add("Initial particles",
             "Particles present at t = 0, as `x, y' or `x, y, "
             "vx, vy' [m, m/s] groups separated by semicolons "
             "(e.g. `3e-6, 3e-6; 4e-6, 2e-6'). Empty: none. Each "
             "must be finite and lie in the fluid, touching but "
             "not overlapping walls, the membrane or another "
             "particle (tolerance 1e-9 of the diameter). A "
             "scene with no particle and no feed runs no particle "
             "code.",
             pattern::anything(),
             read_initial_particles,
             join_initial_particles)
        .add("Initial particle file",
             &P::initial_file,
             pattern::anything(),
             "CSV file of initial particles (columns as the DEM "
             "reader documents: x,y[,vx,vy,...]); empty: none. "
             "Read and checked before the run as `Initial "
             "particles' are: finite, in the fluid, not "
             "overlapping a wall, the membrane or each other "
             "(beyond 1e-9 of the diameter).")
        .add("Outlet removal distance",
             &P::outlet_removal_distance,
             pattern::real(-1),
             "Particles are removed when their centre comes "
             "within this distance [m] of the outlet x = L; -1: "
             "one diameter; otherwise >= one diameter. The immersed "
             "forcing must not reach "
             "the open (do-nothing) outlet, where it drives a "
             "spurious flow: keep it >= one diameter plus a cell "
             "(measured: a phi = 0.15 run at dt/2 blew up with "
             "particles removed only at x = L).");
      // Diameter and Density: the DEM table.
      add_dem_entries(t, "");
      t.add(
        "Motion",
        "free: the particles move under the hydrodynamic "
        "and DEM forces; fixed: held in place (forces still "
        "computed and reported), e.g. for drag validation; "
        "prescribed: each moves with its initial velocity "
        "(forces computed and reported).",
        pattern::selection("free|fixed|prescribed"),
        [](P &p, const std::string &text)
        {
          p.fixed      = entry_text::trimmed(text) == "fixed";
          p.prescribed = entry_text::trimmed(text) == "prescribed";
        },
        [](const P &p)
        {
          return std::string(p.fixed        ? "fixed"
                             : p.prescribed ? "prescribed"
                                            : "free");
        });
    }

    void
    add_coupling_entries(ParameterTable<P> &t)
    {
      t.in("Particles/Coupling")
        .add("Nitsche penalty",
             &P::nitsche_penalty,
             pattern::real(1),
             "gamma_N of the Nitsche term gamma_N nu / h "
             "(u - u_p, v) that imposes the particle's rigid "
             "motion on its surface, in [1, 1e6] (non-dimensional). "
             "It must exceed the inverse-inequality constant of "
             "the velocity element: 30 = 5 k (k + 1) for Q2, "
             "as deal.II's step-85 (doc/coupling.md: the drag "
             "changes by < 1e-3 between 20 and 80).")
        .range(1, 1e6, "")
        .add("Ghost penalty velocity",
             &P::ghost_penalty_velocity,
             pattern::real(0),
             "gamma_u of the velocity ghost penalty on the "
             "faces of cut cells (jumps of the normal "
             "derivatives, fluid/ghost_penalty.cc), in [0, 1e6]. "
             "0.3 (with the pressure's 0.3): smaller pressure kicks "
             "when a moving particle's surface crosses mesh vertices "
             "at small time steps (the single passage at dt/4 of the "
             "paper's: at most 0.56% of the TMP, against 31% with "
             "0.1; not yet below 0.2%), drag within 2e-4 "
             "(doc/coupling.md, \"Kicks at small time steps\").")
        .range(0, 1e6, "")
        .add("Ghost penalty pressure",
             &P::ghost_penalty_pressure,
             pattern::real(0),
             "gamma_p of the pressure ghost penalty, in [0, 1e6]. "
             "Mainly this one removes the pressure jumps; "
             "alone at 1 (velocity 0.1) it costs 2% of drag.")
        .range(0, 1e6, "")
        .add("Extension factor",
             &P::extension_factor,
             pattern::real(1),
             "The cells within delta = factor x |V| dt inside "
             "a particle's surface stay active (their solution "
             "is the ghost-penalty extension of the flow), so "
             "that the fluid the particle uncovers in the next "
             "two steps has a BDF history; in [1, 1000] (2 covers BDF2 "
             "at constant velocity).")
        .range(1, 1e3, "")
        .add_named(
          "Extension region",
          &P::extend_whole_body,
          {{false, "strip"}, {true, "body"}},
          "Which cells inside a particle stay active, their solution the "
          "ghost-penalty extension of the flow (the others are inactive: "
          "their DoFs take the rigid motion). strip: those within the "
          "Extension factor's delta of the surface. body: every cell inside "
          "a particle, so that no DoF changes between active and inactive "
          "as the particle moves; with Ghost penalty band the held "
          "particle's solution is then continuous in its position "
          "(coupling.position_continuity), but its drag error stalls near "
          "1e-3 at d/h = 8 and 16 and the pressure kicks of a moving "
          "particle at small steps remain (doc/coupling.md, \"Kicks at "
          "small time steps\"). strip is the default.")
        .add("Ghost penalty band",
             &P::ghost_penalty_band,
             pattern::real(0),
             "Width [cells] of a band of fluid cells outside the particle "
             "surfaces whose faces also carry the ghost penalty, with a "
             "weight falling linearly from 1 at the surface to 0 at the "
             "band's edge, in [0, 4]. 0: only the faces of cut and "
             "extension cells (at full weight). A band makes the discrete "
             "solution continuous in the particle position where a surface "
             "passes through mesh vertices (doc/coupling.md).")
        .range(0, 4, "");
    }
  } // namespace

  PERMEATE_PARAMETER_TABLE(ParticleParameters,
                           add_particles_entries,
                           add_coupling_entries,
                           add_dem_entries)

  void
  ParticleParameters::validate() const
  {
    using input::fail;
    using input::num;
    using input::require_range;
    const auto  &m = dem.material;
    const double d = m.particle_diameter;
    // Relative tolerance of the diameter, as the scene's contact checks
    // (simulator/parameter_checks.cc).
    constexpr double contact_tolerance = 1e-9;
    if (outlet_removal_distance != -1
        && !(std::isfinite(outlet_removal_distance)
             && outlet_removal_distance >= d * (1 - contact_tolerance)))
      fail("Particles/Outlet removal distance",
           num(outlet_removal_distance)
             + " m; allowed: -1 (one diameter) or at least one particle "
               "diameter (d = "
             + num(d)
             + " m), so that the immersed forcing never reaches the open "
               "outlet");
    // The ranges the table states next to the entries.
    check_entries(parameter_table(), *this);
    require_range("Particles/DEM/Depth",
                  m.depth,
                  1e-6 * d,
                  1e6 * d,
                  "m, within a factor 1e6 of the particle diameter");
    for (const double g : dem.gravity.gravity)
      require_range("Particles/DEM/Gravity", g, -1e6, 1e6, "m/s^2");
  }
} // namespace permeate
