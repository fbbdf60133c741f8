// What the DEM scenes share (wall_scene_stages.cpp,
// biaxial_scene_stages.cpp): the stages run in turn, the World made from
// the scene groups, the particles a scene starts from (generated shapes
// or a backfill), their deposition or in-situ placement, the cadence of
// the rows and the caps on the motion, and the run's counts in the
// summary. Each scene composes these in its own stages; what differs
// (container, boundaries, motion, measurements) stays in the scene.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>

#include "deposition.hpp"
#include "rampart/dem/run_status.hpp"
#include "rampart/dem/scene_options.hpp"
#include "rampart/dem/stage_cost.hpp"
#include "rampart/dem/world.hpp"
#include "rampart/packing/packing.hpp"

namespace rampart::dem {

// Deposition aims at the fill plus this many particle sizes, so that the
// trim that follows leaves a level surface (particle sizes).
inline constexpr double kTrimSizes = 1.5;
// Width of the strips World::compact orders the particles in, in particle
// sizes: a strip's particles touch their neighbours in the strip and the
// two strips beside it.
inline constexpr double kCompactStripSizes = 4.0;

// --- running --------------------------------------------------------------

// Seconds of wall clock since construction.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                         start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Runs a scene's stages in order and stops after the first that fails
// (RunStatus::failed: a blow-up or invalid input; a step limit is an
// outcome, the next stage runs). Returns the last stage's status. Each
// stage's steps, time and particles are appended to `log`; `world` is the
// scene's world (null until the build stage makes it).
template <typename Scene>
struct Stage {
  const char* name;
  RunStatus (Scene::*run)();
};

template <typename Scene>
RunStatus run_stages(Scene* scene, std::initializer_list<Stage<Scene>> stages,
                     const std::unique_ptr<World>& world,
                     std::vector<StageCost>* log) {
  RunStatus s;
  for (const Stage<Scene>& stage : stages) {
    const long steps0 = world ? world->step_count() : 0;
    const Stopwatch clock;
    s = (scene->*stage.run)();
    StageCost cost;
    cost.stage = stage.name;
    cost.seconds = clock.seconds();
    if (world) {
      cost.steps = world->step_count() - steps0;
      cost.particles = static_cast<int>(world->particle_bodies().size());
    }
    log->push_back(cost);
    if (s.failed()) break;
  }
  return s;
}

// --- build ------------------------------------------------------------------

// The World of a scene: dem's step settings and gravity, packing's skin.
// Null, with `why`, when the World refuses the settings.
std::unique_ptr<World> make_scene_world(const SceneDem& dem,
                                        const ScenePacking& packing,
                                        Invalid* why);

// From the test's first step on (the wall's motion, the shearing): the
// World steps at dem's test settings (the set-up may have stepped at
// dem.setup_*).
void use_test_stepping(World* world, const SceneDem& dem);

// Largest distance of a shape's points from its pose origin (m).
double bounding_radius(const packing::ParticleShape& shape);
// Mean bounding-circle diameter (m); 0 for no particles.
double mean_diameter(const packing::ParticleList& particles);

// Generated shapes to deposit for a fill `width` wide and `depth` deep at
// an assumed solid fraction of 0.8, plus 5 %.
int deposit_count(double width, double depth, double mean_area);

// How many generated shapes a scene without a backfill makes: `count` of
// the sample's mean bounding diameter and mean area, as scene_shapes
// computes it (the same sample, so the same number).
int generated_count(const packing::ShapeOptions& shapes,
                    const std::function<int(double, double)>& count);

// The particles a scene starts from.
struct SceneShapes {
  // In-situ backfills moved so that the domain's lower-left corner is at
  // (0, 0).
  packing::ParticleList particles;
  // m; the mean size of `particles`: bounding-circle diameter of
  // generated shapes, equivalent diameter of a backfill's.
  double d = 0.0;
  // m; the size the scene's container is made for: for generated shapes
  // that of a 200-shape sample, which also sets how many are made; for a
  // backfill d.
  double sizing_d = 0.0;
};

// A backfill's particles, or as many generated shapes as `count(d, mean
// area)` asks for, d and the mean area from a sample. Refuses an empty
// backfill (kInvalidInput).
RunStatus scene_shapes(const std::optional<SceneBackfill>& backfill,
                       const packing::ShapeOptions& shapes,
                       const std::function<int(double, double)>& count,
                       SceneShapes* out);

// --- deposit ----------------------------------------------------------------

// The deposition of a scene's particles into `container`, whose side
// walls are frictionless: they fall under dem.gravity at
// dem.deposition_friction, placed from the scene's seed.
DepositionOptions scene_deposition(const SceneParticles& particles,
                                   const SceneDem& dem, std::uint64_t seed,
                                   Container container);

// In-situ packings: each particle a body where it is. Stops at the first
// the World refuses (kInvalidInput, its message).
RunStatus place_particles(World* world, const packing::ParticleList& particles,
                          double density, double friction);

// --- motion -----------------------------------------------------------------

// A row every `interval` of a measure that grows with the motion (the
// wall's d/H, the biaxial's axial strain).
class RowCadence {
 public:
  explicit RowCadence(double interval) : interval_(interval) {}
  // Whether x has reached the next row's multiple of the interval.
  bool due(double x) const { return x >= next_ * interval_ - 1e-12; }
  // After a row at x: the next at the first multiple beyond x.
  void recorded(double x) {
    next_ = static_cast<long>(std::floor(x / interval_ + 1e-9)) + 1;
  }

 private:
  double interval_;
  long next_ = 1;
};

// The caps on a scene's motion. The clock starts at construction and is
// read every 100 steps only.
class MotionLimits {
 public:
  explicit MotionLimits(const SceneLimits& limits) : limits_(limits) {}
  // After step k: empty within the caps, else the cap reached, as
  // "limits.max_steps = 10000" or "limits.max_seconds = 60".
  std::string reached(long k) const;

 private:
  SceneLimits limits_;
  Stopwatch clock_;
};

// --- summarise --------------------------------------------------------------

// The counts every scene summary carries: particles left, all steps of
// the run, wall clock, and the particle size d (m).
template <typename Summary>
void summarise_run(const World* world, double seconds, double d, Summary* s) {
  s->particle_size = d;
  s->particles = world ? static_cast<int>(world->particle_bodies().size()) : 0;
  s->steps = world ? world->step_count() : 0;
  s->seconds = seconds;
  s->ms_per_step = s->steps > 0 ? 1000.0 * seconds / s->steps : 0.0;
}

}  // namespace rampart::dem
