#include "rampart/compare/case/presets.hpp"

#include "rampart/compare/case/case_file.hpp"

namespace rampart::compare {

std::vector<PresetValue> preset_values(std::string_view group,
                                       std::string_view name) {
  using V = std::vector<PresetValue>;
  if (group == "dem") {
    // Time step and solver iterations: half and double the defaults.
    if (name == "fast")
      return V{{"dem.dt", 1.0 / 30.0},
               {"dem.velocity_iterations", std::int64_t{4}},
               {"dem.position_iterations", std::int64_t{2}}};
    if (name == "balanced")
      return V{{"dem.dt", 0.0166667},
               {"dem.velocity_iterations", std::int64_t{8}},
               {"dem.position_iterations", std::int64_t{3}}};
    if (name == "accurate")
      return V{{"dem.dt", 1.0 / 120.0},
               {"dem.velocity_iterations", std::int64_t{16}},
               {"dem.position_iterations", std::int64_t{6}}};
  }
  if (group == "dlo") {
    if (name == "fast")
      return V{{"dlo.nodes", std::int64_t{500}}, {"dlo.adaptive", true}};
    if (name == "balanced")
      return V{{"dlo.nodes", std::int64_t{2000}}, {"dlo.adaptive", true}};
    if (name == "accurate")
      return V{{"dlo.nodes", std::int64_t{8000}}, {"dlo.adaptive", true}};
  }
  return {};
}

void apply_presets(Case& c, const std::set<std::string>& from_file,
                   const std::set<std::string>& from_overrides) {
  for (const std::string group : {"dem", "dlo"}) {
    const bool set_now = from_overrides.count(group + ".preset") > 0;
    for (const PresetValue& p :
         preset_values(group, c.get_string(group + ".preset"))) {
      const std::string key(p.key);
      if (from_overrides.count(key) || (!set_now && from_file.count(key)))
        continue;
      c.set(p.key, p.value);
    }
  }
}

}  // namespace rampart::compare
