#include "rampart/dem/biaxial_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "rampart/dem/deposition.hpp"
#include "rampart/dem/ramps.hpp"
#include "wall_scene_internal.hpp"

namespace rampart::dem {
namespace {

using wall_detail::bounding_radius;

constexpr double kSolidFraction = 0.8;  // assumed for the particle count
constexpr double kCountMargin = 1.05;
constexpr double kTrimSizes = 1.5;
constexpr double kStrengthVelocity = 0.005;      // m/s (Li 2020, ch. 5)
constexpr double kSmallStrainVelocity = 0.0005;  // m/s
// The rays span this many container widths either side of the sample, so
// a bulging sample stays inside them.
constexpr double kRaySpan = 1.5;

double mean_diameter(const packing::ParticleList& list) {
  double sum = 0.0;
  for (const auto& p : list) sum += 2.0 * bounding_radius(p.shape);
  return list.empty() ? 0.0 : sum / static_cast<double>(list.size());
}

bool in(double v, double lo, double hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}

}  // namespace

const char* biaxial_protocol_name(BiaxialProtocol p) {
  return p == BiaxialProtocol::kStrength ? "strength" : "small-strain";
}

bool parse_biaxial_protocol(const std::string& name, BiaxialProtocol* p) {
  if (name == "strength") {
    *p = BiaxialProtocol::kStrength;
  } else if (name == "small-strain") {
    *p = BiaxialProtocol::kSmallStrain;
  } else {
    return false;
  }
  return true;
}

packing::ShapeOptions BiaxialSceneOptions::shape_options() const {
  return scene_shape_options(particles, seed);
}

double BiaxialSceneOptions::shear_velocity() const {
  if (biaxial.platen_velocity > 0) return biaxial.platen_velocity;
  return biaxial.protocol == BiaxialProtocol::kStrength ? kStrengthVelocity
                                                        : kSmallStrainVelocity;
}

bool BiaxialSceneOptions::validate(Invalid* why) const {
  const Biaxial& b = biaxial;
  if (!in(b.width_particles, 4.0, 1000.0))
    return refuse(why, "biaxial.width_particles", b.width_particles,
                  "must be in [4, 1000]");
  if (!in(b.confining_pressure, 0.0, 1e9) || b.confining_pressure == 0.0)
    return refuse(why, "biaxial.confining_pressure", b.confining_pressure,
                  "must be in (0, 1e9] Pa");
  if (!in(b.platen_velocity, 0.0, 0.1))
    return refuse(why, "biaxial.platen_velocity", b.platen_velocity,
                  "must be in [0, 0.1] m/s (0: the protocol's)");
  if (!in(b.axial_strain_limit, 0.0, 0.5) || b.axial_strain_limit == 0.0)
    return refuse(why, "biaxial.axial_strain_limit", b.axial_strain_limit,
                  "must be in (0, 0.5]");
  if (!in(b.deviatoric_strain_limit, 0.0, 0.1) ||
      b.deviatoric_strain_limit == 0.0)
    return refuse(why, "biaxial.deviatoric_strain_limit",
                  b.deviatoric_strain_limit, "must be in (0, 0.1]");
  if (!in(b.platen_friction, 0.0, 2.0))
    return refuse(why, "biaxial.platen_friction", b.platen_friction,
                  "must be in [0, 2]");
  if (!in(b.rays_per_particle, 0.5, 20.0))
    return refuse(why, "biaxial.rays_per_particle", b.rays_per_particle,
                  "must be in [0.5, 20]");
  if (!in(b.servo_velocity, 0.0, 0.1) || b.servo_velocity == 0.0)
    return refuse(why, "biaxial.servo_velocity", b.servo_velocity,
                  "must be in (0, 0.1] m/s");
  if (!in(b.servo_gain, 0.0, 100.0) || b.servo_gain == 0.0)
    return refuse(why, "biaxial.servo_gain", b.servo_gain,
                  "must be in (0, 100]");
  if (!in(b.confinement_tolerance, 0.0, 0.5) || b.confinement_tolerance == 0.0)
    return refuse(why, "biaxial.confinement_tolerance", b.confinement_tolerance,
                  "must be in (0, 0.5]");
  if (b.servo_window < 1 || b.servo_window > 100000)
    return refuse(why, "biaxial.servo_window", b.servo_window,
                  "must be in [1, 100000] steps");
  if (b.confinement_hold < 1)
    return refuse(why, "biaxial.confinement_hold", b.confinement_hold,
                  "must be >= 1");
  if (b.confinement_max_steps < 1)
    return refuse(why, "biaxial.confinement_max_steps", b.confinement_max_steps,
                  "must be >= 1");
  if (!validate_scene_groups(particles, packing, dem, ramp, seed, why))
    return false;
  if (!in(output.interval, 0.0, 1.0))
    return refuse(why, "output.interval", output.interval,
                  "must be in [0, 1] (0: automatic)");
  if (limits.max_steps < 1)
    return refuse(why, "limits.max_steps", limits.max_steps, "must be >= 1");
  if (!in(limits.max_seconds, 0.0, 1e9))
    return refuse(why, "limits.max_seconds", limits.max_seconds,
                  "must be >= 0 (0 = no limit)");
  return true;
}

int biaxial_deposit_count(const BiaxialSceneOptions& o, double d,
                          double mean_area) {
  const double W = o.biaxial.width_particles * d;
  const double fill = 2.0 * W + kTrimSizes * d;
  return static_cast<int>(
      std::ceil(kCountMargin * W * fill * kSolidFraction / mean_area));
}

packing::Rect biaxial_in_situ_domain(const BiaxialSceneOptions& o, double d) {
  const double W = o.biaxial.width_particles * d;
  return {0.0, 0.0, W, 2.0 * W};
}

BiaxialScene::BiaxialScene(const BiaxialSceneOptions& options,
                           std::optional<BiaxialBackfill> backfill)
    : options_(options), backfill_(std::move(backfill)) {}

BiaxialScene::~BiaxialScene() = default;

RunStatus BiaxialScene::fail(Termination kind, std::string message) {
  result_.status = {kind, std::move(message),
                    world_ ? world_->step_count() : 0};
  return result_.status;
}

double BiaxialScene::height() const {
  return world_->position(platen_).y - platen_half_height_;
}

BiaxialResult BiaxialScene::run() {
  const auto t0 = std::chrono::steady_clock::now();
  RunStatus s = build();
  if (!s.failed()) s = deposit();
  if (!s.failed()) s = trim();
  if (!s.failed()) s = ramp();
  if (!s.failed()) s = confine();
  // A sample that never reached its confining stress is not sheared.
  if (!s.failed() && s.kind != Termination::kStepLimit) s = shear();
  seconds_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  result_.status = s;
  if (world_) result_.final_hash = world_->state_hash();
  summarise();
  return result_;
}

// --- build ----------------------------------------------------------------
RunStatus BiaxialScene::build() {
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
  if (backfill_) {
    particles_ = backfill_->particles;
    if (particles_.empty())
      return fail(Termination::kInvalidInput, "backfill: no particles");
    d_ = packing::mean_equivalent_diameter(particles_);
    if (backfill_->in_situ) {
      Wc_ = backfill_->domain.width();
      const Vec2 corner{backfill_->domain.x0, backfill_->domain.y0};
      for (auto& p : particles_) p.position = p.position - corner;
    } else {
      Wc_ = options_.biaxial.width_particles * d_;
    }
  } else {
    const packing::ParticleList sample =
        packing::make_particles(200, options_.shape_options());
    d_ = mean_diameter(sample);
    Wc_ = options_.biaxial.width_particles * d_;
    particles_ = packing::make_particles(
        biaxial_deposit_count(options_, d_,
                              packing::mean_particle_area(sample)),
        options_.shape_options());
    d_ = mean_diameter(particles_);
  }
  if (!(Wc_ > 4.0 * d_))
    return fail(Termination::kInvalidInput,
                "biaxial.width_particles: the sample must be wider than 4 "
                "particle sizes");
  return {};
}

// --- deposit ----------------------------------------------------------------
RunStatus BiaxialScene::deposit() {
  const double friction_now = backfill_ && backfill_->in_situ
                                  ? options_.particles.friction
                                  : options_.dem.deposition_friction;
  if (backfill_ && backfill_->in_situ) {
    BoxDef base;
    base.half_width = (0.5 + kRaySpan) * Wc_;
    base.half_height = 0.5 * d_;
    base.centre = {0.5 * Wc_, -0.5 * d_};
    base.friction = options_.biaxial.platen_friction;
    BodyResult b = world_->add_box(base);
    if (!b.ok()) return fail(Termination::kInvalidInput, b.error);
    base_ = b.id;
    for (const auto& p : particles_) {
      b = world_->add_particle(p, options_.particles.density, friction_now);
      if (!b.ok()) return fail(Termination::kInvalidInput, b.error);
    }
    return {};
  }
  DepositionOptions o;
  o.container.width = Wc_;
  o.container.base_friction = options_.biaxial.platen_friction;
  o.container.wall_friction = 0.0;
  // Thick side walls make the base (W + 2 x thickness wide) reach past
  // the sample as it bulges.
  o.container.wall_thickness = std::max(d_, kRaySpan * Wc_);
  o.density = options_.particles.density;
  o.friction = friction_now;
  o.seed = options_.seed;
  o.max_steps = options_.dem.deposition_max_steps;
  const DepositionSummary s = dem::deposit(particles_, o, world_.get());
  if (s.status.failed()) return fail(s.status.kind, s.status.message);
  base_ = s.base;
  left_ = s.left_wall;
  right_ = s.right_wall;
  return s.status;
}

// --- trim -------------------------------------------------------------------
RunStatus BiaxialScene::trim() {
  if (!(backfill_ && backfill_->in_situ)) dem::trim(world_.get(), 2.0 * Wc_);
  if (world_->particle_bodies().size() < 4)
    return fail(Termination::kInvalidInput,
                "trim: fewer than 4 particles left");
  solid_area_ = 0.0;
  for (BodyId id : world_->particle_bodies()) {
    const int pid = world_->particle_id(id);
    for (const auto& p : particles_)
      if (p.id == pid) {
        solid_area_ += p.shape.area();
        break;
      }
  }
  return {};
}

// --- ramp -------------------------------------------------------------------
RunStatus BiaxialScene::ramp() {
  RunStatus s;
  if (!(backfill_ && backfill_->in_situ)) {
    s = ramp_friction(world_.get(), options_.dem.deposition_friction,
                      options_.particles.friction, options_.ramp);
    if (s.failed()) return fail(s.kind, s.message);
  }
  s = ramp_gravity(world_.get(), 0.0, options_.ramp);
  if (s.failed()) return fail(s.kind, s.message);
  return s;
}

// --- membranes and servo
// ------------------------------------------------------
BiaxialScene::Membrane BiaxialScene::apply_membrane() {
  Membrane m;
  m.rays = rays_;
  const double H = height();
  const double force = options_.biaxial.confining_pressure * H / rays_;
  const double x_lo = -kRaySpan * Wc_, x_hi = (1.0 + kRaySpan) * Wc_;
  double width_sum = 0.0;
  int widths = 0;
  for (int k = 0; k < rays_; ++k) {
    const double y = (k + 0.5) / rays_ * H;
    const auto left =
        world_->ray_cast({x_lo, y}, {x_hi, y}, RayTarget::kParticlesOnly);
    const auto right =
        world_->ray_cast({x_hi, y}, {x_lo, y}, RayTarget::kParticlesOnly);
    if (left) {
      world_->apply_force(left->body, {force, 0.0},
                          world_->centre_of_mass(left->body));
      m.force_left += force;
      ++m.hits_left;
    }
    if (right) {
      world_->apply_force(right->body, {-force, 0.0},
                          world_->centre_of_mass(right->body));
      m.force_right += force;
      ++m.hits_right;
    }
    if (left && right) {
      width_sum += right->point.x - left->point.x;
      ++widths;
    }
  }
  m.width = widths > 0 ? width_sum / widths : 0.0;
  return m;
}

double BiaxialScene::vertical_stress(double width) const {
  if (!(width > 0)) return 0.0;
  return world_->contact_force(platen_).y / width;
}

double BiaxialScene::bottom_stress(double width) const {
  if (!(width > 0)) return 0.0;
  return -world_->contact_force(base_).y / width;
}

RunStatus BiaxialScene::membrane_step(double platen_speed_down) {
  world_->set_velocity(platen_, {0.0, -platen_speed_down});
  last_membrane_ = apply_membrane();
  const RunStatus s = world_->step();
  if (s.failed()) return fail(s.kind, s.message);
  return s;
}

// The stress under a platen on rigid Box2D particles jumps from step to
// step (the solver's impulses, not an elastic response), so the servo acts
// on its mean over the last servo_window steps.
RunStatus BiaxialScene::servo_step() {
  const auto& b = options_.biaxial;
  const double target = b.confining_pressure;
  const double error = (target - servo_stress()) / target;
  const double speed =
      b.servo_velocity * std::clamp(b.servo_gain * error, -1.0, 1.0);
  const RunStatus s = membrane_step(speed);
  if (s.failed()) return s;
  const double now = vertical_stress(last_membrane_.width);
  double& slot =
      recent_[static_cast<std::size_t>(recent_count_) % recent_.size()];
  recent_sum_ += now - slot;
  slot = now;
  ++recent_count_;
  return s;
}

double BiaxialScene::servo_stress() const {
  const long n =
      std::min<long>(recent_count_, static_cast<long>(recent_.size()));
  return n > 0 ? recent_sum_ / static_cast<double>(n) : 0.0;
}

// --- confine
// ------------------------------------------------------------------
RunStatus BiaxialScene::confine() {
  if (left_ != kNoBody) world_->remove_body(left_);
  if (right_ != kNoBody) world_->remove_body(right_);
  left_ = right_ = kNoBody;
  const double top = highest_particle_top(*world_);
  BoxDef platen;
  platen.kind = BodyKind::kKinematic;
  platen.half_width = (0.5 + kRaySpan) * Wc_;
  platen.half_height = 0.5 * d_;
  // Clear of the particles' skins: the servo brings it down.
  platen.centre = {0.5 * Wc_, top + 2.0 * options_.packing.skin + 0.01 * d_ +
                                  platen.half_height};
  platen.friction = options_.biaxial.platen_friction;
  platen.allow_sleep = false;
  const BodyResult r = world_->add_box(platen);
  if (!r.ok()) return fail(Termination::kInvalidInput, "platen: " + r.error);
  platen_ = r.id;
  platen_half_height_ = platen.half_height;
  world_->wake_all();
  rays_ = std::max(4, static_cast<int>(std::lround(
                          options_.biaxial.rays_per_particle * height() / d_)));

  recent_.assign(static_cast<std::size_t>(options_.biaxial.servo_window), 0.0);
  recent_sum_ = 0.0;
  recent_count_ = 0;
  const double target = options_.biaxial.confining_pressure;
  const auto& b = options_.biaxial;
  long within = 0;
  double worst = 0.0;
  for (long k = 1; k <= b.confinement_max_steps; ++k) {
    const RunStatus s = servo_step();
    ++confinement_steps_;
    if (s.failed()) return s;
    const double after = std::abs(servo_stress() / target - 1.0);
    if (recent_count_ >= b.servo_window && after <= b.confinement_tolerance) {
      worst = within == 0 ? after : std::max(worst, after);
      if (++within >= b.confinement_hold) {
        confinement_error_ = worst;
        sigma1_window_ = servo_stress();
        return {};
      }
    } else {
      within = 0;
    }
  }
  std::ostringstream out;
  out << "confine: biaxial.confinement_max_steps = " << b.confinement_max_steps
      << " reached with the vertical stress at "
      << vertical_stress(last_membrane_.width) << " Pa of " << target << " Pa";
  return fail(Termination::kStepLimit, out.str());
}

// --- measure
// ------------------------------------------------------------------
BiaxialRow BiaxialScene::measure() const {
  const World& w = *world_;
  BiaxialRow row;
  row.height = height();
  row.width = last_membrane_.width;
  row.strain =
      biaxial_strains(H0_ > 0 ? H0_ : row.height, W0_ > 0 ? W0_ : row.width,
                      row.height, row.width);
  row.sigma1 = vertical_stress(row.width);
  row.sigma1_bottom = bottom_stress(row.width);
  row.sigma3 =
      row.height > 0
          ? 0.5 * (last_membrane_.force_left + last_membrane_.force_right) /
                row.height
          : 0.0;
  row.sigma3_target = options_.biaxial.confining_pressure;
  complete_stress_measures(&row);
  row.void_ratio =
      solid_area_ > 0 ? row.height * row.width / solid_area_ - 1.0 : 0.0;
  row.membrane_hits =
      last_membrane_.rays > 0
          ? 0.5 * (last_membrane_.hits_left + last_membrane_.hits_right) /
                last_membrane_.rays
          : 0.0;

  // Contacts: coordination and fabric over particle pairs; the mean
  // particle stress (Love-Weber, branch vectors from each particle's
  // centre of mass to the contact point) over every particle contact.
  const ContactRecorder& rec = w.contacts();
  const std::vector<BodyId> bodies = w.particle_bodies();
  std::vector<Vec2> normals;
  Tensor2 moment;  // sum of l (x) f over particle contacts
  auto add_moment = [&](BodyId body, Vec2 point, Vec2 force) {
    const Vec2 l = point - w.centre_of_mass(body);
    moment.xx += l.x * force.x;
    moment.xy += l.x * force.y;
    moment.yx += l.y * force.x;
    moment.yy += l.y * force.y;
  };
  for (const PairContact& c : rec.pairs()) {
    if (!(c.normal_force > 0.0)) continue;
    const bool pa = w.kind(c.a) == BodyKind::kParticle;
    const bool pb = w.kind(c.b) == BodyKind::kParticle;
    if (pa && pb) normals.push_back(c.normal);
    Vec2 point;
    for (int k = 0; k < c.point_count; ++k)
      point = point + rec.points()[static_cast<std::size_t>(c.point_begin + k)];
    if (c.point_count > 0) point = (1.0 / c.point_count) * point;
    if (pa) add_moment(c.a, point, c.force_on_a);
    if (pb) add_moment(c.b, point, -1.0 * c.force_on_a);
  }
  row.coordination = bodies.empty()
                         ? 0.0
                         : 2.0 * static_cast<double>(normals.size()) /
                               static_cast<double>(bodies.size());
  row.fabric = principal(fabric_tensor(normals));
  if (solid_area_ > 0) {
    // Compression-positive: a contact force pushes a particle away from
    // the contact point, so l (x) f is negative in compression.
    const double k = -1.0 / solid_area_;
    row.particle_stress =
        principal({k * moment.xx, k * moment.xy, k * moment.yx, k * moment.yy});
  }
  double ke = 0.0;
  for (BodyId id : bodies) {
    const Vec2 v = w.velocity(id);
    const double om = w.angular_velocity(id);
    ke += 0.5 * w.mass(id) * dot(v, v) + 0.5 * w.inertia(id) * om * om;
  }
  row.kinetic_energy = ke;
  return row;
}

void BiaxialScene::complete_stress_measures(BiaxialRow* row) const {
  BiaxialRow& r = *row;
  r.s = 0.5 * (r.sigma1 + r.sigma3);
  r.t = 0.5 * (r.sigma1 - r.sigma3);
  r.q = r.sigma1 - r.sigma3;
  r.phi_mob_deg = mobilised_friction_deg(r.sigma1, r.sigma3);
  r.q_over_p = r.s > 0 ? r.q / r.s : 0.0;
  const double rate = r.height > 0 ? options_.shear_velocity() / r.height : 0.0;
  r.inertial_number =
      r.s > 0 ? rate * d_ / std::sqrt(r.s / options_.particles.density) : 0.0;
}

// --- shear
// --------------------------------------------------------------------
RunStatus BiaxialScene::shear() {
  H0_ = height();
  W0_ = last_membrane_.width;
  if (!(W0_ > 0))
    return fail(Termination::kInvalidInput,
                "shear: the membranes found no sample width");
  const bool small = options_.biaxial.protocol == BiaxialProtocol::kSmallStrain;
  const double limit = small ? options_.biaxial.deviatoric_strain_limit
                             : options_.biaxial.axial_strain_limit;
  // Rows: every output.interval of axial strain; for small strain at most
  // 1/50 of the axial strain that reaches the deviatoric limit (~2 x it).
  double interval = options_.output.interval;
  if (small) {
    const double auto_interval = 2.0 * limit / 50.0;
    interval = interval > 0 ? std::min(interval, auto_interval) : auto_interval;
  } else if (!(interval > 0)) {
    interval = limit / 150.0;
  }
  const double v = options_.shear_velocity();
  const double dt = world_->options().dt;
  // Rows carry the platen stresses averaged over the steps since the
  // previous row (row 0: the confinement's last servo window).
  double top_sum = 0.0, bottom_sum = 0.0;
  long summed = 0;
  auto record = [&](long step) {
    BiaxialRow row = measure();
    if (summed > 0) {
      row.sigma1 = top_sum / summed;
      row.sigma1_bottom = bottom_sum / summed;
    } else if (step == 0) {
      row.sigma1 = sigma1_window_;
    }
    top_sum = bottom_sum = 0.0;
    summed = 0;
    complete_stress_measures(&row);
    row.step = step;
    row.time = step * dt;
    result_.rows.push_back(row);
    if (progress_) {
      const double done = small ? row.strain.deviatoric : row.strain.axial;
      progress_(row, std::clamp(done / limit, 0.0, 1.0));
    }
    return row;
  };
  record(0);
  long next_k = 1;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 1;; ++k) {
    const RunStatus s = membrane_step(v);
    shear_steps_ = k;
    top_sum += vertical_stress(last_membrane_.width);
    bottom_sum += bottom_stress(last_membrane_.width);
    ++summed;
    if (s.failed()) {
      record(k);
      return s;
    }
    const BiaxialStrains e =
        biaxial_strains(H0_, W0_, height(), last_membrane_.width);
    const bool done = (small ? e.deviatoric : e.axial) >= limit - 1e-12;
    if (e.axial >= next_k * interval - 1e-12 || done) {
      record(k);
      next_k = static_cast<long>(std::floor(e.axial / interval + 1e-9)) + 1;
    }
    if (done) return {Termination::kCompleted, "", k};
    if (k >= options_.limits.max_steps) {
      record(k);
      std::ostringstream out;
      out << "shear: limits.max_steps = " << options_.limits.max_steps
          << " reached at axial strain " << e.axial;
      return fail(Termination::kStepLimit, out.str());
    }
    if (options_.limits.max_seconds > 0.0 && k % 100 == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
                .count() > options_.limits.max_seconds) {
      record(k);
      std::ostringstream out;
      out << "shear: limits.max_seconds = " << options_.limits.max_seconds
          << " reached at axial strain " << e.axial;
      return fail(Termination::kStepLimit, out.str());
    }
  }
}

// --- summarise
// ----------------------------------------------------------------
void BiaxialScene::summarise() {
  BiaxialSummary& s = result_.summary;
  summarise_biaxial_rows(
      result_.rows, options_.biaxial.protocol == BiaxialProtocol::kSmallStrain,
      &s);
  s.particles = world_ ? static_cast<int>(world_->particle_bodies().size()) : 0;
  s.steps = world_ ? world_->step_count() : 0;
  s.confinement_steps = confinement_steps_;
  s.shear_steps = shear_steps_;
  s.confinement_error = confinement_error_;
  s.seconds = seconds_;
  s.ms_per_step = s.steps > 0 ? 1000.0 * seconds_ / s.steps : 0.0;
}

BiaxialResult run_biaxial_scene(const BiaxialSceneOptions& options,
                                std::optional<BiaxialBackfill> backfill) {
  BiaxialScene scene(options, std::move(backfill));
  return scene.run();
}

}  // namespace rampart::dem
