// Basic types of the DEM core: fixed-size Eigen vectors and the
// dimension-dependent representation of angular quantities.
//
// In 2D a particle rotates about the out-of-plane axis only, so angular
// velocity and torque are 1-component vectors (the z component); in 3D they
// are 3-vectors. Units: SI throughout (m, s, kg, N, rad/s).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>

namespace permeate
{
  namespace dem
  {
    template <int dim>
    using Vector = Eigen::Matrix<double, dim, 1>;

    /// Number of rotational degrees of freedom: 1 in 2D, 3 in 3D.
    template <int dim>
    constexpr int rotational_dim = (dim == 2 ? 1 : 3);

    template <int dim>
    using AngularVector = Eigen::Matrix<double, rotational_dim<dim>, 1>;

    /// Velocity of a point at offset @p r from the centre of a body rotating
    /// with angular velocity @p w: w x r.
    inline Vector<2>
    rotation_velocity(const AngularVector<2> &w, const Vector<2> &r)
    {
      return Vector<2>(-w(0) * r(1), w(0) * r(0));
    }

    inline Vector<3>
    rotation_velocity(const AngularVector<3> &w, const Vector<3> &r)
    {
      return w.cross(r);
    }

    /// Moment of a force @p f applied at offset @p r: r x f (the z component
    /// in 2D).
    inline AngularVector<2>
    moment(const Vector<2> &r, const Vector<2> &f)
    {
      AngularVector<2> m;
      m(0) = r(0) * f(1) - r(1) * f(0);
      return m;
    }

    inline AngularVector<3>
    moment(const Vector<3> &r, const Vector<3> &f)
    {
      return r.cross(f);
    }

    /// Particle identifiers are unique, never reused, and define the
    /// canonical order in which interactions are summed (determinism).
    using ParticleId = std::uint64_t;
  } // namespace dem
} // namespace permeate
