// The `biaxial` scene: the DEM biaxial test from a case file, written as
// series.csv, summary.json and case.resolved.toml.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/scene_plan.hpp"
#include "rampart/dem/biaxial_scene.hpp"

namespace rampart::compare {

// The scene's options from the case (scene, biaxial, particles,
// packing.skin, dem, output.interval); throws InputError naming the key.
dem::BiaxialSceneOptions dem_biaxial_options(const Case& c);

// Every check the run makes before its first step (the options, the
// step cap, the Voronoi backfill's seed and IMC options) and its cost:
// particles, shearing steps. Throws the run's InputError.
ScenePlan plan_dem_biaxial_job(const Case& c);

// Runs the scene and writes its outputs; throws InputError for options the
// scene rejects and SolveError (exit 3) for a blow-up or a step limit.
nlohmann::json run_dem_biaxial_job(const Case& c,
                                   const std::filesystem::path& dir);

}  // namespace rampart::compare
