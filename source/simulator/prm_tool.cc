// permeate-prm: the parameter-file reader of include/permeate/simulator/
// prm_text.h as a small tool without deal.II, so that the scripts and the
// tests change and read scenes with the program's own reader instead of
// one of their own (scripts/prm_overrides.py calls it).
//
//   permeate-prm override FILE [ENTRY=VALUE | ENTRY] ...
//       FILE ('-': standard input) with the overrides applied
//       (apply_prm_overrides(); ENTRY alone removes the entry's line), on
//       standard output;
//   permeate-prm entries FILE
//       one line "ENTRY<tab>VALUE" per `set' line of FILE, in order.
//
// ENTRY is "Subsection/.../Entry". Exit code 2 for a usage error or a file
// that cannot be read.
#include <permeate/simulator/prm_text.h>

#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  const char *const usage
    = "usage: permeate-prm override FILE [ENTRY=VALUE | ENTRY] ...\n"
      "       permeate-prm entries FILE\n"
      "FILE '-' reads standard input; ENTRY is Subsection/.../Entry.\n";

  bool
  read_all(const std::string &file, std::string &text)
  {
    if (file == "-")
    {
      text.assign(std::istreambuf_iterator<char>(std::cin), {});
      return true;
    }
    std::ifstream in(file);
    if (!in)
      return false;
    text.assign(std::istreambuf_iterator<char>(in), {});
    return true;
  }
} // namespace

int
main(int argc, char *argv[])
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  const bool override_mode = args.size() >= 2 && args[0] == "override";
  const bool entries_mode  = args.size() == 2 && args[0] == "entries";
  if (!override_mode && !entries_mode)
  {
    std::cerr << usage;
    return 2;
  }
  std::string text;
  if (!read_all(args[1], text))
  {
    std::cerr << "permeate-prm: cannot read `" << args[1] << "'\n";
    return 2;
  }
  if (entries_mode)
  {
    std::istringstream in(text);
    for (const auto &s : permeate::read_prm_settings(in))
      std::cout << s.entry << '\t' << s.value << '\n';
    return 0;
  }
  std::vector<permeate::PrmOverride> overrides;
  for (std::size_t i = 2; i < args.size(); ++i)
  {
    const auto eq = args[i].find('=');
    if (eq == std::string::npos)
      overrides.push_back({args[i], std::nullopt});
    else
      overrides.push_back({args[i].substr(0, eq), args[i].substr(eq + 1)});
  }
  std::cout << permeate::apply_prm_overrides(text, overrides);
  return 0;
}
