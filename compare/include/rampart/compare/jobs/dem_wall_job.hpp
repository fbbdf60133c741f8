// The `wall` scene: the DEM retaining-wall test from a case file, written
// as series.csv, snapshots.json, summary.json and case.resolved.toml.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/scene_plan.hpp"
#include "rampart/dem/wall_scene.hpp"

namespace rampart::compare {

// The scene's options from the case (scene, wall, particles, packing.skin,
// dem, output tables); throws InputError naming the key.
dem::WallSceneOptions dem_wall_options(const Case& c);

// W / H: wall.width_ratio, or with wall.width_from = "mechanism" the reach
// of Coulomb's critical plane from the toe, cot t (earth_pressure.hpp), for
// phi = wall.mechanism_phi and delta = the wall contacts' friction
// atan(sqrt(wall.friction x particles.friction)) capped at phi, plus
// wall.width_margin particle sizes.
double wall_width_ratio(const Case& c);

// Every check the run makes before its first step (the options, the
// step cap, the Voronoi backfill's seed and IMC options) and its cost:
// particles, motion steps. Throws the run's InputError.
ScenePlan plan_dem_wall_job(const Case& c);

// Runs the scene and writes its outputs; throws InputError for options the
// scene rejects and SolveError (exit 3) for a blow-up or a step limit.
nlohmann::json run_dem_wall_job(const Case& c,
                                const std::filesystem::path& dir);

}  // namespace rampart::compare
