// The clock of a run: time, step number, the sizes of the last steps, the
// BDF coefficients of the step being taken, and the adaptive choice of the
// next step. The one owner of time: the flow solver, the coupling and the
// time loop read it; nobody else counts steps. SI units (seconds).
//
// Time discretisation: BDF1 for the first step, then BDF2 in its
// fixed-leading-coefficient form for variable steps (Jackson & Sacks-Davis,
// ACM TOMS 6 (1980) 295; the form of SUNDIALS' IDA): with h = t^{n+1} - t^n,
// h1 = t^n - t^{n-1}, h2 = t^{n-1} - t^{n-2},
//
//   du/dt(t^{n+1}) ~ (3/2 u^{n+1} - 2 u^n + 1/2 u~) / h,
//   u~ = l0 u^n + l1 u^{n-1} + l2 u^{n-2}  ~  u(t^n - h),
//
// u~ the quadratic through the last three levels at t^n - h (the line
// through two on the second step). The coefficients of the new level are
// those of constant steps whatever the step ratio, so the flow operator
// a0 / h depends on h alone and a factorisation made for a step is good
// again whenever the step returns to it (the variable-coefficient form,
// a0 = (1 + 2w) / (1 + w), changes the operator at every ratio w). Second
// order: u~ is third-order accurate, divided by h. For constant steps
// l = (0, 1, 0) and the scheme is the classical BDF2, bit for bit. The
// explicit convection is extrapolated the same way: u* = 2 u^n - u~.
//
// Error estimate (Milne's device): the quadratic p through u^{n-2},
// u^{n-1}, u^n extrapolated to t^{n+1} is third-order accurate like the
// BDF2 solution, with another error constant. With delta = u_BDF2 - u and
// E = u - p for a cubic u (u''' = 1; both evaluated from the coefficients
// in begin_step()), the local error of the step is delta / (delta + E)
// (u_BDF2 - p), 2/11 (u_BDF2 - p) for constant steps. The flow solver and
// the coupling turn it into a relative error; the step is accepted when
// the largest is below `Time stepping/Tolerance` and the next step is
// chosen for the error to be 0.8 of the tolerance (exponent 1/3 for a
// second-order method).
//
// The step sizes are taken from the ladder h_ref 2^(k/4) (h_ref = `Time
// step`): the flow operator is factorised once per rung visited (the
// solvers keep the last few factorisations), a step is kept until the
// controller asks for another rung, grows by at most one rung every `hold`
// steps, and shrinks at once.
#pragma once

#include <permeate/core/binary_stream.h>

#include <array>
#include <limits>

namespace permeate
{
  struct ClockSettings
  {
    /// The fixed step, and the first (and reference) step of an adaptive
    /// run [s].
    double time_step = 0;
    /// End of the run [s].
    double end_time = 0;
    /// 1 or 2.
    unsigned int bdf_order = 2;
    /// Relative local error per step; 0: fixed steps.
    double tolerance = 0;
    /// Bounds of an adaptive step [s].
    double minimum_step = 0, maximum_step = 0;
    /// Verification of the variable-step scheme: fixed tolerance 0, each
    /// step time_step 2^(k/4) with k in {-2, ..., 2} drawn from the step
    /// number (deterministic, the same on every rank and after a restart).
    bool random_step_ratios = false;
  };

  class Clock
  {
  public:
    explicit Clock(const ClockSettings &settings = {}, double start_time = 0);

    /// Fixed steps (`Time stepping/Tolerance` = 0): round(end / dt) steps of
    /// dt, the same sequence as before there was a clock.
    bool
    adaptive() const
    {
      return s.tolerance > 0;
    }
    /// Steps of varying size: adaptive, or the random ratios of the
    /// verification mode.
    bool
    variable() const
    {
      return adaptive() || s.random_step_ratios;
    }
    bool
    random_step_ratios() const
    {
      return s.random_step_ratios;
    }

    /// Set up step n+1: its size (the controller's choice, at most @p limit
    /// [s], landing on the end time) and coefficients.
    void
    begin_step(double limit = std::numeric_limits<double>::infinity());

    /// After the step's solve: @p error_ratio = estimated local error /
    /// tolerance (ignored for fixed steps). Returns true and advances the
    /// clock when the step is accepted; false when it is rejected (a smaller
    /// step is chosen; the caller restores its state and begins again).
    bool
    finish_step(double error_ratio);

    /// Whether the end time has been reached.
    bool
    finished() const;

    /// t^n, the time at the start of the current step (after finish_step():
    /// the time reached).
    double
    time() const
    {
      return t;
    }
    /// h, the size of the step begun.
    double
    step_size() const
    {
      return h;
    }
    /// Accepted steps so far.
    unsigned int
    step_number() const
    {
      return steps;
    }
    unsigned int
    n_rejected() const
    {
      return rejected;
    }
    /// The smallest and largest accepted step.
    double
    smallest_step() const
    {
      return smallest;
    }
    double
    largest_step() const
    {
      return largest;
    }
    /// Fixed steps: the number of steps of the run.
    unsigned int
    n_fixed_steps() const;

    /// BDF order of the step begun (1 for the first step).
    unsigned int
    order() const
    {
      return current_order;
    }
    /// (a0, a1, a2) of the step begun.
    const std::array<double, 3> &
    bdf() const
    {
      return a;
    }
    /// (e0, e1): u* = e0 u^n + e1 u~, u~ the history level of history().
    const std::array<double, 2> &
    extrapolation() const
    {
      return e;
    }
    /// (l0, l1, l2): the BDF2 history level u~ = l0 u^n + l1 u^{n-1} + l2
    /// u^{n-2} at t^n - h; (0, 1, 0) for constant steps (and BDF1).
    const std::array<double, 3> &
    history() const
    {
      return l;
    }
    /// Whether history() is (0, 1, 0), exactly: u~ is u^{n-1}.
    bool
    constant_history() const
    {
      return l[0] == 0 && l[1] == 1 && l[2] == 0;
    }
    /// Whether the step begun has an error estimate (BDF2 with three
    /// history levels).
    bool
    has_error_estimate() const
    {
      return estimate_available;
    }
    /// (q0, q1, q2): p = q0 u^n + q1 u^{n-1} + q2 u^{n-2}.
    const std::array<double, 3> &
    predictor() const
    {
      return q;
    }
    /// c: local error ~ c (u^{n+1} - p).
    double
    error_factor() const
    {
      return c;
    }

    void
    save(BinaryOut &out) const;
    void
    load(BinaryIn &in);

  private:
    /// The ladder rung at or below @p step.
    double
    rung_below(double step) const;

    ClockSettings s;
    double        t = 0, h = 0;
    /// The sizes of the two previous accepted steps.
    double       h1 = 0, h2 = 0;
    unsigned int steps = 0, rejected = 0;
    /// The controller's next step and the steps since the last change.
    double       proposal     = 0;
    unsigned int since_change = 0;
    double       smallest = 0, largest = 0;

    unsigned int          current_order = 1;
    std::array<double, 3> a{{1, -1, 0}};
    std::array<double, 2> e{{1, 0}};
    std::array<double, 3> l{{0, 1, 0}};
    std::array<double, 3> q{{1, 0, 0}};
    double                c                  = 0;
    bool                  estimate_available = false;
  };
} // namespace permeate
