#include "rampart/compare/core/scene_plan.hpp"

#include <algorithm>

namespace rampart::compare {

void ScenePlan::add_cost(std::string name, double value, std::string unit,
                         std::string how) {
  cost.push_back({std::move(name), value, std::move(unit), std::move(how)});
}

void ScenePlan::append(const ScenePlan& part, const std::string& prefix) {
  checked.insert(checked.end(), part.checked.begin(), part.checked.end());
  for (const std::string& in : part.inputs)
    if (std::find(inputs.begin(), inputs.end(), in) == inputs.end())
      inputs.push_back(in);
  for (const PlanCost& c : part.cost)
    cost.push_back({prefix + c.name, c.value, c.unit, c.how});
}

double ScenePlan::cost_of(const std::string& name) const {
  for (const PlanCost& c : cost)
    if (c.name == name) return c.value;
  return 0;
}

void to_json(nlohmann::json& j, const ScenePlan& plan) {
  nlohmann::json cost = nlohmann::json::object();
  for (const PlanCost& c : plan.cost)
    cost[c.name] = {{"value", c.value}, {"unit", c.unit}, {"how", c.how}};
  j = {{"scene", plan.scene},
       {"checked", plan.checked},
       {"inputs", plan.inputs},
       {"cost", cost}};
}

}  // namespace rampart::compare
