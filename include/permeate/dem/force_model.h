// The interface every DEM force model implements, and the registry that
// builds the models a scene names (`DEM/Forces'): a model registers itself
// under its name in its own .cc file (PERMEATE_REGISTER_PLUGIN with a
// ForceModelPlugin, see source/dem/force_models.cc), and nothing else lists
// the models.
//
// A model acts on particle pairs and particle-wall pairs through an
// Interaction (geometry and kinematics of the pair, computed once and shared
// by all models) and/or on single particles (body forces). A model the scene
// does not name is never constructed and costs nothing.
#pragma once

#include <permeate/core/plugin_registry.h>
#include <permeate/dem/parameters.h>
#include <permeate/dem/particle.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace permeate
{
  namespace dem
  {
    /// Geometry and kinematics of one particle-particle (i, j) or
    /// particle-wall (i, wall) interaction.
    template <int dim>
    struct Interaction
    {
      /// Unit vector from the centre of i towards j (or the wall point).
      Vector<dim> normal;
      /// Surface separation H [m]; negative: overlap.
      double gap;
      double radius_i;
      /// Radius of j; 0 for a wall.
      double radius_j;
      /// Derjaguin radius R* = r_i r_j / (r_i + r_j), r_i at a wall [m].
      double effective_radius;
      /// m* = m_i m_j / (m_i + m_j), m_i at a wall (per unit depth in 2D).
      double effective_mass;
      /// Velocity of i's surface point relative to j's at the contact point.
      Vector<dim> relative_velocity;
      bool        with_wall;
      /// The partner does not move with the forces (a wall, a fixed or a
      /// prescribed particle): m* is then the mass of i.
      bool rigid_partner;
      /// At a wall: whether it is a membrane surface (DLVO acts).
      bool membrane;
    };

    template <int dim>
    struct InteractionForce
    {
      /// Force on i (j receives the opposite).
      Vector<dim>        force_on_i;
      AngularVector<dim> torque_on_i;
      AngularVector<dim> torque_on_j;

      void
      set_zero()
      {
        force_on_i.setZero();
        torque_on_i.setZero();
        torque_on_j.setZero();
      }
    };

    template <int dim>
    class ForceModel
    {
    public:
      virtual ~ForceModel() = default;

      /// The name by which the parameter file selects the model.
      virtual std::string
      model_name() const = 0;

      /// Whether the model acts between particles and walls / pairs.
      virtual bool
      acts_on_pairs() const
      {
        return false;
      }

      /// Largest surface separation [m] at which the pair force is non-zero
      /// (0 for contact).
      virtual double
      range() const
      {
        return 0.0;
      }

      /// Pair force. @p spring is the accumulated tangential displacement of
      /// the pair (only models with history touch it); @p dt the increment
      /// of time since the last evaluation (0: re-evaluation at the same
      /// state, history must not advance).
      virtual void
      pair_force(const Interaction<dim> & /*interaction*/,
                 Vector<dim> & /*spring*/,
                 double /*dt*/,
                 InteractionForce<dim> &result) const
      {
        result.set_zero();
      }

      /// Potential energy stored in the pair [J, or J/m in 2D].
      virtual double
      pair_energy(const Interaction<dim> & /*interaction*/,
                  const Vector<dim> & /*spring*/) const
      {
        return 0.0;
      }

      /// Whether the model applies a body force to each particle.
      virtual bool
      acts_on_bodies() const
      {
        return false;
      }

      virtual Vector<dim>
      body_force(const Particle<dim> & /*particle*/) const
      {
        return Vector<dim>::Zero();
      }

      /// Shortest time scale the model imposes on the sub-step for a contact
      /// of effective mass m* and radius R* (+inf: none).
      virtual double
      critical_time(double /*effective_mass*/,
                    double /*effective_radius*/,
                    double /*rotational_factor*/) const
      {
        return std::numeric_limits<double>::infinity();
      }

      /// One line describing the model and its derived constants.
      virtual std::string
      description() const = 0;
    };

    /// A registered force model: the name `DEM/Forces' uses, one line on
    /// what it computes, and how to build it from the DEM parameters.
    template <int dim>
    struct ForceModelPlugin
    {
      std::string name;
      std::string description;
      std::function<std::unique_ptr<ForceModel<dim>>(const Parameters &)>
        create;
    };

    /// The names of the registered models, in alphabetical order.
    std::vector<std::string>
    known_force_model_names();

    /// Builds the models named (case-insensitive, blanks and underscores
    /// read as one space, each at most once), in the order named. Throws
    /// std::invalid_argument for an unknown name, listing the known ones.
    template <int dim>
    std::vector<std::unique_ptr<ForceModel<dim>>>
    create_force_models(const std::vector<std::string> &names,
                        const Parameters               &parameters);

    /// Splits "contact, van der Waals, double layer" at commas.
    std::vector<std::string>
    split_model_list(const std::string &list);
  } // namespace dem
} // namespace permeate
