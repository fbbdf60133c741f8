// What each stage of a scene cost: its Box2D steps, its wall-clock time
// and the particles in the world when it ended. summary.json's "stages";
// what a run's set-up and motion take apart, and what the cost model
// (rampart/compare/core/run_cost.hpp) is checked against.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace rampart::dem {

struct StageCost {
  std::string stage;  // build, deposit, trim, ramp, confine, shear, ...
  long steps = 0;
  double seconds = 0;
  int particles = 0;  // at the end of the stage
};

// [{"stage", "steps", "seconds", "particles", "us_per_particle_step"}],
// the last null for a stage of no steps.
nlohmann::json stages_json(const std::vector<StageCost>& stages);

}  // namespace rampart::dem
