// Runs the scene a resolved case describes (its scene.kind) into a folder:
// what `rampart run` and every run of a sweep do.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "rampart/compare/case/case_file.hpp"

namespace rampart::compare {

// The scene's summary.json content; throws the scene's errors (InputError
// for a scene.kind with no runner).
nlohmann::json run_scene(const Case& c, const std::filesystem::path& dir);

}  // namespace rampart::compare
