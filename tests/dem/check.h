// Minimal checking helpers for the DEM tests: each check prints what it
// compared, and the test returns the number of failed checks.
#ifndef PERMEATE_TESTS_DEM_CHECK_H
#define PERMEATE_TESTS_DEM_CHECK_H

#include <cmath>
#include <cstdio>
#include <string>

namespace dem_test
{
  class Checker
  {
  public:
    /// |value - expected| <= tolerance * |expected| (relative).
    void
    close(const std::string &what,
          const double       value,
          const double       expected,
          const double       relative_tolerance)
    {
      const double error
        = std::abs(value - expected) / std::max(std::abs(expected), 1e-300);
      report(what,
             std::isfinite(value) && error <= relative_tolerance,
             "value %.9g, expected %.9g, relative error %.3g (tolerance %.3g)",
             value,
             expected,
             error,
             relative_tolerance);
    }

    /// |value - expected| <= tolerance (absolute).
    void
    near(const std::string &what,
         const double       value,
         const double       expected,
         const double       tolerance)
    {
      const double error = std::abs(value - expected);
      report(what,
             std::isfinite(value) && error <= tolerance,
             "value %.9g, expected %.9g, error %.3g (tolerance %.3g)",
             value,
             expected,
             error,
             tolerance);
    }

    void
    less(const std::string &what, const double value, const double bound)
    {
      report(what,
             std::isfinite(value) && value < bound,
             "value %.6g < bound %.6g",
             value,
             bound,
             0.0,
             0.0);
    }

    void
    truth(const std::string &what, const bool condition)
    {
      report(what, condition, "%s", condition ? 1.0 : 0.0, 0, 0, 0);
    }

    int
    result() const
    {
      std::printf("%d check(s), %d failed\n", n_checks, n_failed);
      return n_failed == 0 ? 0 : 1;
    }

  private:
    void
    report(const std::string &what,
           const bool         ok,
           const char        *format,
           double             a,
           double             b,
           double             c,
           double             d)
    {
      ++n_checks;
      if (!ok)
        ++n_failed;
      std::printf("[%s] %s: ", ok ? " OK " : "FAIL", what.c_str());
      if (std::string(format) == "%s")
        std::printf("%s\n", a != 0.0 ? "true" : "false");
      else
      {
        std::printf(format, a, b, c, d);
        std::printf("\n");
      }
    }

    int n_checks = 0;
    int n_failed = 0;
  };
} // namespace dem_test

#endif
