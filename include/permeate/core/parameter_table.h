// One way to declare a parameter, for every concern: a table of entries.
//
// Each entry has its place (a subsection path below the concern's
// subsection, "" for the subsection itself, "A/B" for a nested one), its
// name as the parameter files spell it, its documentation (unit, allowed
// range, source), the text pattern the parameter file's value must match,
// and a reader (`set', text -> struct) and a writer (`get', struct -> text).
// The default is what the writer gives for a default-constructed struct, so
// the default lives in one place, the struct's member initialiser.
//
// A concern builds its table once (`ParameterTable<Struct>`), usually from
// members:
//   table.in("Membrane").add("Thickness", &GeometryParameters::thickness,
//                            pattern::real(0), "t [m], > 0 ...");
// and the deal.II glue (core/parameter_handler.h) declares every entry and
// reads them back. The range a pattern cannot state (an open bound, a bound
// that depends on another entry) is checked by the concern's own check, next
// to the struct; only checks across concerns live in the simulator.
//
// Ground floor: no deal.II, nothing of the project but enum_names.h, so that
// the DEM (deal.II-free) declares its entries the same way.
#pragma once

#include <permeate/core/enum_names.h>
#include <permeate/core/input_error.h>

#include <array>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace permeate
{
  /// The text pattern of an entry, as deal.II's Patterns check it (described
  /// here without deal.II; core/parameter_handler.h builds the Pattern).
  struct EntryPattern
  {
    enum class Kind
    {
      anything,  ///< Patterns::Anything()
      real,      ///< Patterns::Double(lower, upper)
      integer,   ///< Patterns::Integer(integer_lower, integer_upper)
      boolean,   ///< Patterns::Bool()
      real_list, ///< Patterns::List(Double(lower, upper), min_size, max_size)
      selection, ///< Patterns::Selection(choices)
      real_map   ///< Patterns::Map(Anything(), Double()): name:value, ...
    };
    Kind         kind          = Kind::anything;
    double       lower         = std::numeric_limits<double>::lowest();
    double       upper         = std::numeric_limits<double>::max();
    int          integer_lower = std::numeric_limits<int>::min();
    int          integer_upper = std::numeric_limits<int>::max();
    unsigned int min_size      = 0;
    unsigned int max_size      = std::numeric_limits<unsigned int>::max();
    std::string  choices; ///< "a|b|c"
  };

  /// The patterns, by name.
  namespace pattern
  {
    EntryPattern
    anything();
    EntryPattern
    real(double lower = std::numeric_limits<double>::lowest(),
         double upper = std::numeric_limits<double>::max());
    EntryPattern
    integer(int lower = std::numeric_limits<int>::min(),
            int upper = std::numeric_limits<int>::max());
    EntryPattern
    boolean();
    /// A comma-separated list of @p min_size to @p max_size numbers, each in
    /// [lower, upper].
    EntryPattern
    real_list(unsigned int min_size,
              unsigned int max_size,
              double       lower = std::numeric_limits<double>::lowest(),
              double       upper = std::numeric_limits<double>::max());
    EntryPattern
    selection(const std::string &choices);
    EntryPattern
    real_map();
  } // namespace pattern

  /// Reading and writing the text of a value as the parameter files have
  /// always spelled it. The readers throw std::invalid_argument naming the
  /// entry: "parameter '<name>': <what is wrong>".
  namespace entry_text
  {
    template <typename T>
    struct is_array : std::false_type
    {
    };
    template <std::size_t n>
    struct is_array<std::array<double, n>> : std::true_type
    {
    };
    /// Groups of numbers, `a, b; c, d'.
    template <typename T>
    struct is_array_list : std::false_type
    {
    };
    template <std::size_t n>
    struct is_array_list<std::vector<std::array<double, n>>> : std::true_type
    {
    };

    std::string
    trimmed(const std::string &s);

    /// The shortest text that reads back to @p v (fixed or scientific,
    /// whichever is shorter), the exponent as a user writes it: 3.83e9, 1e-6.
    std::string
    format(double v);

    double
    parse_double(const std::string &name, const std::string &text);

    bool
    parse_bool(const std::string &name, const std::string &text);

    /// A whole number in [lower, upper].
    long long
    parse_integer(const std::string &name,
                  const std::string &text,
                  long long          lower,
                  unsigned long long upper);

    /// The items of a comma-separated list as deal.II's
    /// Utilities::split_string_list(text, ',') gives them: blanks around
    /// each trimmed, no item after a trailing comma.
    std::vector<std::string>
    list_items(const std::string &text, char separator = ',');

    /// @p items joined by @p separator.
    template <typename Items, typename Format>
    std::string
    joined(const Items       &items,
           const Format      &format_item,
           const std::string &separator = ", ")
    {
      std::string s;
      for (const auto &item : items)
        s += (s.empty() ? "" : separator) + format_item(item);
      return s;
    }

    /// The text of @p v and its reader, for the value types of the tables:
    /// double, bool, whole numbers, std::string, std::vector<double>,
    /// std::map<std::string, double> ("name:value, ...") and enums with an
    /// enum_names() table (core/enum_names.h).
    template <typename Value>
    std::string
    to_text(const Value &v)
    {
      if constexpr (is_array_list<Value>::value)
        return joined(
          v, [](const auto &group) { return to_text(group); }, "; ");
      else if constexpr (std::is_same_v<Value, double>)
        return format(v);
      else if constexpr (std::is_same_v<Value, bool>)
        return v ? "true" : "false";
      else if constexpr (std::is_integral_v<Value>)
        return std::to_string(v);
      else if constexpr (std::is_enum_v<Value>)
        return name_of(v);
      else if constexpr (std::is_same_v<Value, std::string>)
        return v;
      else if constexpr (std::is_same_v<
                           Value,
                           std::vector<double>> || is_array<Value>::value)
        return joined(v, [](const double x) { return format(x); });
      else
      {
        static_assert(std::is_same_v<Value, std::map<std::string, double>>);
        std::string s;
        for (const auto &[key, x] : v)
          s += (s.empty() ? "" : ", ") + key + ":" + format(x);
        return s;
      }
    }

    template <typename Value>
    Value
    from_text(const std::string &name, const std::string &text)
    {
      if constexpr (is_array_list<Value>::value)
      {
        Value v;
        for (const auto &group : list_items(text, ';'))
          if (!group.empty())
            v.push_back(from_text<typename Value::value_type>(name, group));
        return v;
      }
      else if constexpr (std::is_same_v<Value, double>)
        return parse_double(name, text);
      else if constexpr (std::is_same_v<Value, bool>)
        return parse_bool(name, text);
      else if constexpr (std::is_integral_v<Value>)
        return static_cast<Value>(
          parse_integer(name,
                        text,
                        std::numeric_limits<Value>::lowest(),
                        std::numeric_limits<Value>::max()));
      else if constexpr (std::is_enum_v<Value>)
      {
        for (const auto &[v, n] : enum_names(Value{}))
          if (n == trimmed(text))
            return v;
        throw std::invalid_argument("parameter '" + name + "': `" + text
                                    + "' is not one of "
                                    + selection_of<Value>());
      }
      else if constexpr (std::is_same_v<Value, std::string>)
        return text;
      else if constexpr (std::is_same_v<Value, std::vector<double>>)
      {
        std::vector<double> v;
        for (const auto &item : list_items(text))
          v.push_back(parse_double(name, item));
        return v;
      }
      else if constexpr (is_array<Value>::value)
      {
        const auto items = list_items(text);
        Value      v{};
        if (items.size() != v.size())
          throw std::invalid_argument(
            "parameter '" + name + "': expected " + std::to_string(v.size())
            + " numbers `a, b" + (v.size() == 3 ? ", c" : "") + "'; got `"
            + text + "'");
        for (std::size_t i = 0; i < v.size(); ++i)
          v[i] = parse_double(name, items[i]);
        return v;
      }
      else
      {
        static_assert(std::is_same_v<Value, std::map<std::string, double>>);
        std::map<std::string, double> v;
        for (const auto &item : list_items(text))
        {
          const auto colon = item.find(':');
          if (colon == std::string::npos)
            throw std::invalid_argument("parameter '" + name + "': `" + item
                                        + "' is not name:value");
          v[trimmed(item.substr(0, colon))]
            = parse_double(name, item.substr(colon + 1));
        }
        return v;
      }
    }

    /// The pattern a value type implies when the table gives none.
    template <typename Value>
    EntryPattern
    pattern_of()
    {
      if constexpr (std::is_same_v<Value, double>)
        return pattern::real();
      else if constexpr (std::is_same_v<Value, bool>)
        return pattern::boolean();
      else if constexpr (std::is_integral_v<Value>)
        return pattern::integer(
          std::is_signed_v<Value> ? std::numeric_limits<int>::min() : 0);
      else if constexpr (std::is_enum_v<Value>)
        return pattern::selection(selection_of<Value>());
      else if constexpr (std::is_same_v<Value, std::vector<double>>)
        return pattern::real_list(0, std::numeric_limits<unsigned int>::max());
      else if constexpr (is_array<Value>::value || is_array_list<Value>::value)
        return pattern::anything();
      else if constexpr (std::is_same_v<Value, std::map<std::string, double>>)
        return pattern::real_map();
      else
        return pattern::anything();
    }
  } // namespace entry_text

  template <typename Struct>
  struct ParameterEntry
  {
    /// Subsection path below the table's subsection ("" for that one).
    /// Entries not in the parameter file name the group of the struct they
    /// set ("DEM/Contact", ...).
    std::string subsection;
    /// The name as the parameter files spell it.
    std::string name;
    std::string default_value;
    /// Unit, allowed range and source of the value.
    std::string documentation;
    /// Whether the parameter file declares the entry.
    bool                                               in_parameter_file = true;
    EntryPattern                                       pattern;
    std::function<void(Struct &, const std::string &)> set;
    std::function<std::string(const Struct &)>         get;
    /// A number entry: its value (for range()).
    std::function<double(const Struct &)> number;
    /// The allowed range beyond what the pattern checks, given the entry's
    /// path (check_entries()); empty: none.
    std::function<void(const Struct &, const std::string &)> check;
  };

  /// The entry @p subsection / @p name of the parameter file with its
  /// reader @p set and writer @p get; its default is what @p get gives for
  /// a default-constructed Struct, so that the default lives in one place.
  template <typename Struct>
  ParameterEntry<Struct>
  make_entry(const std::string                                 &subsection,
             const std::string                                 &name,
             const std::string                                 &documentation,
             const EntryPattern                                &pattern,
             std::function<void(Struct &, const std::string &)> set,
             std::function<std::string(const Struct &)>         get)
  {
    ParameterEntry<Struct> e{
      subsection, name, "", documentation, true, pattern, set, get, {}, {}};
    e.default_value = e.get(Struct());
    return e;
  }

  /// @p e (a number entry) with the check that its value is finite and lies
  /// between @p lower and @p upper (closed ends unless said open), in
  /// @p unit: run by check_entries() with input::require_range, so that the
  /// refusal names the entry and the range.
  template <typename Struct>
  ParameterEntry<Struct>
  with_range(ParameterEntry<Struct> e,
             const double           lower,
             const double           upper,
             const std::string     &unit,
             const bool             lower_open = false,
             const bool             upper_open = false)
  {
    const auto number = e.number;
    e.check           = [=](const Struct &s, const std::string &path)
    {
      input::require_range(
        path, number(s), lower, upper, unit, lower_open, upper_open);
    };
    return e;
  }

  /// Runs the checks of @p entries on @p s, naming each entry by its path
  /// @p path_prefix + subsection + name (InputError).
  template <typename Struct>
  void
  check_entries(const std::vector<ParameterEntry<Struct>> &entries,
                const Struct                              &s,
                const std::string                         &path_prefix)
  {
    for (const auto &e : entries)
      if (e.check)
        e.check(s,
                path_prefix + (e.subsection.empty() ? "" : e.subsection + "/")
                  + e.name);
  }

  /// The entries of one concern's struct, in the order of the parameter
  /// file's documentation.
  template <typename Struct>
  class ParameterTable
  {
  public:
    ParameterTable() = default;

    /// The table the functions @p parts add their entries to, in turn (one
    /// a subsection or group, so that no builder grows into one long list).
    ParameterTable(std::initializer_list<void (*)(ParameterTable &)> parts)
    {
      for (const auto part : parts)
        part(*this);
    }

    /// Entries added from now on are in @p subsection ("" for the table's
    /// own subsection, "A/B" for a nested one).
    ParameterTable &
    in(const std::string &subsection)
    {
      current = subsection;
      return *this;
    }

    /// The entry @p name for the member @p member, read and written as its
    /// type is (entry_text::to_text / from_text); the pattern @p p checks
    /// the text before.
    template <typename Value, typename Class>
    ParameterTable &
    add(const std::string &name,
        Value Class::      *member,
        const EntryPattern &p,
        const std::string  &documentation)
    {
      add(
        name,
        documentation,
        p,
        [member, name](Struct &s, const std::string &text)
        { s.*member = entry_text::from_text<Value>(name, text); },
        [member](const Struct &s) { return entry_text::to_text(s.*member); });
      if constexpr (std::is_arithmetic_v<Value>)
        table.back().number = [member](const Struct &s)
        { return static_cast<double>(s.*member); };
      return *this;
    }

    /// The entry added last (a number) must be finite and lie between
    /// @p lower and @p upper (closed ends unless said open), in @p unit:
    /// checked by check_entries() with input::require_range, so that the
    /// refusal names the entry and the range.
    ParameterTable &
    range(const double       lower,
          const double       upper,
          const std::string &unit,
          const bool         lower_open = false,
          const bool         upper_open = false)
    {
      table.back()
        = with_range(table.back(), lower, upper, unit, lower_open, upper_open);
      return *this;
    }

    /// The entry added last is checked by @p check (given the entry's path).
    ParameterTable &
    checked_by(std::function<void(const Struct &, const std::string &)> check)
    {
      table.back().check = std::move(check);
      return *this;
    }

    /// Likewise, the pattern the type implies (an enum: its names).
    template <typename Value, typename Class>
    ParameterTable &
    add(const std::string &name,
        Value Class::     *member,
        const std::string &documentation)
    {
      return add(name, member, entry_text::pattern_of<Value>(), documentation);
    }

    /// A member whose values the file spells as names of a selection
    /// (a switch as `local update|refactorise', a degree as `BDF1|BDF2').
    template <typename Value, typename Class>
    ParameterTable &
    add_named(const std::string &name,
              Value Class::                                    *member,
              const std::vector<std::pair<Value, std::string>> &names,
              const std::string                                &documentation)
    {
      std::string choices;
      for (const auto &[v, n] : names)
        choices += (choices.empty() ? "" : "|") + n;
      return add(
        name,
        documentation,
        pattern::selection(choices),
        [member, names, name](Struct &s, const std::string &text)
        {
          for (const auto &[v, n] : names)
            if (n == entry_text::trimmed(text))
            {
              s.*member = v;
              return;
            }
          throw std::invalid_argument("parameter '" + name + "': `" + text
                                      + "' is not a choice");
        },
        [member, names](const Struct &s)
        {
          for (const auto &[v, n] : names)
            if (v == s.*member)
              return n;
          throw std::logic_error("internal error: a value without a name");
        });
    }

    /// An entry with its own reader and writer.
    ParameterTable &
    add(const std::string                                 &name,
        const std::string                                 &documentation,
        const EntryPattern                                &p,
        std::function<void(Struct &, const std::string &)> set,
        std::function<std::string(const Struct &)>         get)
    {
      table.push_back(make_entry<Struct>(
        current, name, documentation, p, std::move(set), std::move(get)));
      return *this;
    }

    const std::vector<ParameterEntry<Struct>> &
    entries() const
    {
      return table;
    }

  private:
    std::string                         current;
    std::vector<ParameterEntry<Struct>> table;
  };

  /// Runs the range checks of @p table on @p s (paths from the top level).
  template <typename Struct>
  void
  check_entries(const ParameterTable<Struct> &table, const Struct &s)
  {
    check_entries(table.entries(), s, "");
  }
} // namespace permeate

/// Defines Struct::parameter_table(): the table the functions after the
/// name build, in turn, once (inside namespace permeate).
#define PERMEATE_PARAMETER_TABLE(Struct, ...)               \
  const ParameterTable<Struct> &Struct::parameter_table()   \
  {                                                         \
    static const ParameterTable<Struct> table{__VA_ARGS__}; \
    return table;                                           \
  }
