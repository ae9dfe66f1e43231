// State of one DEM particle: a disk (2D) or a sphere (3D).
//
// 2D convention: a disk stands for a cylinder of the depth b given in the
// parameters, and every extensive quantity is PER UNIT DEPTH:
//   mass     m = rho pi r^2          [kg/m]
//   inertia  I = m r^2 / 2           [kg m]   (solid cylinder about its axis)
//   force    [N/m], torque [N m/m] = [N]
// so that the hydrodynamic force of a 2D flow solver (per unit depth) can be
// added directly. In 3D: m = rho 4/3 pi r^3 [kg], I = 2/5 m r^2 [kg m^2],
// force [N], torque [N m].
#pragma once

#include <permeate/dem/types.h>

#include <array>

namespace permeate
{
  namespace dem
  {
    enum class MotionType
    {
      free,      ///< integrated from the forces
      fixed,     ///< held in place; forces still computed and reported
      prescribed ///< moves with its given (constant) velocity and spin
    };

    /// Largest number of wall bodies a geometry has (see Walls): the
    /// membrane's blocks around up to 8 pores (9; geometry's max_pores)
    /// and a wall on each side of the box (2 dim).
    template <int dim>
    constexpr unsigned int max_wall_bodies = 9 + 2 * dim;

    template <int dim>
    struct Particle
    {
      // Members used in the pair loop come first, so that they share the
      // first two cache lines (the 1e4-particle sub-step is memory bound).
      ParticleId         id               = 0;
      double             radius           = 0.5e-6;
      Vector<dim>        position         = Vector<dim>::Zero();
      Vector<dim>        velocity         = Vector<dim>::Zero();
      AngularVector<dim> angular_velocity = AngularVector<dim>::Zero();
      /// Mass and moment of inertia; set by set_mass_from_density().
      double     mass   = 0.0;
      MotionType motion = MotionType::free;

      /// Sum of all active DEM force models at the last evaluation (output).
      Vector<dim>        dem_force  = Vector<dim>::Zero();
      AngularVector<dim> dem_torque = AngularVector<dim>::Zero();

      double inertia = 0.0;
      double density = 1050.0;

      /// Whether the particle touched another particle or a wall (overlap)
      /// at any sub-step of the last advance() call.
      bool contacted = false;

      /// Impulse of the DEM forces over the last advance() call [N s/m in
      /// 2D] (the time integral the velocity-Verlet kicks applied): the
      /// flow coupling divides it by the step to get the mean DEM force.
      Vector<dim>        dem_impulse         = Vector<dim>::Zero();
      AngularVector<dim> dem_angular_impulse = AngularVector<dim>::Zero();

      /// Hydrodynamic force and torque handed in by the flow coupling, held
      /// constant over one advance() call.
      Vector<dim>        hydrodynamic_force  = Vector<dim>::Zero();
      AngularVector<dim> hydrodynamic_torque = AngularVector<dim>::Zero();

      /// Accumulated tangential spring displacement of the contact with each
      /// wall body [m] (contact history; particle-particle history is kept
      /// by the ParticleSystem, keyed by the pair of ids).
      std::array<Vector<dim>, max_wall_bodies<dim>> wall_springs
        = zero_springs();

      /// Bit b set: in contact with wall body b at the last evaluation.
      std::uint32_t wall_contacts = 0;

      static std::array<Vector<dim>, max_wall_bodies<dim>>
      zero_springs()
      {
        std::array<Vector<dim>, max_wall_bodies<dim>> s;
        for (auto &v : s)
          v.setZero();
        return s;
      }

      /// m and I from radius and density (per unit depth in 2D).
      void
      set_mass_from_density()
      {
        constexpr double pi = 3.14159265358979323846;
        if constexpr (dim == 2)
        {
          mass    = density * pi * radius * radius;
          inertia = 0.5 * mass * radius * radius;
        }
        else
        {
          mass    = density * 4.0 / 3.0 * pi * radius * radius * radius;
          inertia = 0.4 * mass * radius * radius;
        }
      }

      /// Volume (area in 2D) of the particle.
      double
      volume() const
      {
        constexpr double pi = 3.14159265358979323846;
        if constexpr (dim == 2)
          return pi * radius * radius;
        else
          return 4.0 / 3.0 * pi * radius * radius * radius;
      }
    };
  } // namespace dem
} // namespace permeate
