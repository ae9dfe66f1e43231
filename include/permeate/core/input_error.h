// Errors for input that cannot describe a valid scene, and the helpers every
// concern's parameter checks use to name the entry and the allowed range.
//
// This is the ground floor: it includes nothing of the project, so that each
// concern (geometry/, fluid/, coupling/, ...) can check its own entries.
#pragma once

#include <stdexcept>
#include <string>

namespace permeate
{
  /// Thrown for input that cannot describe a valid scene. The message names
  /// the entry (subsection/entry) and what is allowed.
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  namespace input
  {
    /// Throws InputError("invalid value of `ENTRY': WHAT").
    [[noreturn]] void
    fail(const std::string &entry, const std::string &what);

    /// @p v printed with 10 significant digits, as error messages show it.
    std::string
    num(double v);

    /// Refuses @p v unless it is finite and in the interval from @p lo to
    /// @p hi (open or closed ends), naming the entry and the allowed range.
    void
    require_range(const std::string &entry,
                  double             v,
                  double             lo,
                  double             hi,
                  const std::string &unit,
                  bool               lo_open = false,
                  bool               hi_open = false,
                  const std::string &why     = "");

    /// Refuses @p v unless it is finite and > 0.
    void
    require_positive(const std::string &entry,
                     double             v,
                     const std::string &unit);
  } // namespace input
} // namespace permeate
