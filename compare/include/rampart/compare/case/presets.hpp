// Speed-accuracy presets (`[dem] preset`, `[dlo] preset`; docs/tradeoffs.md):
// each names values for a few fields, used for every one of them the case
// file and --set leave out. "balanced" is the schema's defaults, the
// source's protocol. DEM "fast" is the protocol validated at full scale
// against it (docs/tradeoffs.md, "Presets at full scale"): the source's
// set-up, then the test at twice the time step, half the iterations and
// the loading rate of a target inertial number. DEM "accurate" halves the step
// and doubles the iterations of the whole run. DLO "fast" uses a quarter of the
// nodes, "accurate" four times.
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
  // A field that stands for the same thing (the speed an inertial number
  // replaces): given where it would win, it keeps the preset's value out.
  std::string_view same_as = {};
};

// The fields preset `name` ("fast" | "balanced" | "accurate") of `group`
// ("dem" | "dlo") sets; empty for an unknown pair.
std::vector<PresetValue> preset_values(std::string_view group,
                                       std::string_view name);

// Sets, for dem.preset and dlo.preset, the preset's fields: a preset from
// the overrides (--set) replaces the file's values of its fields, one
// from the file only fills what the file leaves out, and either way a
// field the overrides give wins. `from_file` and `from_overrides` are the
// keys each gave; each field the preset sets joins the set of its
// preset's source, so that what follows (apply_inertial_numbers) ranks it
// as given there.
void apply_presets(Case& c, std::set<std::string>& from_file,
                   std::set<std::string>& from_overrides);

}  // namespace rampart::compare
