// The force models of the paper (Ishigami et al. 2013):
//   ContactModel      Voigt spring-dashpot-slider, eqs 15-20 (+ Hertz option)
//   VanDerWaalsModel  eq 21
//   DoubleLayerModel  eqs 22-23
//   GravityModel      gravity with buoyancy (not used in the paper)
// In 2D every force is per unit depth: the paper's sphere formulas are
// divided by the depth b of the cylinder a disk stands for (doc/dem.md).
#pragma once

#include <permeate/dem/force_model.h>

namespace permeate
{
  namespace dem
  {
    /// Voigt model (paper eqs 15-20). Normal: F_n = K_n delta + eta_n
    /// d(delta)/dt along the normal; tangential: incremental spring
    /// e_s += K_s du_s (eq 19), dashpot eta_s du_s/dt (eq 20), Coulomb
    /// slider |F_s| <= mu |F_n|; torque r_i n x F_s.
    ///   linear: K_n = 2 b E / (3 (1 - nu^2)) (eq 17); per unit depth in 2D
    ///           K_n = 2 E / (3 (1 - nu^2)) [N/m^2].
    ///   Hertz:  F_n = 4/3 E* sqrt(R*) delta^(3/2), E* = E / (2 (1 - nu^2))
    ///           (same material on both sides), divided by b in 2D; the
    ///           dashpot and K_s use the tangent stiffness dF_n/d delta.
    ///   eta_n = 2 zeta sqrt(m* K_n) (eq 18 with the damping ratio zeta),
    ///   K_s = c K_n (eq 19), eta_s = c eta_n (eq 20).
    template <int dim>
    class ContactModel : public ForceModel<dim>
    {
    public:
      explicit ContactModel(const Parameters &parameters);

      static std::string
      name()
      {
        return "contact";
      }

      std::string
      model_name() const override
      {
        return name();
      }

      bool
      acts_on_pairs() const override
      {
        return true;
      }

      void
      pair_force(const Interaction<dim> &interaction,
                 Vector<dim>            &spring,
                 double                  dt,
                 InteractionForce<dim>  &result) const override;

      double
      pair_energy(const Interaction<dim> &interaction,
                  const Vector<dim>      &spring) const override;

      double
      critical_time(double effective_mass,
                    double effective_radius,
                    double rotational_factor) const override;

      std::string
      description() const override;

      /// Normal stiffness at overlap delta [N/m, N/m^2 per unit depth in 2D]
      /// (tangent stiffness for Hertz) and the normal force.
      double
      normal_stiffness(double delta, double effective_radius) const;

      double
      normal_elastic_force(double delta, double effective_radius) const;

      /// Undamped contact duration pi sqrt(m*/K_n) for the linear law; the
      /// Hertz estimate 2.87 (m*^2 / (R* E*^2 v))^(1/5) otherwise (m* per
      /// unit depth times b in 2D), at the impact speed v, or at the
      /// reference speed of the parameters if v <= 0.
      double
      contact_duration(double effective_mass,
                       double effective_radius,
                       double impact_speed = 0.0) const;

    private:
      ContactParameters contact;
      double            linear_stiffness; // K_n of the linear law
      double            hertz_modulus;    // E*
      double            depth_factor;     // 1/b in 2D, 1 in 3D
      double            depth;
    };

    /// Regularisation and cutoff shared by the DLVO models: the raw law is
    /// evaluated at max(H, H_min) and multiplied by a C1 taper that is 1
    /// below (1 - taper) H_cut and 0 beyond H_cut.
    struct DLVORange
    {
      double minimum_separation;
      double cutoff;
      double taper_start;

      explicit DLVORange(const DLVOParameters &p);

      double
      regularised(double gap) const;

      double
      taper(double gap) const;
    };

    /// What the two DLVO models share: the pair force is a law of the
    /// surface separation H and the Derjaguin radius R*, evaluated at the
    /// regularised separation max(H, H_min) and tapered to zero at the
    /// cutoff (DLVORange); it acts between particles and at the membrane
    /// faces (at the other walls only with `DLVO/Lateral walls'), along the
    /// line of centres; the energy is the untapered potential at the
    /// regularised separation. A derived model gives the law (raw_force,
    /// raw_energy) and its direction.
    template <int dim>
    class DLVOModel : public ForceModel<dim>
    {
    public:
      bool
      acts_on_pairs() const override
      {
        return true;
      }

      double
      range() const override
      {
        return dlvo_range.cutoff;
      }

      void
      pair_force(const Interaction<dim> &interaction,
                 Vector<dim>            &spring,
                 double                  dt,
                 InteractionForce<dim>  &result) const override;

      double
      pair_energy(const Interaction<dim> &interaction,
                  const Vector<dim>      &spring) const override;

      /// Raw (unregularised, uncut) magnitude of the law for separation
      /// @p gap and radius R*, per unit depth in 2D.
      virtual double
      raw_force(double gap, double effective_radius) const = 0;

      /// Regularised and cut magnitude.
      double
      force(double gap, double effective_radius) const;

    protected:
      /// @p attractive: the force on i points towards j (+normal).
      DLVOModel(const Parameters &parameters, bool attractive);

      /// The potential at the (already regularised) separation @p gap.
      virtual double
      raw_energy(double gap, double effective_radius) const = 0;

      bool      attractive;
      bool      lateral_walls;
      DLVORange dlvo_range;

    private:
      /// Whether the pair is one the DLVO forces act on.
      bool
      acts_on(const Interaction<dim> &interaction) const
      {
        return !interaction.with_wall || interaction.membrane || lateral_walls;
      }
    };

    /// van der Waals attraction, paper eq 21 in Derjaguin form
    /// F = A R* / (6 H^2), R* = r/2 for equal spheres (A r / (12 H^2)) and r
    /// at the membrane (A r / (6 H^2)); V = -A R* / (6 H). Units N (3D),
    /// N/m (2D: / b).
    template <int dim>
    class VanDerWaalsModel : public DLVOModel<dim>
    {
    public:
      explicit VanDerWaalsModel(const Parameters &parameters);

      static std::string
      name()
      {
        return "van der Waals";
      }

      std::string
      model_name() const override
      {
        return name();
      }

      std::string
      description() const override;

      /// A R* / (6 H^2), per unit depth in 2D. Attractive.
      double
      raw_force(double gap, double effective_radius) const override;

    private:
      double
      raw_energy(double gap, double effective_radius) const override;

      double hamaker;
      double depth_factor;
    };

    /// Double-layer repulsion at constant potential, paper eq 22:
    /// F = 4 pi R* kappa eps_r eps_0 zeta^2 exp(-kappa H) / (1 + exp(-kappa
    /// H)), i.e. 2 pi r ... for equal spheres and 4 pi r ... at the membrane;
    /// kappa from eq 23; V = 4 pi R* eps_r eps_0 zeta^2 ln(1 + exp(-kappa
    /// H)). Units N (3D), N/m (2D: / b).
    template <int dim>
    class DoubleLayerModel : public DLVOModel<dim>
    {
    public:
      explicit DoubleLayerModel(const Parameters &parameters);

      static std::string
      name()
      {
        return "double layer";
      }

      std::string
      model_name() const override
      {
        return name();
      }

      std::string
      description() const override;

      double
      raw_force(double gap, double effective_radius) const override;

      double
      kappa() const
      {
        return debye_kappa;
      }

    private:
      double
      raw_energy(double gap, double effective_radius) const override;

      double prefactor; // 4 pi kappa eps_r eps_0 zeta^2 (times 1/b in 2D)
      double debye_kappa;
      double energy_prefactor; // 4 pi eps_r eps_0 zeta^2 (/ b)
    };

    /// Gravity with buoyancy, F = (rho_p - rho_f) V g (per unit depth in 2D
    /// through the mass per unit depth).
    template <int dim>
    class GravityModel : public ForceModel<dim>
    {
    public:
      explicit GravityModel(const Parameters &parameters);

      static std::string
      name()
      {
        return "gravity";
      }

      std::string
      model_name() const override
      {
        return name();
      }

      bool
      acts_on_bodies() const override
      {
        return true;
      }

      Vector<dim>
      body_force(const Particle<dim> &particle) const override;

      std::string
      description() const override;

    private:
      Vector<dim> gravity;
      double      fluid_density;
    };
  } // namespace dem
} // namespace permeate
