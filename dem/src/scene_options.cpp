#include "rampart/dem/scene_options.hpp"

#include <cmath>
#include <utility>

namespace rampart::dem {
namespace {

bool in(double v, double lo, double hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}

}  // namespace

bool parse_deposition_rest(const std::string& name, DepositionRest* rest) {
  if (name == "speed") {
    *rest = DepositionRest::kSpeed;
    return true;
  }
  if (name == "height") {
    *rest = DepositionRest::kHeight;
    return true;
  }
  return false;
}

Stepping SceneDem::test_stepping() const {
  return {dt, velocity_iterations, position_iterations};
}

Stepping SceneDem::setup_stepping() const {
  return {setup_dt > 0 ? setup_dt : dt,
          setup_velocity_iterations > 0 ? setup_velocity_iterations
                                        : velocity_iterations,
          setup_position_iterations > 0 ? setup_position_iterations
                                        : position_iterations};
}

packing::ShapeOptions scene_shape_options(const SceneParticles& particles,
                                          std::uint64_t seed) {
  packing::ShapeOptions s;
  s.family = particles.shape;
  s.size = particles.size;
  s.size_max = particles.size_max;
  s.aspect_ratio = particles.aspect_ratio;
  s.vertices = particles.vertices;
  s.seed = seed;
  return s;
}

bool validate_scene_groups(const SceneParticles& particles,
                           const ScenePacking& packing, const SceneDem& dem,
                           const RampOptions& ramp, std::uint64_t seed,
                           Invalid* why) {
  const SceneParticles& p = particles;
  if (!in(p.size, 0.01, 100.0))
    return refuse(why, "particles.size", p.size, "must be in [0.01, 100] m");
  if (!in(p.size_max, p.size, 100.0))
    return refuse(why, "particles.size_max", p.size_max,
                  "must be in [particles.size, 100] m");
  if (!in(p.aspect_ratio, 1.0, 10.0))
    return refuse(why, "particles.aspect_ratio", p.aspect_ratio,
                  "must be in [1, 10]");
  if (p.vertices < 3 || p.vertices > 64)
    return refuse(why, "particles.vertices", p.vertices, "must be in [3, 64]");
  // Box2D keeps masses in floats: a density that rounds to a denormal or
  // to 0 gives massless bodies and NaN forces. 1 kg/m3 is below any
  // granular solid (polystyrene beads are ~15).
  if (!in(p.density, 1.0, 1e6))
    return refuse(why, "particles.density", p.density,
                  "must be in [1, 1e6] kg/m3");
  if (!in(p.friction, 0.0, 2.0))
    return refuse(why, "particles.friction", p.friction, "must be in [0, 2]");
  if (!in(packing.skin, 0.0, 0.05))
    return refuse(why, "packing.skin", packing.skin, "must be in [0, 0.05] m");
  // Box2D steps in floats, where a step below ~1e-38 s is 0 and the run
  // would go to its step cap without moving; 1e-5 s is 1/1667 of Li's
  // (2020, ch. 5) 1/60 s, finer than any step that changes a result.
  if (!in(dem.dt, 1e-5, 0.1))
    return refuse(why, "dem.dt", dem.dt, "must be in [1e-5, 0.1] s");
  if (dem.velocity_iterations < 1 || dem.velocity_iterations > 1000)
    return refuse(why, "dem.velocity_iterations", dem.velocity_iterations,
                  "must be in [1, 1000]");
  if (dem.position_iterations < 1 || dem.position_iterations > 1000)
    return refuse(why, "dem.position_iterations", dem.position_iterations,
                  "must be in [1, 1000]");
  if (dem.setup_dt != 0.0 && !in(dem.setup_dt, 1e-5, 0.1))
    return refuse(why, "dem.setup_dt", dem.setup_dt,
                  "must be 0 (as dem.dt) or in [1e-5, 0.1] s");
  if (dem.setup_velocity_iterations < 0 || dem.setup_velocity_iterations > 1000)
    return refuse(why, "dem.setup_velocity_iterations",
                  dem.setup_velocity_iterations,
                  "must be 0 (as dem.velocity_iterations) or in [1, 1000]");
  if (dem.setup_position_iterations < 0 || dem.setup_position_iterations > 1000)
    return refuse(why, "dem.setup_position_iterations",
                  dem.setup_position_iterations,
                  "must be 0 (as dem.position_iterations) or in [1, 1000]");
  if (!in(dem.gravity, 0.0, 100.0) || dem.gravity == 0.0)
    return refuse(why, "dem.gravity", dem.gravity, "must be in (0, 100] m/s2");
  if (!in(dem.deposition_friction, 0.0, 2.0))
    return refuse(why, "dem.deposition_friction", dem.deposition_friction,
                  "must be in [0, 2]");
  if (dem.deposition_max_steps < 1)
    return refuse(why, "dem.deposition_max_steps", dem.deposition_max_steps,
                  "must be >= 1");
  if (ramp.changes < 1)
    return refuse(why, "ramp.changes", ramp.changes, "must be >= 1");
  if (ramp.steps_between < 0)
    return refuse(why, "ramp.steps_between", ramp.steps_between,
                  "must be >= 0");
  Invalid shape_why;
  if (!scene_shape_options(particles, seed).validate(&shape_why)) {
    if (why) *why = renamed(shape_why, "particles." + shape_why.field);
    return false;
  }
  return true;
}

SceneBackfill SceneBackfill::deposited(packing::ParticleList particles) {
  SceneBackfill b;
  b.particles = std::move(particles);
  return b;
}

SceneBackfill SceneBackfill::placed(const packing::Packing& packing) {
  SceneBackfill b;
  b.particles = packing::particles_from_cells(packing);
  b.in_situ = true;
  b.domain = packing.domain;
  return b;
}

}  // namespace rampart::dem
