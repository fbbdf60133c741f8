// The plan of any scene a case describes (its scene.kind), as `rampart
// run --dry-run` and a sweep's checks use it, and the comparison's own:
// every check the run makes before it computes, and its predicted cost
// (jobs/scene_plan.hpp).
#pragma once

#include <filesystem>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/scene_plan.hpp"
#include "rampart/compare/pipeline/compare_job.hpp"

namespace rampart::compare {

// The plan of the scene's job (plan_dem_wall_job, plan_dlo_wall_job, ...,
// plan_compare_job); throws the InputError its run would throw, also for
// a scene.kind with no runner.
ScenePlan plan_scene(const Case& c, const std::filesystem::path& dir,
                     const CompareRunOptions& options = {});

// The comparison's checks before its first run: the DEM wall of every
// configuration, the biaxial test's options (compare.phi_source =
// "biaxial"), the block analysis' (an in-situ Voronoi backfill), the DLO's
// solver options (its geometry comes from the DEM). Its cost: runs by
// kind (the biaxial test none when OPTIONS.cache, default DIR/cache,
// holds it), particle steps summed over the DEM walls.
ScenePlan plan_compare_job(const Case& c, const std::filesystem::path& dir,
                           const CompareRunOptions& options = {});

}  // namespace rampart::compare
