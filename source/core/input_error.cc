// See include/permeate/core/input_error.h.
#include <permeate/core/input_error.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace permeate
{
  namespace input
  {
    void
    fail(const std::string &entry, const std::string &what)
    {
      throw InputError("invalid value of `" + entry + "': " + what);
    }

    std::string
    num(const double v)
    {
      std::ostringstream s;
      s << std::setprecision(10) << v;
      return s.str();
    }

    void
    require_range(const std::string &entry,
                  const double       v,
                  const double       lo,
                  const double       hi,
                  const std::string &unit,
                  const bool         lo_open,
                  const bool         hi_open,
                  const std::string &why)
    {
      const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo)
                      && (hi_open ? v < hi : v <= hi);
      if (!ok)
        fail(entry,
             num(v) + " is out of range; allowed range " + (lo_open ? "(" : "[")
               + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]")
               + (unit.empty() ? "" : " " + unit) + (why.empty() ? "" : why));
    }

    void
    require_positive(const std::string &entry,
                     const double       v,
                     const std::string &unit)
    {
      if (!(std::isfinite(v) && v > 0))
        fail(entry, num(v) + " must be finite and > 0 " + unit);
    }
  } // namespace input
} // namespace permeate
