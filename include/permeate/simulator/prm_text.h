// The one reader of deal.II parameter-file text in the project: the `set'
// lines with the full path of their entry, for the checks deal.II's
// ParameterHandler does not make (an entry set twice), for the scene's
// fingerprint, and for the overrides the scripts and tests apply to a scene
// (the tool permeate-prm, source/simulator/prm_tool.cc, which
// scripts/prm_overrides.py calls). The values themselves are always read by
// ParameterHandler. No deal.II here: the tool is built without it.
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace permeate
{
  /// One `set' line: "Subsection/.../Entry" (runs of blanks collapsed to
  /// one, as deal.II compares names), the value as written (trimmed), and
  /// the number of the line it starts on.
  struct PrmSetting
  {
    std::string entry;
    std::string value;
    std::size_t line = 0;
    /// The last line of the setting (after its continuation lines).
    std::size_t last_line = 0;
  };

  /// The `set' lines of parameter-file text, in order: comments (#) and
  /// continuation lines (a trailing backslash) as deal.II reads them,
  /// `subsection' and `end' tracked; a `set' line without `=' is skipped
  /// (ParameterHandler reports it).
  std::vector<PrmSetting>
  read_prm_settings(std::istream &in);

  /// An override of one entry, "Subsection/.../Entry" (or "Entry" at the
  /// top level): its new value, or none to remove its `set' line (its
  /// default then holds).
  struct PrmOverride
  {
    std::string                entry;
    std::optional<std::string> value;
  };

  /// @p text with @p overrides applied. The first `set' line of an
  /// overridden entry is replaced in place by `set <Entry> = <value>' with
  /// its indentation (or removed, with its continuation lines); the
  /// entries the text does not set are appended after a line `# overrides',
  /// each in its subsections. permeate refuses an entry set twice, so an
  /// override never adds a second `set' line for an entry the text sets.
  /// An entry given twice in @p overrides takes the later value.
  std::string
  apply_prm_overrides(const std::string              &text,
                      const std::vector<PrmOverride> &overrides);
} // namespace permeate
