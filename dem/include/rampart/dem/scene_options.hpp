// Option groups shared by the DEM scenes (wall, biaxial). Field names
// follow the case-file keys: particles.size is `particles.size`, dem.dt is
// `dem.dt`, and so on, so a refused field already names its key.
#pragma once

#include <string>

#include "rampart/base/invalid.hpp"
#include "rampart/dem/ramps.hpp"
#include "rampart/packing/shapes.hpp"

namespace rampart::dem {

struct SceneParticles {
  packing::ShapeFamily shape = packing::ShapeFamily::kDodecagon;
  double size = 1.0;          // m; bounding-circle diameter
  double size_max = 1.0;      // m; > size: uniform size range
  double aspect_ratio = 1.0;  // >= 1
  int vertices = 12;          // dodecagon / ngon, [3, 64]
  double density = 2660.0;    // kg/m3, > 0
  double friction = 0.4663;   // inter-particle during testing, [0, 2]
};

struct ScenePacking {
  double skin = 0.001;  // m; contact skin (polygon radius), [0, 0.05]
};

struct SceneDem {
  double dt = 1.0 / 60.0;              // s; (0, 0.1]
  int velocity_iterations = 8;         // [1, 1000]
  int position_iterations = 3;         // [1, 1000]
  double gravity = 0.1;                // m/s2 during deposition, > 0
  double deposition_friction = 0.1;    // [0, 2]
  long deposition_max_steps = 200000;  // settle step limit
};

// Checks the shared groups; on failure `why` names the field by its case
// key, with its value and the rule ("dem.dt = 0: must be in (0, 0.1] s").
bool validate_scene_groups(const SceneParticles& particles,
                           const ScenePacking& packing, const SceneDem& dem,
                           const RampOptions& ramp, std::uint64_t seed,
                           Invalid* why = nullptr);

// The shape options of generated particles (seed = the scene seed).
packing::ShapeOptions scene_shape_options(const SceneParticles& particles,
                                          std::uint64_t seed);

}  // namespace rampart::dem
