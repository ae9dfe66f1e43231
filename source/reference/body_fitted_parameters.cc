// The `Body-fitted particle' subsection of the parameter file; see
// include/permeate/reference/body_fitted_parameters.h.
#include <permeate/core/parameter_handler.h>
#include <permeate/reference/body_fitted_parameters.h>

namespace permeate
{
  namespace
  {
    using P = BodyFittedParameters;

    void
    add_body_fitted_particle_entries(ParameterTable<P> &t)
    {
      t.in("Body-fitted particle")
        .add(
          "Positions",
          &P::positions,
          "Particle centres [m] as `x, y' groups separated by semicolons (e.g. "
          "`10.5e-6, 3e-6; 5e-6, 3e-6'). Run mode `body-fitted particle': one "
          "mesh with this disk (diameter Particles/Diameter) cut out and one "
          "steady solve per position; convergence study: exactly one "
          "position. The disk must lie in the fluid, Minimum gap from every "
          "wall and side.")
        .add("Motion",
             &P::motion,
             "held: the disk is at rest (drag, lift, torque). prescribed: it "
             "moves with Velocity and Spin. free: force- and torque-free (with "
             "the external load): the velocity and spin that make the fluid's "
             "force plus External force and its torque plus External torque "
             "vanish.")
        .add("Velocity",
             &P::velocity,
             pattern::anything(),
             "Prescribed motion: translational velocity V = `vx, "
             "vy' [m/s] of the disk.")
        .add("Spin",
             &P::spin,
             pattern::real(),
             "Prescribed motion: angular velocity omega [rad/s] "
             "about e_z (counter-clockwise positive).")
        .add("External force",
             &P::external_force,
             pattern::anything(),
             "Free motion: external force `Fx, Fy' [N/m per unit "
             "depth] on the disk (e.g. its buoyant weight).")
        .add("External torque",
             &P::external_torque,
             pattern::real(),
             "Free motion: external torque [N m/m per unit "
             "depth] on the disk.")
        .add("Surface cells per diameter",
             &P::surface_cells,
             pattern::integer(4, 4096),
             "N, 4..4096: the cell size at the particle surface "
             "is d / N (before Mesh/Global refinements halve "
             "it).")
        .add("Pore cell size",
             &P::pore_cell_size,
             pattern::real(0),
             "Cell size [m] in the pore and within one pore "
             "width of its inlet and outlet planes (membrane "
             "pore), >= 0; 0: the pore width / 8.")
        .add("Far-field cell size",
             &P::far_cell_size,
             pattern::real(0),
             "Cell size [m] away from the particle and the pore, "
             ">= 0; 0: half the pore width (membrane pore), an "
             "eighth of the height (channel).")
        .add("Size growth",
             &P::size_growth,
             pattern::real(0.01, 10),
             "Growth of the cell size with the distance from the "
             "particle surface: h = d/N + growth x distance, in "
             "[0.01, 10].")
        .add("Minimum gap",
             &P::minimum_gap,
             pattern::real(0),
             "Smallest allowed distance [m] between the particle "
             "surface and any wall, side, inlet or outlet, "
             "> 0. The mesh is graded into narrower gaps (cells "
             "of about a quarter of the local gap).")
        .add("Particle-free reference",
             &P::particle_free_reference,
             "Also solve the scene without the particle on a "
             "mesh of the same sizes, and write its values as "
             "the first row of body_fitted.csv (x = y = nan), "
             "so that the rise caused by the particle is "
             "available.")
        .add("Free iterations",
             &P::free_max_iterations,
             pattern::integer(1, 1000),
             "Free motion with convection (Navier-Stokes): "
             "maximum outer quasi-Newton iterations on the "
             "particle velocity, 1..1000 (Stokes is solved "
             "exactly by linearity).")
        .add("Free tolerance",
             &P::free_tolerance,
             pattern::real(1e-16, 1),
             "Free motion with convection: stop when the "
             "non-dimensional net force and torque on the "
             "particle fall below this times the force on the "
             "held particle (or below it, if that is zero), in "
             "[1e-16, 1].");
    }
  } // namespace

  PERMEATE_PARAMETER_TABLE(BodyFittedParameters,
                           add_body_fitted_particle_entries)
} // namespace permeate
