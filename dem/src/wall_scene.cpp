// The wall scene's options (names, checks, the particle count and the
// in-situ domain they imply) and the scene's plumbing. Its stages are in
// wall_scene_stages.cpp, its measurements in wall_measurements.cpp.
#include "rampart/dem/wall_scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scene_skeleton.hpp"
#include "wall_constants.hpp"

namespace rampart::dem {
namespace {

using namespace wall_detail;

}  // namespace

const char* wall_mode_name(WallMode mode) {
  return mode == WallMode::kPassive ? "passive" : "active";
}
const char* wall_condition_name(WallCondition c) {
  return c == WallCondition::kA ? "A" : "B";
}
bool parse_wall_mode(const std::string& name, WallMode* mode) {
  if (name == "passive") {
    *mode = WallMode::kPassive;
  } else if (name == "active") {
    *mode = WallMode::kActive;
  } else {
    return false;
  }
  return true;
}
bool parse_wall_condition(const std::string& name, WallCondition* c) {
  if (name == "A") {
    *c = WallCondition::kA;
  } else if (name == "B") {
    *c = WallCondition::kB;
  } else {
    return false;
  }
  return true;
}

packing::ShapeOptions WallSceneOptions::shape_options() const {
  return scene_shape_options(particles, seed);
}

bool WallSceneOptions::validate(Invalid* why) const {
  auto in = [](double v, double lo, double hi) {
    return std::isfinite(v) && v >= lo && v <= hi;
  };
  const Wall& w = wall;
  if (!in(w.height_particles, 2.0, 1000.0))
    return refuse(why, "wall.height_particles", w.height_particles,
                  "must be in [2, 1000]");
  if (!in(w.width_ratio, 0.5, 100.0))
    return refuse(why, "wall.width_ratio", w.width_ratio,
                  "must be in [0.5, 100]");
  if (!in(w.friction, 0.0, 1.0))
    return refuse(why, "wall.friction", w.friction, "must be in [0, 1]");
  if (!in(w.velocity, 0.0, 0.1) || w.velocity == 0.0)
    return refuse(why, "wall.velocity", w.velocity, "must be in (0, 0.1] m/s");
  if (!in(w.inertial_number, 0.0, 0.1))
    return refuse(why, "wall.inertial_number", w.inertial_number,
                  "must be in [0, 0.1] (0: wall.velocity)");
  // A travel below 1e-5 H is no test (on a 20 m wall it is 0.2 mm, under
  // Box2D's 0.005 m linear slop); past 2 H the wall has left the backfill
  // it retains.
  if (!in(w.travel_dH, 1e-5, 2.0))
    return refuse(why, "wall.travel_dH", w.travel_dH,
                  "must be in [1e-5, 2] (d/H)");
  if (!in(stop.window, 0.0, 1.0) || stop.window == 0.0)
    return refuse(why, "wall.settle_window", stop.window,
                  "must be in (0, 1] (d/H)");
  if (!in(stop.tolerance, 0.0, 1.0) || stop.tolerance == 0.0)
    return refuse(why, "wall.settle_tolerance", stop.tolerance,
                  "must be in (0, 1]");
  if (!validate_scene_groups(particles, packing, dem, ramp, seed, why))
    return false;
  // The wall must cover its travel within the step cap: a speed (or step)
  // so small that it cannot is refused here rather than found hours later
  // as kStepLimit.
  if (!wall_travel_fits(*this))
    return refuse(
        why, "wall.velocity", w.velocity,
        "the travel (wall.travel_dH x H = " +
            invalid_value_text(wall_travel_steps(*this) * w.velocity * dem.dt) +
            " m) needs " + invalid_value_text(wall_travel_steps(*this)) +
            " steps of dem.dt at this speed, more than the cap "
            "limits.max_steps = " +
            std::to_string(limits.max_steps));
  if (output.snapshots.size() > kMaxSnapshots)
    return refuse(why, "output.snapshots",
                  static_cast<double>(output.snapshots.size()),
                  "at most " + std::to_string(kMaxSnapshots) +
                      " entries (each is a copy of the assembly)");
  if (!in(output.interval, 0.0, 1.0) || output.interval == 0.0)
    return refuse(why, "output.interval", output.interval, "must be in (0, 1]");
  // A snapshot past the run's reach (travel x width / H) is never taken, so
  // only the sign and finiteness bound it.
  for (double s : output.snapshots)
    if (!(std::isfinite(s) && s >= 0.0))
      return refuse(why, "output.snapshots", s, "every entry must be >= 0");
  if (!in(output.void_ratio_cell, 0.25, 100.0))
    return refuse(why, "output.void_ratio_cell", output.void_ratio_cell,
                  "must be in [0.25, 100] particle sizes");
  if (limits.max_steps < 1)
    return refuse(why, "limits.max_steps", limits.max_steps, "must be >= 1");
  if (!in(limits.max_seconds, 0.0, 1e9))
    return refuse(why, "limits.max_seconds", limits.max_seconds,
                  "must be >= 0 (0 = no limit)");
  return true;
}

double wall_travel_steps(const WallSceneOptions& o) {
  const double H0 =
      (o.wall.height_particles + kMeasuredHeightExcessSizes) * o.particles.size;
  return o.wall.travel_dH * H0 / (o.wall.velocity * o.dem.dt);
}

bool wall_travel_fits(const WallSceneOptions& o) {
  return wall_travel_steps(o) <= static_cast<double>(o.limits.max_steps);
}

int wall_deposit_count(const WallSceneOptions& options, double d,
                       double mean_area) {
  const double H = options.wall.height_particles * d;
  const double W = options.wall.width_ratio * H;
  const double base =
      options.wall.condition == WallCondition::kB ? kWallBaseSizes * d : 0.0;
  const double fill = base + H + kTrimSizes * d;
  return deposit_count(W, fill, mean_area);
}

int wall_generated_particles(const WallSceneOptions& options) {
  return generated_count(options.shape_options(),
                         [&options](double d, double mean_area) {
                           return wall_deposit_count(options, d, mean_area);
                         });
}

packing::Rect wall_in_situ_domain(const WallSceneOptions& options, double d) {
  const double H = options.wall.height_particles * d;
  const double base =
      options.wall.condition == WallCondition::kB ? kWallBaseSizes * d : 0.0;
  return {0.0, 0.0, options.wall.width_ratio * H, base + H};
}

WallScene::WallScene(const WallSceneOptions& options,
                     std::optional<WallBackfill> backfill)
    : options_(options), backfill_(std::move(backfill)) {}

WallScene::~WallScene() = default;

const World& WallScene::world() const { return *world_; }

void WallScene::set_frames(std::vector<double> targets,
                           FrameObserver observer) {
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  frame_targets_ = observer ? std::move(targets) : std::vector<double>{};
  frame_observer_ = std::move(observer);
}

double WallScene::wall_face() const {
  return world_->position(wall_).x + wall_half_width_;
}

RunStatus WallScene::fail(Termination kind, std::string message) {
  result_.status = {kind, std::move(message),
                    world_ ? world_->step_count() : 0};
  return result_.status;
}

}  // namespace rampart::dem
