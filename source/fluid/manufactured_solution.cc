// Manufactured solutions; see include/permeate/fluid/manufactured_solution.h.
#include <permeate/core/input_error.h>
#include <permeate/fluid/manufactured_solution.h>

#include <cmath>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    /// Stream function psi = sin(pi x) sin(pi y):
    ///   u = ( pi sin(pi x) cos(pi y), -pi cos(pi x) sin(pi y) ),
    ///   p = cos(pi x) sin(pi y),
    /// steady; lap u = -2 pi^2 u and
    ///   (u.grad)u = pi^3 ( sin(pi x) cos(pi x), sin(pi y) cos(pi y) ).
    class TrigSolution : public ManufacturedSolution<2>
    {
    public:
      Tensor<1, 2>
      velocity(const Point<2> &x, double) const override
      {
        const double a = numbers::PI * x[0], b = numbers::PI * x[1];
        return Tensor<1, 2>({numbers::PI * std::sin(a) * std::cos(b),
                             -numbers::PI * std::cos(a) * std::sin(b)});
      }

      Tensor<2, 2>
      velocity_gradient(const Point<2> &x, double) const override
      {
        const double a = numbers::PI * x[0], b = numbers::PI * x[1];
        const double pi2 = numbers::PI * numbers::PI;
        Tensor<2, 2> g;
        g[0][0] = pi2 * std::cos(a) * std::cos(b);
        g[0][1] = -pi2 * std::sin(a) * std::sin(b);
        g[1][0] = pi2 * std::sin(a) * std::sin(b);
        g[1][1] = -pi2 * std::cos(a) * std::cos(b);
        return g;
      }

      double
      pressure(const Point<2> &x, double) const override
      {
        return std::cos(numbers::PI * x[0]) * std::sin(numbers::PI * x[1]);
      }

      Tensor<1, 2>
      body_force(const Point<2> &x,
                 double          t,
                 double          nu,
                 bool            with_convection) const override
      {
        const double a = numbers::PI * x[0], b = numbers::PI * x[1];
        const double pi = numbers::PI;
        Tensor<1, 2> f  = 2 * nu * pi * pi * velocity(x, t);
        f[0] += -pi * std::sin(a) * std::sin(b); // grad p
        f[1] += pi * std::cos(a) * std::cos(b);
        if (with_convection)
        {
          f[0] += pi * pi * pi * std::sin(a) * std::cos(a);
          f[1] += pi * pi * pi * std::sin(b) * std::cos(b);
        }
        return f;
      }
    };

    /// u = g(t) (y^2, x^2), p = g(t) (x + y), g = cos t: in the Q2/Q1
    /// space, so that a time-stepping run carries the time error only.
    ///   du/dt = g' (y^2, x^2), lap u = g (2, 2), grad p = g (1, 1),
    ///   (u.grad)u = g^2 (2 x^2 y, 2 x y^2).
    class UnsteadyQuadratic : public ManufacturedSolution<2>
    {
    public:
      Tensor<1, 2>
      velocity(const Point<2> &x, double t) const override
      {
        return std::cos(t) * Tensor<1, 2>({x[1] * x[1], x[0] * x[0]});
      }

      Tensor<2, 2>
      velocity_gradient(const Point<2> &x, double t) const override
      {
        Tensor<2, 2> g;
        g[0][1] = 2 * x[1] * std::cos(t);
        g[1][0] = 2 * x[0] * std::cos(t);
        return g;
      }

      double
      pressure(const Point<2> &x, double t) const override
      {
        return std::cos(t) * (x[0] + x[1]);
      }

      Tensor<1, 2>
      body_force(const Point<2> &x,
                 double          t,
                 double          nu,
                 bool            with_convection) const override
      {
        const double g = std::cos(t), dg = -std::sin(t);
        Tensor<1, 2> f({dg * x[1] * x[1] - 2 * nu * g + g,
                        dg * x[0] * x[0] - 2 * nu * g + g});
        if (with_convection)
        {
          f[0] += 2 * g * g * x[0] * x[0] * x[1];
          f[1] += 2 * g * g * x[0] * x[1] * x[1];
        }
        return f;
      }
    };
  } // namespace

  template <>
  std::unique_ptr<ManufacturedSolution<2>>
  create_manufactured_solution<2>(const std::string &name)
  {
    if (name == "none")
      return nullptr;
    if (name == "stokes trig" || name == "navier-stokes trig")
      return std::make_unique<TrigSolution>();
    if (name == "unsteady quadratic")
      return std::make_unique<UnsteadyQuadratic>();
    throw InputError("unknown `Manufactured solution/Name': " + name);
  }
  // 3D: no manufactured solution yet (Parameters::validate() refuses one in
  // a 3D scene).
  template <>
  std::unique_ptr<ManufacturedSolution<3>>
  create_manufactured_solution<3>(const std::string &name)
  {
    if (name == "none")
      return nullptr;
    throw InputError("`Manufactured solution/Name' = " + name
                     + " exists only in 2D (Dimension = 2)");
  }
} // namespace permeate
