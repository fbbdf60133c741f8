#include "scene_skeleton.hpp"

#include <algorithm>
#include <sstream>
#include <utility>

namespace rampart::dem {
namespace {

// Solid fraction assumed for the particle count of a deposition, and the
// margin on the count.
constexpr double kSolidFraction = 0.8;
constexpr double kCountMargin = 1.05;
// Shapes generated to measure d and the mean area before the count.
constexpr int kSampleShapes = 200;

}  // namespace

std::unique_ptr<World> make_scene_world(const SceneDem& dem,
                                        const ScenePacking& packing,
                                        Invalid* why) {
  WorldOptions wo;
  // Built for the set-up; the test's stepping is set when it starts.
  const Stepping setup = dem.setup_stepping();
  wo.dt = setup.dt;
  wo.velocity_iterations = setup.velocity_iterations;
  wo.position_iterations = setup.position_iterations;
  wo.gravity = dem.gravity;
  wo.skin = packing.skin;
  if (!wo.validate(why)) return nullptr;
  return std::make_unique<World>(wo);
}

void use_test_stepping(World* world, const SceneDem& dem) {
  const Stepping test = dem.test_stepping();
  world->set_stepping(test.dt, test.velocity_iterations,
                      test.position_iterations);
}

double bounding_radius(const packing::ParticleShape& shape) {
  if (shape.kind == packing::ShapeKind::kDisc) return shape.radius;
  double r = 0.0;
  for (const packing::Vec2& v : shape.polygon.vertices())
    r = std::max(r, length(v));
  return r;
}

double mean_diameter(const packing::ParticleList& particles) {
  double sum = 0.0;
  for (const auto& p : particles) sum += 2.0 * bounding_radius(p.shape);
  return particles.empty() ? 0.0 : sum / static_cast<double>(particles.size());
}

int deposit_count(double width, double depth, double mean_area) {
  return static_cast<int>(
      std::ceil(kCountMargin * width * depth * kSolidFraction / mean_area));
}

int generated_count(const packing::ShapeOptions& shapes,
                    const std::function<int(double, double)>& count) {
  const packing::ParticleList sample =
      packing::make_particles(kSampleShapes, shapes);
  return count(mean_diameter(sample), packing::mean_particle_area(sample));
}

RunStatus scene_shapes(const std::optional<SceneBackfill>& backfill,
                       const packing::ShapeOptions& shapes,
                       const std::function<int(double, double)>& count,
                       SceneShapes* out) {
  if (backfill) {
    out->particles = backfill->particles;
    if (out->particles.empty())
      return {Termination::kInvalidInput, "backfill: no particles", 0};
    out->d = packing::mean_equivalent_diameter(out->particles);
    out->sizing_d = out->d;
    if (backfill->in_situ) {
      const Vec2 corner{backfill->domain.x0, backfill->domain.y0};
      for (auto& p : out->particles) p.position = p.position - corner;
    }
    return {};
  }
  const packing::ParticleList sample =
      packing::make_particles(kSampleShapes, shapes);
  out->sizing_d = mean_diameter(sample);
  out->particles = packing::make_particles(
      count(out->sizing_d, packing::mean_particle_area(sample)), shapes);
  out->d = mean_diameter(out->particles);
  return {};
}

DepositionOptions scene_deposition(const SceneParticles& particles,
                                   const SceneDem& dem, std::uint64_t seed,
                                   Container container) {
  DepositionOptions o;
  o.container = container;
  o.container.wall_friction = 0.0;  // the side walls frictionless
  o.density = particles.density;
  o.friction = dem.deposition_friction;
  o.seed = seed;
  o.max_steps = dem.deposition_max_steps;
  o.rest = dem.deposition_rest;
  return o;
}

RunStatus place_particles(World* world, const packing::ParticleList& particles,
                          double density, double friction) {
  for (const auto& p : particles) {
    const BodyResult b = world->add_particle(p, density, friction);
    if (!b.ok()) return {Termination::kInvalidInput, b.error, 0};
  }
  return {};
}

std::string MotionLimits::reached(long k) const {
  auto cap = [](const char* key, auto value) {
    std::ostringstream out;
    out << key << " = " << value;
    return out.str();
  };
  if (k >= limits_.max_steps) return cap("limits.max_steps", limits_.max_steps);
  if (limits_.max_seconds > 0.0 && k % 100 == 0 &&
      clock_.seconds() > limits_.max_seconds)
    return cap("limits.max_seconds", limits_.max_seconds);
  return {};
}

}  // namespace rampart::dem
