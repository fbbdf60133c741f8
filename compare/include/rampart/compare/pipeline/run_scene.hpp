// Runs the scene a resolved case describes (its scene.kind) into a folder:
// what `rampart run` and every run of a sweep do.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "rampart/compare/case/case_file.hpp"

namespace rampart::compare {

// The scene's summary.json content; throws the scene's errors (InputError
// for a scene.kind with no runner).
nlohmann::json run_scene(const Case& c, const std::filesystem::path& dir);

// The InputError (key scene.kind) of a scene.kind with no runner.
[[noreturn]] void throw_unknown_scene(const std::string& kind);

// One run of a study (a sweep's CaseRunner, study/sweep.hpp): run_scene,
// except that a comparison runs in one process (the sweep's workers are
// the parallelism) with one biaxial cache for the whole study,
// STUDY_OUT/cache.
void run_study_scene(const Case& c, const std::filesystem::path& dir,
                     const std::filesystem::path& study_out);

}  // namespace rampart::compare
