// The patterns and the text of values of include/permeate/core/
// parameter_table.h. Compiled into permeate_dem (deal.II-free), which the
// deal.II library links whole.
#include <permeate/core/parameter_table.h>

#include <cctype>
#include <charconv>

namespace permeate
{
  namespace pattern
  {
    using Kind                      = EntryPattern::Kind;
    constexpr double       lowest   = std::numeric_limits<double>::lowest();
    constexpr double       highest  = std::numeric_limits<double>::max();
    constexpr int          int_min  = std::numeric_limits<int>::min();
    constexpr int          int_max  = std::numeric_limits<int>::max();
    constexpr unsigned int any_size = std::numeric_limits<unsigned int>::max();

    // The fields in order: kind, lower, upper, integer_lower,
    // integer_upper, min_size, max_size, choices.
    EntryPattern
    anything()
    {
      return {};
    }
    EntryPattern
    real(const double lower, const double upper)
    {
      return {Kind::real, lower, upper, int_min, int_max, 0, any_size, ""};
    }
    EntryPattern
    integer(const int lower, const int upper)
    {
      return {Kind::integer, lowest, highest, lower, upper, 0, any_size, ""};
    }
    EntryPattern
    boolean()
    {
      return {
        Kind::boolean, lowest, highest, int_min, int_max, 0, any_size, ""};
    }
    EntryPattern
    real_list(const unsigned int min_size,
              const unsigned int max_size,
              const double       lower,
              const double       upper)
    {
      return {Kind::real_list,
              lower,
              upper,
              int_min,
              int_max,
              min_size,
              max_size,
              ""};
    }
    EntryPattern
    selection(const std::string &choices)
    {
      return {Kind::selection,
              lowest,
              highest,
              int_min,
              int_max,
              0,
              any_size,
              choices};
    }
    EntryPattern
    real_map()
    {
      return {
        Kind::real_map, lowest, highest, int_min, int_max, 0, any_size, ""};
    }
  } // namespace pattern

  namespace entry_text
  {
    std::string
    trimmed(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t\r\n");
      if (b == std::string::npos)
        return "";
      return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
    }

    std::string
    format(const double v)
    {
      char        buffer[64];
      const auto  end = std::to_chars(buffer, buffer + sizeof(buffer), v).ptr;
      std::string s(buffer, end);
      const std::size_t e = s.find('e');
      if (e == std::string::npos)
        return s;
      std::string exponent = s.substr(e + 1);
      const bool  negative = !exponent.empty() && exponent[0] == '-';
      if (!exponent.empty() && (exponent[0] == '-' || exponent[0] == '+'))
        exponent.erase(0, 1);
      while (exponent.size() > 1 && exponent[0] == '0')
        exponent.erase(0, 1);
      return s.substr(0, e + 1) + (negative ? "-" : "") + exponent;
    }

    double
    parse_double(const std::string &name, const std::string &text)
    {
      const std::string t = trimmed(text);
      try
      {
        std::size_t  used = 0;
        const double v    = std::stod(t, &used);
        if (used == t.size())
          return v;
      }
      catch (const std::exception &)
      {
      }
      throw std::invalid_argument("parameter '" + name + "': '" + text
                                  + "' is not a number.");
    }

    bool
    parse_bool(const std::string &name, const std::string &text)
    {
      std::string t;
      for (const char c : trimmed(text))
        t.push_back(
          static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
      if (t == "true" || t == "yes" || t == "1")
        return true;
      if (t == "false" || t == "no" || t == "0")
        return false;
      throw std::invalid_argument("parameter '" + name + "': '" + text
                                  + "' is not true or false.");
    }

    long long
    parse_integer(const std::string       &name,
                  const std::string       &text,
                  const long long          lower,
                  const unsigned long long upper)
    {
      const std::string t        = trimmed(text);
      const bool        negative = !t.empty() && t[0] == '-';
      std::size_t       used     = 0;
      bool              fits     = false;
      long long         value    = 0;
      try
      {
        if (negative)
        {
          value = std::stoll(t, &used);
          fits  = value >= lower;
        }
        else
        {
          const unsigned long long v = std::stoull(t, &used);
          fits                       = v <= upper;
          value                      = static_cast<long long>(v);
        }
      }
      catch (const std::exception &)
      {
        used = 0;
      }
      if (t.empty() || used != t.size() || !fits)
        throw std::invalid_argument(
          "parameter '" + name + "': '" + text + "' is not "
          + (lower == 0 ? "a non-negative integer" : "an integer")
          + " in range.");
      return value;
    }

    std::vector<std::string>
    list_items(const std::string &text, const char separator)
    {
      std::vector<std::string> items;
      std::string              rest = text;
      while (!rest.empty())
      {
        std::string       item  = rest;
        const std::size_t comma = rest.find(separator);
        if (comma != std::string::npos)
        {
          item.erase(comma);
          rest.erase(0, comma + 1);
        }
        else
          rest.clear();
        items.push_back(trimmed(item));
      }
      return items;
    }
  } // namespace entry_text
} // namespace permeate
