// The `dlo-blocks` scene: rigid-block limit analysis of the wall on an
// in-situ packing (blocks.packing, or the case's own in-situ wall
// packing, the one the DEM wall places), written as summary.json,
// mechanism.json, mechanism.svg, packing.json and case.resolved.toml.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/scene_plan.hpp"
#include "rampart/dlo/block_wall.hpp"

namespace rampart::compare {

// Block, wall and support settings of a case: particles.friction (mu),
// particles.density (rho_s, with g = 9.81 m/s2), wall.condition,
// wall.mode, wall.friction, blocks.cohesion, blocks.base_friction,
// blocks.surcharge, dlo.raise (0: 5 mean cell sizes).
dlo::BlockWallOptions block_wall_options(const Case& c);

// Every check the run makes before it solves: a blocks.packing file read
// and checked and the wall problem built from it, or, for the case's own
// packing, the checks before it is tessellated. Its size: blocks,
// interfaces. Throws the run's InputError.
ScenePlan plan_dlo_blocks_job(const Case& c);

// Solves and writes every output; throws InputError for an unreadable or
// unusable packing and SolveError (exit 3) when the LP has no optimum
// (no equilibrium, no mechanism, numerical failure).
nlohmann::json run_dlo_blocks_job(const Case& c,
                                  const std::filesystem::path& dir);

}  // namespace rampart::compare
