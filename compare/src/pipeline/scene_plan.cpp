#include "rampart/compare/pipeline/scene_plan.hpp"

#include <string>

#include "rampart/compare/jobs/dem_biaxial_job.hpp"
#include "rampart/compare/jobs/dem_wall_job.hpp"
#include "rampart/compare/jobs/dlo_blocks_job.hpp"
#include "rampart/compare/jobs/dlo_job.hpp"
#include "rampart/compare/jobs/pack_job.hpp"
#include "rampart/compare/pipeline/run_scene.hpp"

namespace rampart::compare {

ScenePlan plan_scene(const Case& c, const std::filesystem::path& dir,
                     const CompareRunOptions& options) {
  const std::string& kind = c.get_string("scene.kind");
  if (kind == "pack") return plan_pack_job(c);
  if (kind == "dlo-wall") return plan_dlo_wall_job(c);
  if (kind == "wall") return plan_dem_wall_job(c);
  if (kind == "biaxial") return plan_dem_biaxial_job(c);
  if (kind == "dlo-blocks") return plan_dlo_blocks_job(c);
  if (kind == "dlo-footing") return plan_dlo_footing_job(c);
  if (kind == "compare") return plan_compare_job(c, dir, options);
  throw_unknown_scene(kind);
}

}  // namespace rampart::compare
