// The clock of a run; see include/permeate/core/clock.h.
#include <permeate/core/clock.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace permeate
{
  namespace
  {
    /// Rungs of the step ladder per factor 2.
    constexpr double rungs_per_octave = 4;
    /// Steps a new step size is kept before it may grow again.
    constexpr unsigned int hold = 4;
    /// The controller aims at this fraction of the tolerance.
    constexpr double safety = 0.8;
    /// A rejected step shrinks by at least this factor.
    constexpr double shrink_at_rejection = 0.7;
  } // namespace

  Clock::Clock(const ClockSettings &settings, const double start_time)
      : s(settings)
      , t(start_time)
      , h(settings.time_step)
      , proposal(settings.time_step)
  {
  }

  unsigned int
  Clock::n_fixed_steps() const
  {
    return static_cast<unsigned int>(std::llround(s.end_time / s.time_step));
  }

  bool
  Clock::finished() const
  {
    if (!variable())
      return steps >= n_fixed_steps();
    return t >= s.end_time * (1 - 1e-12);
  }

  double
  Clock::rung_below(const double step) const
  {
    const double k
      = std::floor(rungs_per_octave * std::log2(step / s.time_step) + 1e-9);
    return s.time_step * std::exp2(k / rungs_per_octave);
  }

  void
  Clock::begin_step(const double limit)
  {
    if (!variable())
      h = s.time_step;
    else
    {
      double step;
      if (s.random_step_ratios)
      {
        // k in {-2, ..., 2} from a hash of the step number (splitmix64).
        std::uint64_t z = 0x9e3779b97f4a7c15ull * (steps + 1);
        z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z               = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        const int k = static_cast<int>(z % 5) - 2;
        step        = s.time_step * std::exp2(k / rungs_per_octave);
      }
      else
      {
        step = std::min({proposal, s.maximum_step, limit});
        step = std::max(rung_below(step), s.minimum_step);
      }
      // Land on the end time: the rest in one step if it is at most a
      // step, in two equal ones if at most two.
      const double rest = s.end_time - t;
      if (rest <= step * (1 + 1e-9))
        step = rest;
      else if (rest < 2 * step)
        step = rest / 2;
      h = step;
    }

    current_order = (s.bdf_order == 2 && steps >= 1) ? 2 : 1;
    l             = {{0, 1, 0}};
    if (current_order == 1)
    {
      a = {{1, -1, 0}};
      e = {{1, 0}};
    }
    else
    {
      a = {{1.5, -2, 0.5}};
      e = {{2, -1}};
      if (h != h1)
      {
        if (steps >= 2)
          // The quadratic through (0, u^n), (-h1, u^{n-1}), (-h1 - h2,
          // u^{n-2}) at -h.
          l = {{(h1 - h) * (h1 + h2 - h) / (h1 * (h1 + h2)),
                h * (h1 + h2 - h) / (h1 * h2),
                h * (h - h1) / (h2 * (h1 + h2))}};
        else
          l = {{1 - h / h1, h / h1, 0}};
      }
    }
    estimate_available = current_order == 2 && steps >= 2;
    if (estimate_available)
    {
      // The quadratic through t^n, t^n - h1, t^n - h1 - h2 at t^n + h.
      q = {{(h + h1) * (h + h1 + h2) / (h1 * (h1 + h2)),
            -h * (h + h1 + h2) / (h1 * h2),
            h * (h + h1) / ((h1 + h2) * h2)}};
      // Milne's constant from the cubic u = tau^3 / 6 (tau = t - t^{n+1}):
      // u = du/dt = 0 at t^{n+1}, so the step gives U = -(a1 u^n + a2 u~)
      // / a0 = delta, and E = u - p = -p.
      const auto   u  = [](const double tau) { return tau * tau * tau / 6; };
      const double u0 = u(-h), u1 = u(-h - h1), u2 = u(-h - h1 - h2);
      const double ut    = l[0] * u0 + l[1] * u1 + l[2] * u2;
      const double delta = -(a[1] * u0 + a[2] * ut) / a[0];
      const double E     = -(q[0] * u0 + q[1] * u1 + q[2] * u2);
      c                  = delta / (delta + E);
    }
    else
    {
      q = {{1, 0, 0}};
      c = 0;
    }
  }

  bool
  Clock::finish_step(const double error_ratio)
  {
    if (adaptive() && estimate_available && error_ratio > 1
        && h > s.minimum_step * (1 + 1e-12))
    {
      // Rejected: the step that would have met the tolerance, and at least
      // a rung smaller (at the smallest step, the step is accepted).
      ++rejected;
      proposal     = std::min(shrink_at_rejection * h,
                          h * safety * std::cbrt(1 / error_ratio));
      proposal     = std::max(proposal, s.minimum_step);
      since_change = 0;
      return false;
    }
    t += h;
    ++steps;
    smallest = steps == 1 ? h : std::min(smallest, h);
    largest  = steps == 1 ? h : std::max(largest, h);
    h2       = h1;
    h1       = h;
    if (adaptive())
    {
      // The next step: grow only after `hold` steps at this size, by at most
      // one rung; shrink at once.
      const double wanted = estimate_available && error_ratio > 0
                              ? h * safety * std::cbrt(1 / error_ratio)
                              : 2 * h;
      ++since_change;
      if (wanted < h)
      {
        proposal     = wanted;
        since_change = 0;
      }
      else if (since_change >= hold
               && wanted >= h * std::exp2(1 / rungs_per_octave))
      {
        proposal     = h * std::exp2(1 / rungs_per_octave);
        since_change = 0;
      }
      else
        proposal = h;
    }
    return true;
  }

  void
  Clock::save(BinaryOut &out) const
  {
    out.put(t);
    out.put(h);
    out.put(h1);
    out.put(h2);
    out.put(steps);
    out.put(rejected);
    out.put(proposal);
    out.put(since_change);
    out.put(smallest);
    out.put(largest);
  }

  void
  Clock::load(BinaryIn &in)
  {
    in.get(t);
    in.get(h);
    in.get(h1);
    in.get(h2);
    in.get(steps);
    in.get(rejected);
    in.get(proposal);
    in.get(since_change);
    in.get(smallest);
    in.get(largest);
  }
} // namespace permeate
