// The discrete time derivative of the step being solved, as the flow
// solver's terms see it (non-dimensional):
//
//   du/dt(t^{n+1}) ~ (a0 u^{n+1} + a1 u^n + a2 u~) / dt,
//
// u~ the clock's BDF2 history level (include/permeate/core/clock.h); a
// steady solve has none.
#pragma once

namespace permeate
{
  struct TimeDerivative
  {
    bool   steady = true;
    double a[3]   = {0, 0, 0};
    double dt     = 1;

    /// a0 / dt, the coefficient of the new level (0 when steady).
    double
    leading() const
    {
      return steady ? 0. : a[0] / dt;
    }
  };
} // namespace permeate
