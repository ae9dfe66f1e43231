// The reader of parameter-file text; see
// include/permeate/simulator/prm_text.h.
#include <permeate/core/text.h>
#include <permeate/simulator/prm_text.h>

#include <sstream>

namespace permeate
{
  namespace
  {
    /// Collapses runs of white space to one blank, as deal.II does for
    /// names.
    std::string
    collapse(const std::string &s)
    {
      std::string out;
      for (const char c : trim(s))
        if (!(c == ' ' || c == '\t') || out.empty() || out.back() != ' ')
          out += (c == '\t' ? ' ' : c);
      return out;
    }
  } // namespace

  std::vector<PrmSetting>
  read_prm_settings(std::istream &in)
  {
    std::vector<PrmSetting>  settings;
    std::vector<std::string> path;
    std::string              line, joined;
    std::size_t              number = 0, first = 0;
    while (std::getline(in, line))
    {
      ++number;
      if (joined.empty())
        first = number;
      // Continuation lines end in a backslash.
      const std::string t = trim(line);
      if (!t.empty() && t.back() == '\\')
      {
        joined += t.substr(0, t.size() - 1) + " ";
        continue;
      }
      joined += line;
      std::string text = joined;
      joined.clear();
      const auto hash = text.find('#');
      if (hash != std::string::npos)
        text = text.substr(0, hash);
      text = collapse(text);
      if (text.rfind("subsection ", 0) == 0)
        path.push_back(collapse(text.substr(11)));
      else if (text == "end")
      {
        if (!path.empty())
          path.pop_back();
      }
      else if (text.rfind("set ", 0) == 0)
      {
        const auto eq = text.find('=');
        if (eq == std::string::npos)
          continue;
        PrmSetting s;
        for (const auto &p : path)
          s.entry += p + "/";
        s.entry += collapse(text.substr(4, eq - 4));
        s.value     = trim(text.substr(eq + 1));
        s.line      = first;
        s.last_line = number;
        settings.push_back(std::move(s));
      }
    }
    return settings;
  }

  std::string
  apply_prm_overrides(const std::string              &text,
                      const std::vector<PrmOverride> &overrides)
  {
    // The overrides by entry, in the order first given, the later value of
    // an entry given twice.
    std::vector<PrmOverride> pending;
    for (const auto &o : overrides)
    {
      PrmOverride c{collapse(o.entry), o.value};
      bool        seen = false;
      for (auto &p : pending)
        if (p.entry == c.entry)
        {
          p.value = c.value;
          seen    = true;
        }
      if (!seen)
        pending.push_back(c);
    }
    const auto name_of = [](const std::string &entry)
    { return entry.substr(entry.rfind('/') + 1); };

    // The text's lines with their line ends.
    std::vector<std::string> lines;
    for (std::size_t start = 0; start < text.size();)
    {
      const auto end  = text.find('\n', start);
      const auto next = end == std::string::npos ? text.size() : end + 1;
      lines.push_back(text.substr(start, next - start));
      start = next;
    }
    std::istringstream in(text);
    std::vector<bool>  keep(lines.size(), true);
    for (const auto &s : read_prm_settings(in))
      for (auto it = pending.begin(); it != pending.end(); ++it)
        if (it->entry == s.entry)
        {
          for (std::size_t l = s.line; l <= s.last_line; ++l)
            keep[l - 1] = false;
          if (it->value)
          {
            std::string &first = lines[s.line - 1];
            const auto   b     = first.find_first_not_of(" \t");
            first = first.substr(0, b == std::string::npos ? 0 : b) + "set "
                    + name_of(it->entry) + " = " + *it->value + "\n";
            keep[s.line - 1] = true;
          }
          pending.erase(it);
          break;
        }

    std::string out;
    for (std::size_t l = 0; l < lines.size(); ++l)
      if (keep[l])
        out += lines[l];
    if (!out.empty() && out.back() != '\n')
      out += '\n';
    bool header = false;
    for (const auto &p : pending)
    {
      if (!p.value)
        continue; // not set in the text: its default holds already
      if (!header)
        out += "# overrides\n";
      header = true;
      std::vector<std::string> parts;
      std::string              rest = p.entry;
      for (auto slash = rest.find('/'); slash != std::string::npos;
           slash      = rest.find('/'))
      {
        parts.push_back(rest.substr(0, slash));
        rest = rest.substr(slash + 1);
      }
      for (const auto &sub : parts)
        out += "subsection " + sub + "\n";
      out += "  set " + rest + " = " + *p.value + "\n";
      for (std::size_t i = 0; i < parts.size(); ++i)
        out += "end\n";
    }
    return out;
  }
} // namespace permeate
