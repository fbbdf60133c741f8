// What a run will do, found before it computes anything: the checks it
// made (every one a run makes before its first step or solve) and its
// predicted cost. A scene's plan function throws the InputError the run
// would throw; the run calls it first, `--dry-run` calls it alone
// (docs/user-guide.md, "Checking a run first"). The jobs, the pipeline,
// the studies and the tradeoff fill it; the command line prints it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rampart::compare {

// One predicted count: its value, unit and how it was found.
struct PlanCost {
  std::string name;  // "wall.motion_steps"
  double value = 0;
  std::string unit;  // "steps", "particles", "runs", "bytes", ...
  std::string how;   // the rule that gives it
};

struct ScenePlan {
  std::string scene;                 // scene.kind (or the command's)
  std::vector<std::string> checked;  // the checks passed, in order
  std::vector<std::string> inputs;   // files a run reads
  std::vector<PlanCost> cost;

  void check(std::string what) { checked.push_back(std::move(what)); }
  void add_cost(std::string name, double value, std::string unit,
                std::string how);
  // A part's checks, inputs and costs, each cost named `prefix` + its name
  // (the comparison's "dem_wall." ...).
  void append(const ScenePlan& part, const std::string& prefix);
  // The cost named `name`, or 0.
  double cost_of(const std::string& name) const;
};

// {"scene", "checked": [...], "inputs": [...], "cost": {name: {"value",
// "unit", "how"}}}.
void to_json(nlohmann::json& j, const ScenePlan& plan);

}  // namespace rampart::compare
