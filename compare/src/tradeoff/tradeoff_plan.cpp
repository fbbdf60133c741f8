#include <algorithm>
#include <cmath>
#include <string>

#include "rampart/compare/core/output.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"
#include "rampart/compare/jobs/dlo_job.hpp"
#include "rampart/compare/tradeoff/tradeoff.hpp"

namespace rampart::compare {

ScenePlan plan_tradeoff(const Case& c, const TradeoffOptions& options) {
  const std::string& kind = c.get_string("scene.kind");
  if (kind != "compare" && kind != "wall")
    throw InputError("scene.kind = \"" + kind +
                         "\": the tradeoff measures a wall case (scene.kind "
                         "= \"compare\" or \"wall\")",
                     "scene.kind");
  if (!(options.budget_minutes > 0) || !std::isfinite(options.budget_minutes))
    throw InputError("--budget = " + format_number(options.budget_minutes) +
                         ": must be a positive number of minutes",
                     "budget");
  if (options.seeds < 0 || options.seeds > 100)
    throw InputError("--seeds = " + std::to_string(options.seeds) +
                         ": must be in [1, 100] (0: compare.seeds, at least 2)",
                     "seeds");
  ScenePlan plan;
  plan.scene = "tradeoff";
  plan.check("a wall case, --budget, --seeds");
  Case wall = c;
  wall.set("scene.kind", std::string("wall"));
  plan.append(plan_dem_wall_job(wall), "dem_wall.");
  (void)dlo_solver_options(c);
  plan.check("DLO solver options");
  plan.add_cost("budget", options.budget_minutes, "minutes",
                "--budget: settings that would end past it are not started");
  const double seeds =
      options.seeds > 0
          ? options.seeds
          : std::max<double>(2.0,
                             static_cast<double>(c.get_int("compare.seeds")));
  plan.add_cost("seeds", seeds, "DEM runs per setting",
                "--seeds, or compare.seeds (at least 2)");
  return plan;
}

}  // namespace rampart::compare
