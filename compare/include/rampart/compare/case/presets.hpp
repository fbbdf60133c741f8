// Speed-accuracy presets (`[dem] preset`, `[dlo] preset`; docs/tradeoffs.md):
// each names values for a few fields, used for every one of them the case
// file and --set leave out. "balanced" is the schema's defaults; "fast"
// halves the DEM's time resolution and iterations (a quarter of the DLO's
// nodes), "accurate" doubles them (four times the nodes).
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "rampart/compare/case/case_schema.hpp"

namespace rampart::compare {

struct PresetValue {
  std::string_view key;
  FieldValue value;
};

// The fields preset `name` ("fast" | "balanced" | "accurate") of `group`
// ("dem" | "dlo") sets; empty for an unknown pair.
std::vector<PresetValue> preset_values(std::string_view group,
                                       std::string_view name);

// Sets, for dem.preset and dlo.preset, the preset's fields: a preset from
// the overrides (--set) replaces the file's values of its fields, one
// from the file only fills what the file leaves out, and either way a
// field the overrides give wins. `from_file` and `from_overrides` are the
// keys each gave.
void apply_presets(Case& c, const std::set<std::string>& from_file,
                   const std::set<std::string>& from_overrides);

}  // namespace rampart::compare
