// Option groups shared by the DEM scenes (wall, biaxial). Field names
// follow the case-file keys: particles.size is `particles.size`, dem.dt is
// `dem.dt`, and so on, so a refused field already names its key.
#pragma once

#include <cstdint>
#include <string>

#include "rampart/base/invalid.hpp"
#include "rampart/packing/packing.hpp"
#include "rampart/packing/shapes.hpp"

namespace rampart::dem {

struct SceneParticles {
  packing::ShapeFamily shape = packing::ShapeFamily::kDodecagon;
  double size = 1.0;          // m; bounding-circle diameter
  double size_max = 1.0;      // m; > size: uniform size range
  double aspect_ratio = 1.0;  // >= 1
  int vertices = 12;          // dodecagon / ngon, [3, 64]
  double density = 2660.0;    // kg/m3, [1, 1e6]
  double friction = 0.4663;   // inter-particle during testing, [0, 2]
};

struct ScenePacking {
  double skin = 0.001;  // m; contact skin (polygon radius), [0, 0.05]
};

// Gradual changes to a settled assembly (the friction ramp, the biaxial's
// gravity ramp; ramps.hpp): `changes` increments, `steps_between` solver
// steps after each.
struct RampOptions {
  int changes = 10;         // number of increments, >= 1
  long steps_between = 30;  // solver steps after each increment, >= 0
};

// How a deposition decides the fall is over (deposition.hpp):
//   speed:  every body asleep, or the rms speed below 0.005 m/s for 60
//           steps (the source's rest: Box2D's sleep);
//   height: the speed rule or, whichever first, the mean height of the
//           particle centres, averaged over consecutive 5 s windows,
//           changing by less than 0.01 d. A tall
//           settled pile keeps "breathing" (the iterative solver's
//           compliance: a vertical oscillation of a few hundredths of d
//           with a period of seconds) long after it stopped rearranging,
//           and the speed rule waits for that to die out.
enum class DepositionRest { kSpeed, kHeight };
bool parse_deposition_rest(const std::string& name, DepositionRest* rest);

// A step's settings: time step and Box2D's solver iterations.
struct Stepping {
  double dt = 1.0 / 60.0;
  int velocity_iterations = 8;
  int position_iterations = 3;
};

struct SceneDem {
  double dt = 1.0 / 60.0;       // s; [1e-5, 0.1]
  int velocity_iterations = 8;  // [1, 1000]
  int position_iterations = 3;  // [1, 1000]
  // The set-up's stepping (deposit, ramps, the biaxial's confinement):
  // 0 = the same as the test's (dt and the iterations above), which
  // steps only the wall's motion or the biaxial's shearing. The deposited
  // density depends on the step (a coarser one packs tighter), so a fast
  // test can keep the source's set-up.
  double setup_dt = 0.0;               // s; 0 or [1e-5, 0.1]
  int setup_velocity_iterations = 0;   // 0 or [1, 1000]
  int setup_position_iterations = 0;   // 0 or [1, 1000]
  double gravity = 0.1;                // m/s2 during deposition, > 0
  double deposition_friction = 0.1;    // [0, 2]
  long deposition_max_steps = 200000;  // settle step limit
  DepositionRest deposition_rest = DepositionRest::kSpeed;
  // World::compact once the fall is over (before the friction or gravity
  // ramp): the same assembly, faster to step; false steps the world as it
  // fell, which is what every run did before compaction existed.
  bool compact = true;

  Stepping test_stepping() const;
  Stepping setup_stepping() const;  // each 0 replaced by the test's value
};

// The caps on a scene's motion (the wall's travel, the biaxial's
// shearing); a run that reaches one ends with kStepLimit.
struct SceneLimits {
  long max_steps = 10000000;  // cap on the motion's steps
  double max_seconds = 0.0;   // wall-clock cap of the motion, 0 = none
};

// A backfill given instead of generated shapes. Its particle size d is
// the mean equivalent diameter sqrt(4 A / pi), the size of a Voronoi
// cell. Deposited: the particles are dropped like generated shapes (e.g.
// Voronoi particles). In situ: they are placed where they are (a packing
// of skin-shrunk cells), the domain's lower-left corner moved to (0, 0);
// no deposition, no trim. Each scene says what its domain stands for
// (wall_scene.hpp, biaxial_scene.hpp).
struct SceneBackfill {
  packing::ParticleList particles;
  bool in_situ = false;
  packing::Rect domain;  // in situ only

  static SceneBackfill deposited(packing::ParticleList particles);
  static SceneBackfill placed(const packing::Packing& packing);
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
