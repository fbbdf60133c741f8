// The wall scene's stages, run in turn by WallScene::run (each also
// callable on its own, in order):
//   build         -> the World; particle shapes (or the given backfill),
//                    d, W and the retained height aimed for
//   deposit       -> container (base, frictionless side walls) and the
//                    particles falling at the deposition friction; in-situ
//                    packings are placed where they are instead
//   trim          -> particles above (highest top - 1.5 d) removed
//                    (deposited fills only); then the left container wall
//                    is replaced by the retaining wall (condition A: heavy
//                    dynamic wall + kinematic pusher; B: kinematic wall
//                    above a static edge), the right wall gets the
//                    particle friction
//   ramp friction -> particle friction from the deposition value to the
//                    testing value in `ramp.changes` changes,
//                    `ramp.steps_between` steps apart (in situ: the same
//                    number of steps at the testing friction, to settle
//                    under gravity)
//   move wall     -> the wall's own friction tan delta_w, then the wall
//                    at +-wall.velocity until it has travelled
//                    wall.travel_dH x H (or K has settled); a row every
//                    output.interval of d/H, snapshots at
//                    output.snapshots, frames at the targets set_frames
//                    gave
//   summarise     -> K_peak, K_critical, delta, counts and timing
//                    (wall_measurements.hpp)
// The run stops at the first stage that fails and is summarised whatever
// it measured.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "rampart/dem/inertial_number.hpp"
#include "rampart/dem/wall_scene.hpp"
#include "ramps.hpp"
#include "scene_skeleton.hpp"
#include "wall_constants.hpp"

namespace rampart::dem {

using namespace wall_detail;

WallResult WallScene::run() {
  const Stopwatch clock;
  const RunStatus s =
      run_stages<WallScene>(this,
                            {{"build", &WallScene::build},
                             {"deposit", &WallScene::deposit},
                             {"trim", &WallScene::trim},
                             {"ramp", &WallScene::ramp_friction},
                             {"motion", &WallScene::move_wall}},
                            world_, &result_.stages);
  seconds_ = clock.seconds();
  result_.status = s;
  if (world_) result_.final_hash = world_->state_hash();
  summarise();
  return result_;
}

bool WallScene::in_situ() const { return backfill_ && backfill_->in_situ; }

// --- build ------------------------------------------------------------------
RunStatus WallScene::build() {
  Invalid why;
  if (!options_.validate(&why))
    return fail(Termination::kInvalidInput, why.message());
  world_ = make_scene_world(options_.dem, options_.packing, &why);
  if (!world_) return fail(Termination::kInvalidInput, why.message());

  SceneShapes shapes;
  const RunStatus s = scene_shapes(
      backfill_, options_.shape_options(),
      [this](double d, double mean_area) {
        return wall_deposit_count(options_, d, mean_area);
      },
      &shapes);
  if (s.failed()) return fail(s.kind, s.message);
  particles_ = std::move(shapes.particles);
  d_ = shapes.d;
  // Snapshots and void ratios find a body's shape by its packing id.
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

  y_ref_ =
      options_.wall.condition == WallCondition::kB ? kWallBaseSizes * d_ : 0.0;
  // The retained height aimed for, and W from it; an in-situ packing's
  // domain gives both.
  double H = options_.wall.height_particles * shapes.sizing_d;
  W_ = options_.wall.width_ratio * H;
  if (in_situ()) {
    W_ = backfill_->domain.width();
    H = backfill_->domain.height() - y_ref_;
    if (!(H > 2.0 * d_))
      return fail(Termination::kInvalidInput,
                  "backfill: domain height must exceed the wall base + 2 d");
  }
  H_nominal_ = H;
  if (!(W_ > (kZoneSizes + 2.0) * d_))
    return fail(Termination::kInvalidInput,
                "wall.width_ratio: the backfill width must exceed 6 particle "
                "sizes (the measuring zone is 4 wide)");
  return {};
}

// --- deposit ----------------------------------------------------------------
RunStatus WallScene::deposit() {
  if (in_situ()) {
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
    const RunStatus s =
        place_particles(world_.get(), particles_, options_.particles.density,
                        options_.particles.friction);
    if (s.failed()) return fail(s.kind, s.message);
    return {};
  }
  Container container;
  container.width = W_;
  container.base_friction = options_.particles.friction;
  const DepositionSummary s =
      dem::deposit(particles_,
                   scene_deposition(options_.particles, options_.dem,
                                    options_.seed, container),
                   world_.get());
  if (s.status.failed()) return fail(s.status.kind, s.status.message);
  base_ = s.base;
  right_ = s.right_wall;
  left_ = s.left_wall;
  top_ = s.drop_top + s.particle_size;  // the container walls' top
  return s.status;
}

// --- trim (and the retaining wall) ------------------------------------------
RunStatus WallScene::trim() {
  if (!in_situ()) {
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
  // The travel the wall's thickness must cover, on the nominal retained
  // height and so never short (the H0 measured at the start of the motion
  // is about 1 d more; the thickness has 2 d to spare).
  const double travel = options_.wall.travel_dH * H_nominal_;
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

// --- ramp friction ----------------------------------------------------------
RunStatus WallScene::ramp_friction() {
  // The trimmed backfill made again in spatial order (World::compact): the
  // fall left Box2D's contacts scattered in memory; the ramp that follows
  // lets the assembly rebuild its contact impulses.
  if (options_.dem.compact) world_->compact(kCompactStripSizes * d_);
  RunStatus s;
  if (in_situ()) {
    s = world_->run(static_cast<long>(options_.ramp.changes) *
                    options_.ramp.steps_between);
  } else {
    s = dem::ramp_friction(world_.get(), options_.dem.deposition_friction,
                           options_.particles.friction, options_.ramp);
  }
  if (s.failed()) return fail(s.kind, s.message);
  return s;
}

// --- move wall --------------------------------------------------------------
RunStatus WallScene::move_wall() {
  // The wall was frictionless through the settling and the ramp; the
  // test's wall friction applies from the motion on.
  world_->set_friction(wall_, options_.wall.friction);
  const double dir = options_.wall.mode == WallMode::kPassive ? 1.0 : -1.0;
  use_test_stepping(world_.get(), options_.dem);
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
  const double travel = options_.wall.travel_dH * H0_;
  speed_ = options_.wall.inertial_number > 0
               ? wall_speed_for_inertial_number(options_.wall.inertial_number,
                                                H0_, d_, world_->gravity())
               : options_.wall.velocity;
  if (!(speed_ > 0.0 && speed_ <= 0.1))
    return fail(Termination::kInvalidInput,
                "wall.inertial_number: gives a wall speed of " +
                    std::to_string(speed_) +
                    " m/s on the deposited backfill, outside (0, 0.1] m/s");
  const double v = dir * speed_;
  std::vector<double> snaps = options_.output.snapshots;
  std::sort(snaps.begin(), snaps.end());
  std::size_t next_snap = 0;
  std::size_t next_frame = 0;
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
    if (progress_) progress_(row, row.d / travel);
    while (next_snap < snaps.size() &&
           row.d_over_h >= snaps[next_snap] - 1e-12) {
      WallSnapshot s = snapshot(snaps[next_snap]);
      s.row = row;
      result_.snapshots.push_back(std::move(s));
      ++next_snap;
    }
    while (next_frame < frame_targets_.size() &&
           row.d_over_h >= frame_targets_[next_frame] - 1e-12) {
      AssemblyFrame f = frame();
      f.step = row.step;
      f.time = row.time;
      f.target = frame_targets_[next_frame];
      f.reached = row.d_over_h;
      frame_observer_(f);
      ++next_frame;
    }
  };
  record(0);
  RowCadence rows(options_.output.interval);
  const MotionLimits limits(options_.limits);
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
    if (rows.due(d / H0_) || done) {
      record(k);
      rows.recorded(d / H0_);
      if (options_.stop.when_settled &&
          k_settled(result_.rows, options_.stop.window, options_.stop.tolerance,
                    dir < 0.0)) {
        settled_at_ = result_.rows.back().d_over_h;
        return {Termination::kCompleted, "", k};
      }
    }
    if (done) return {Termination::kCompleted, "", k};
    if (const std::string cap = limits.reached(k); !cap.empty()) {
      record(k);
      std::ostringstream out;
      out << "move wall: " << cap << " reached at d = " << d << " m of "
          << travel << " m";
      return fail(Termination::kStepLimit, out.str());
    }
  }
}

// --- summarise --------------------------------------------------------------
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
  summarise_run(world_.get(), seconds_, d_, &s);
  s.H0 = H0_;
  s.W = W_;
  s.motion_steps = motion_steps_;
  s.wall_speed = speed_;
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
