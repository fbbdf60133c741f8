#include "rampart/dem/wall_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "rampart/dem/deposition.hpp"
#include "wall_scene_internal.hpp"

namespace rampart::dem {
namespace {

using namespace wall_detail;

double mean_diameter(const packing::ParticleList& list) {
  double sum = 0.0;
  for (const auto& p : list) sum += 2.0 * bounding_radius(p.shape);
  return list.empty() ? 0.0 : sum / static_cast<double>(list.size());
}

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
  if (!in(w.travel, 0.0, 1.0) || w.travel == 0.0)
    return refuse(why, "wall.travel", w.travel, "must be in (0, 1]");
  if (!in(stop.window, 0.0, 1.0) || stop.window == 0.0)
    return refuse(why, "wall.settle_window", stop.window,
                  "must be in (0, 1] (d/H)");
  if (!in(stop.tolerance, 0.0, 1.0) || stop.tolerance == 0.0)
    return refuse(why, "wall.settle_tolerance", stop.tolerance,
                  "must be in (0, 1]");
  if (!validate_scene_groups(particles, packing, dem, ramp, seed, why))
    return false;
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

int wall_deposit_count(const WallSceneOptions& options, double d,
                       double mean_area) {
  const double H = options.wall.height_particles * d;
  const double W = options.wall.width_ratio * H;
  const double base =
      options.wall.condition == WallCondition::kB ? kWallBaseSizes * d : 0.0;
  const double fill = base + H + kTrimSizes * d;
  return static_cast<int>(
      std::ceil(kCountMargin * W * fill * kSolidFraction / mean_area));
}

packing::Rect wall_in_situ_domain(const WallSceneOptions& options, double d) {
  const double H = options.wall.height_particles * d;
  const double base =
      options.wall.condition == WallCondition::kB ? kWallBaseSizes * d : 0.0;
  return {0.0, 0.0, options.wall.width_ratio * H, base + H};
}

WallBackfill WallBackfill::deposited(packing::ParticleList particles) {
  WallBackfill b;
  b.particles = std::move(particles);
  return b;
}

WallBackfill WallBackfill::placed(const packing::Packing& packing) {
  WallBackfill b;
  b.particles = packing::particles_from_cells(packing);
  b.in_situ = true;
  b.domain = packing.domain;
  return b;
}

WallScene::WallScene(const WallSceneOptions& options,
                     std::optional<WallBackfill> backfill)
    : options_(options), backfill_(std::move(backfill)) {}

WallScene::~WallScene() = default;

const World& WallScene::world() const { return *world_; }

double WallScene::wall_face() const {
  return world_->position(wall_).x + wall_half_width_;
}

RunStatus WallScene::fail(Termination kind, std::string message) {
  result_.status = {kind, std::move(message),
                    world_ ? world_->step_count() : 0};
  return result_.status;
}

WallResult WallScene::run() {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
        .count();
  };
  RunStatus s = build();
  if (!s.failed()) s = deposit();
  if (!s.failed()) s = trim();
  if (!s.failed()) s = ramp_friction();
  if (!s.failed()) s = set_wall_friction();
  if (!s.failed()) s = move_wall();
  seconds_ = elapsed();
  result_.status = s;
  if (world_) result_.final_hash = world_->state_hash();
  summarise();
  return result_;
}

// --- build --------------------------------------------------------------
RunStatus WallScene::build() {
  Invalid why;
  if (!options_.validate(&why))
    return fail(Termination::kInvalidInput, why.message());
  WorldOptions wo;
  wo.dt = options_.dem.dt;
  wo.velocity_iterations = options_.dem.velocity_iterations;
  wo.position_iterations = options_.dem.position_iterations;
  wo.gravity = options_.dem.gravity;
  wo.skin = options_.packing.skin;
  if (!wo.validate(&why))
    return fail(Termination::kInvalidInput, why.message());
  world_ = std::make_unique<World>(wo);

  const bool condition_b = options_.wall.condition == WallCondition::kB;
  if (backfill_) {
    particles_ = backfill_->particles;
    if (particles_.empty())
      return fail(Termination::kInvalidInput, "backfill: no particles");
  } else {
    // A sample of the shapes gives d and the mean area for the count.
    const packing::ParticleList sample =
        packing::make_particles(200, options_.shape_options());
    d_ = mean_diameter(sample);
    H_target_ = options_.wall.height_particles * d_;
    W_ = options_.wall.width_ratio * H_target_;
    const int count =
        wall_deposit_count(options_, d_, packing::mean_particle_area(sample));
    particles_ = packing::make_particles(count, options_.shape_options());
  }
  d_ = backfill_ ? packing::mean_equivalent_diameter(particles_)
                 : mean_diameter(particles_);
  int max_id = -1;
  for (const auto& p : particles_) {
    if (p.id < 0)
      return fail(
          Termination::kInvalidInput,
          "backfill: particle id " + std::to_string(p.id) + " must be >= 0");
    max_id = std::max(max_id, p.id);
  }
  shape_index_.assign(static_cast<std::size_t>(max_id) + 1, -1);
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    int& slot = shape_index_[static_cast<std::size_t>(particles_[i].id)];
    if (slot >= 0)
      return fail(Termination::kInvalidInput,
                  "backfill: particle id " + std::to_string(particles_[i].id) +
                      " repeated");
    slot = static_cast<int>(i);
  }
  y_ref_ = condition_b ? kWallBaseSizes * d_ : 0.0;
  if (backfill_ && backfill_->in_situ) {
    const packing::Rect& dom = backfill_->domain;
    for (auto& p : particles_) p.position = p.position - Vec2{dom.x0, dom.y0};
    W_ = dom.width();
    H_target_ = dom.height() - y_ref_;
    if (!(H_target_ > 2.0 * d_))
      return fail(Termination::kInvalidInput,
                  "backfill: domain height must exceed the wall base + 2 d");
  } else if (backfill_) {
    H_target_ = options_.wall.height_particles * d_;
    W_ = options_.wall.width_ratio * H_target_;
  }
  if (!(W_ > (kZoneSizes + 2.0) * d_))
    return fail(Termination::kInvalidInput,
                "wall.width_ratio: the backfill width must exceed 6 particle "
                "sizes (the measuring zone is 4 wide)");
  return {};
}

// --- deposit ------------------------------------------------------------
RunStatus WallScene::deposit() {
  if (backfill_ && backfill_->in_situ) {
    // Container by hand: base and right wall; the particles where they are.
    double top = 0.0;
    for (const auto& p : particles_)
      top = std::max(top, p.position.y + bounding_radius(p.shape));
    top_ = top + 3.0 * d_;
    const double t = d_;
    BoxDef base;
    base.centre = {0.5 * W_, -0.5 * t};
    base.half_width = 0.5 * W_ + 2.0 * t;
    base.half_height = 0.5 * t;
    base.friction = options_.particles.friction;
    BoxDef right;
    right.half_width = 0.5 * t;
    right.half_height = 0.5 * (top_ + t);
    right.centre = {W_ + 0.5 * t, 0.5 * (top_ - t)};
    right.friction = options_.particles.friction;
    BodyResult b = world_->add_box(base);
    if (!b.ok()) return fail(Termination::kInvalidInput, b.error);
    base_ = b.id;
    b = world_->add_box(right);
    if (!b.ok()) return fail(Termination::kInvalidInput, b.error);
    right_ = b.id;
    for (const auto& p : particles_) {
      b = world_->add_particle(p, options_.particles.density,
                               options_.particles.friction);
      if (!b.ok()) return fail(Termination::kInvalidInput, b.error);
    }
    return {};
  }
  DepositionOptions o;
  o.container.width = W_;
  o.container.base_friction = options_.particles.friction;
  o.container.wall_friction = 0.0;  // the wall frictionless (Li 2020, ch. 7)
  o.density = options_.particles.density;
  o.friction = options_.dem.deposition_friction;
  o.seed = options_.seed;
  o.max_steps = options_.dem.deposition_max_steps;
  const DepositionSummary s = dem::deposit(particles_, o, world_.get());
  if (s.status.failed()) return fail(s.status.kind, s.status.message);
  base_ = s.base;
  right_ = s.right_wall;
  left_ = s.left_wall;
  top_ = s.drop_top + s.particle_size;  // the container walls' top
  return s.status;
}

// --- trim (and the retaining wall) -------------------------------------
RunStatus WallScene::trim() {
  if (!(backfill_ && backfill_->in_situ)) {
    const double height = highest_particle_top(*world_) - kTrimSizes * d_;
    dem::trim(world_.get(), height);
    world_->remove_body(left_);
    left_ = kNoBody;
    world_->set_friction(right_, options_.particles.friction);
  }
  if (world_->particle_bodies().empty())
    return fail(Termination::kInvalidInput, "trim: no particles left");
  return add_retaining_wall();
}

RunStatus WallScene::add_retaining_wall() {
  const bool condition_a = options_.wall.condition == WallCondition::kA;
  const double travel = options_.wall.travel * W_;
  if (condition_a) {
    double backfill_mass = 0.0;
    for (BodyId id : world_->particle_bodies())
      backfill_mass += world_->mass(id);
    const double t = d_;
    BoxDef wall;
    wall.kind = BodyKind::kDynamic;
    wall.half_width = 0.5 * t;
    wall.half_height = 0.5 * (top_ - kWallClearance);
    wall.centre = {-0.5 * t, kWallClearance + wall.half_height};
    wall.friction = 0.0;
    wall.density = kWallMassRatio * backfill_mass /
                   (4.0 * wall.half_width * wall.half_height);
    wall.fixed_rotation = true;
    wall.gravity_scale = 0.0;
    wall.allow_sleep = false;
    BoxDef pusher = wall;
    pusher.kind = BodyKind::kKinematic;
    pusher.centre.x = -t - 0.5 * t;
    BodyResult r = world_->add_box(wall);
    if (!r.ok()) return fail(Termination::kInvalidInput, "wall: " + r.error);
    wall_ = r.id;
    wall_half_width_ = wall.half_width;
    r = world_->add_box(pusher);
    if (!r.ok()) return fail(Termination::kInvalidInput, "pusher: " + r.error);
    pusher_ = r.id;
  } else {
    // Thick enough that, moved by the whole travel, its bottom still
    // covers the soil under it up to the static edge.
    const double t = std::max(d_, travel + 2.0 * d_);
    BoxDef wall;
    wall.kind = BodyKind::kKinematic;
    wall.half_width = 0.5 * t;
    wall.half_height = 0.5 * (top_ - y_ref_);
    wall.centre = {-0.5 * t, y_ref_ + wall.half_height};
    wall.friction = 0.0;
    wall.allow_sleep = false;
    BodyResult r = world_->add_box(wall);
    if (!r.ok()) return fail(Termination::kInvalidInput, "wall: " + r.error);
    wall_ = r.id;
    wall_half_width_ = wall.half_width;
    r = world_->add_static_edge({0.0, 0.0}, {0.0, y_ref_},
                                options_.particles.friction);
    if (!r.ok()) return fail(Termination::kInvalidInput, "edge: " + r.error);
    edge_ = r.id;
  }
  face0_ = wall_face();
  return {};
}

// --- ramp ---------------------------------------------------------------
RunStatus WallScene::ramp_friction() {
  RunStatus s;
  if (backfill_ && backfill_->in_situ) {
    s = world_->run(static_cast<long>(options_.ramp.changes) *
                    options_.ramp.steps_between);
  } else {
    s = dem::ramp_friction(world_.get(), options_.dem.deposition_friction,
                           options_.particles.friction, options_.ramp);
  }
  if (s.failed()) return fail(s.kind, s.message);
  return s;
}

RunStatus WallScene::set_wall_friction() {
  world_->set_friction(wall_, options_.wall.friction);
  setup_steps_ = world_->step_count();
  return {};
}

// --- move wall ----------------------------------------------------------
RunStatus WallScene::move_wall() {
  const double dir = options_.wall.mode == WallMode::kPassive ? 1.0 : -1.0;
  const double v = dir * options_.wall.velocity;
  const double travel = options_.wall.travel * W_;
  const double dt = world_->options().dt;
  // Start of motion: reference poses for the snapshots, H0 for d/H.
  start_position_.assign(particles_.size(), Vec2{});
  start_angle_.assign(particles_.size(), 0.0);
  for (BodyId id : world_->particle_bodies()) {
    const int i =
        shape_index_[static_cast<std::size_t>(world_->particle_id(id))];
    start_position_[i] = world_->position(id);
    start_angle_[i] = world_->angle(id);
  }
  H0_ = 1.0;  // placeholder so measure() runs; replaced by the measured H
  H0_ = measure().H;
  if (!(H0_ > 0.0))
    return fail(Termination::kInvalidInput,
                "move wall: no backfill next to the wall (H = 0)");
  std::vector<double> snaps = options_.output.snapshots;
  std::sort(snaps.begin(), snaps.end());
  std::size_t next_snap = 0;
  Vec2 force_sum;
  long force_steps = 0;
  auto record = [&](long step) {
    WallRow row = measure();
    if (force_steps > 0) {
      row.P_mean = force_sum.x / force_steps;
      row.T_mean = force_sum.y / force_steps;
      row.K_mean = earth_pressure_coefficient(row.P_mean, row.e,
                                              options_.particles.density,
                                              world_->gravity(), row.H);
    }
    force_sum = {};
    force_steps = 0;
    row.step = step;
    row.time = step * dt;
    result_.rows.push_back(row);
    if (progress_) progress_(row, row.d / (options_.wall.travel * W_));
    while (next_snap < snaps.size() &&
           row.d_over_h >= snaps[next_snap] - 1e-12) {
      WallSnapshot s = snapshot(snaps[next_snap]);
      s.row = row;
      result_.snapshots.push_back(std::move(s));
      ++next_snap;
    }
  };
  record(0);
  const double interval = options_.output.interval;
  long next_k = 1;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 1;; ++k) {
    // Re-imposed every step: keeps the wall (and its island) awake, and in
    // condition A keeps the heavy wall in pure horizontal translation with
    // its pusher (the soil's force alone would barely move it).
    world_->set_velocity(wall_, {v, 0.0});
    if (pusher_ != kNoBody) world_->set_velocity(pusher_, {v, 0.0});
    RunStatus s = world_->step();
    motion_steps_ = k;
    force_sum = force_sum + wall_force(nullptr);
    ++force_steps;
    if (s.failed()) {
      record(k);
      return fail(s.kind, s.message);
    }
    const double d = dir * (wall_face() - face0_);
    const bool done = d >= travel - 1e-9;
    if (d / H0_ >= next_k * interval - 1e-12 || done) {
      record(k);
      next_k = static_cast<long>(std::floor(d / H0_ / interval + 1e-9)) + 1;
      if (options_.stop.when_settled &&
          k_settled(result_.rows, options_.stop.window, options_.stop.tolerance,
                    dir < 0.0)) {
        settled_at_ = result_.rows.back().d_over_h;
        return {Termination::kCompleted, "", k};
      }
    }
    if (done) return {Termination::kCompleted, "", k};
    if (k >= options_.limits.max_steps) {
      std::ostringstream out;
      out << "move wall: limits.max_steps = " << options_.limits.max_steps
          << " reached at d = " << d << " m of " << travel << " m";
      record(k);
      return fail(Termination::kStepLimit, out.str());
    }
    if (options_.limits.max_seconds > 0.0 && k % 100 == 0) {
      const double sec =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
              .count();
      if (sec > options_.limits.max_seconds) {
        std::ostringstream out;
        out << "move wall: limits.max_seconds = " << options_.limits.max_seconds
            << " reached at d = " << d << " m of " << travel << " m";
        record(k);
        return fail(Termination::kStepLimit, out.str());
      }
    }
  }
}

// --- summarise ----------------------------------------------------------
void WallScene::summarise() {
  WallSummary& s = result_.summary;
  // A settled run's critical state is the mean over the three windows the
  // rule found settled; otherwise the last 20 % of the travel.
  const double window =
      settled_at_ > 0.0
          ? std::min(1.0, 3.0 * options_.stop.window / settled_at_)
          : 0.2;
  summarise_rows(result_.rows, &s, window,
                 options_.wall.mode == WallMode::kActive);
  s.H0 = H0_;
  s.W = W_;
  s.particles = world_ ? static_cast<int>(world_->particle_bodies().size()) : 0;
  s.steps = world_ ? world_->step_count() : 0;
  s.motion_steps = motion_steps_;
  s.seconds = seconds_;
  s.ms_per_step = s.steps > 0 ? 1000.0 * seconds_ / s.steps : 0.0;
  s.inertial_number =
      result_.rows.empty() ? 0.0 : result_.rows.front().inertial_number;
  s.quasi_static = s.inertial_number < 1e-3;
  s.settled = settled_at_ > 0.0;
  s.settled_at_d_over_h = settled_at_;
}

WallResult run_wall_scene(const WallSceneOptions& options,
                          std::optional<WallBackfill> backfill) {
  WallScene scene(options, std::move(backfill));
  return scene.run();
}

}  // namespace rampart::dem
