#include "deposition.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "polygon_pieces.hpp"

namespace rampart::dem {
namespace {

double bounding_radius(const packing::ParticleShape& shape) {
  if (shape.kind == packing::ShapeKind::kDisc) return shape.radius;
  double r = 0.0;
  for (const Vec2& v : shape.polygon.vertices()) r = std::max(r, length(v));
  return r;
}

// Uniform in [0, 1) from the top 53 bits: the same on every standard
// library, unlike std::uniform_real_distribution.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Random sequential placement of bounding circles in the strip
// x in [0, W], y in [bottom, bottom + height], on a grid of cells one
// largest bounding diameter (plus gap) wide, so each test looks at 3x3
// cells. The strip grows by one cell row after every 200 failed tries.
class Placer {
 public:
  Placer(double width, double bottom, double height, double r_max, double gap)
      : width_(width),
        bottom_(bottom),
        height_(height),
        gap_(gap),
        cell_(2.0 * r_max + gap),
        cols_(std::max(1, static_cast<int>(std::ceil(width / cell_)))) {
    grow_rows();
  }

  Vec2 place(double r, std::mt19937_64& rng) {
    for (int attempt = 1;; ++attempt) {
      if (attempt % 200 == 0) {
        height_ += cell_;
        grow_rows();
      }
      const double x0 = r + gap_, x1 = width_ - r - gap_;
      const double y0 = bottom_ + r, y1 = bottom_ + height_ - r;
      const Vec2 p{x0 + uniform01(rng) * (x1 - x0),
                   y0 + uniform01(rng) * std::max(0.0, y1 - y0)};
      if (free(p, r)) {
        const int id = static_cast<int>(centres_.size());
        centres_.push_back(p);
        radii_.push_back(r);
        cells_[index(p)].push_back(id);
        return p;
      }
    }
  }
  double height() const { return height_; }

 private:
  int col(double x) const {
    return std::clamp(static_cast<int>(x / cell_), 0, cols_ - 1);
  }
  int row(double y) const {
    return std::clamp(static_cast<int>((y - bottom_) / cell_), 0, rows_ - 1);
  }
  std::size_t index(Vec2 p) const {
    return static_cast<std::size_t>(row(p.y)) * cols_ + col(p.x);
  }
  void grow_rows() {
    rows_ = static_cast<int>(std::ceil(height_ / cell_)) + 1;
    cells_.resize(static_cast<std::size_t>(rows_) * cols_);
  }
  bool free(Vec2 p, double r) const {
    const int c = col(p.x), w = row(p.y);
    for (int j = std::max(0, w - 1); j <= std::min(rows_ - 1, w + 1); ++j)
      for (int i = std::max(0, c - 1); i <= std::min(cols_ - 1, c + 1); ++i)
        for (int k : cells_[static_cast<std::size_t>(j) * cols_ + i])
          if (distance(p, centres_[k]) < r + radii_[k] + gap_) return false;
    return true;
  }

  double width_, bottom_, height_, gap_, cell_;
  int cols_, rows_ = 0;
  std::vector<std::vector<int>> cells_;
  std::vector<Vec2> centres_;
  std::vector<double> radii_;
};

}  // namespace

DepositionSummary deposit(const packing::ParticleList& particles,
                          const DepositionOptions& o, World* world) {
  DepositionSummary s;
  auto invalid = [&s](std::string message) {
    s.status = {Termination::kInvalidInput, std::move(message), 0};
    return s;
  };
  Invalid invalid_options;
  if (!o.validate(&invalid_options)) return invalid(invalid_options.message());
  std::string why;
  if (particles.empty()) return invalid("particles: none to deposit");
  if (!(world->gravity() > 0.0))
    return invalid("gravity = 0: deposition needs gravity > 0");
  // Check every shape before building anything, so a bad particle leaves
  // the world untouched.
  std::vector<double> radii;
  radii.reserve(particles.size());
  for (const auto& p : particles) {
    if (!check_representable(p.shape, &why))
      return invalid("particle " + std::to_string(p.id) + ": " + why);
    radii.push_back(bounding_radius(p.shape));
  }
  const double r_max = *std::max_element(radii.begin(), radii.end());
  double r_sum = 0.0, area = 0.0;
  for (double r : radii) {
    r_sum += r;
    area += std::numbers::pi * r * r;
  }
  s.particle_size = 2.0 * r_sum / static_cast<double>(radii.size());
  const double width = o.container.width;
  const double gap = 0.01 * s.particle_size;
  if (width <= 2.0 * (r_max + gap)) {
    std::ostringstream out;
    out << "container.width = " << width
        << ": must exceed the largest bounding diameter " << 2.0 * r_max
        << " m";
    return invalid(out.str());
  }

  // Placement.
  s.drop_bottom = o.drop_clearance * s.particle_size;
  const double height =
      std::max(area / (o.drop_fill * width), 2.0 * (r_max + gap));
  Placer placer(width, s.drop_bottom, height, r_max, gap);
  std::mt19937_64 rng(o.seed);
  packing::ParticleList placed = particles;
  s.drop_top = s.drop_bottom;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    placed[i].position = placer.place(radii[i], rng);
    placed[i].angle = 2.0 * std::numbers::pi * uniform01(rng);
    s.drop_top = std::max(s.drop_top, placed[i].position.y + radii[i]);
  }

  // Container: the base's top face at y = 0, walls' inner faces at x = 0
  // and x = W, reaching above the drop region; walls overlap the base so
  // no corner gap opens.
  const double t = o.container.wall_thickness;
  const double wall_top = s.drop_top + s.particle_size;
  BoxDef base;
  base.centre = {0.5 * width, -0.5 * t};
  base.half_width = 0.5 * width + t;
  base.half_height = 0.5 * t;
  base.friction = o.container.base_friction;
  BoxDef wall;
  wall.half_width = 0.5 * t;
  wall.half_height = 0.5 * (wall_top + t);
  wall.friction = o.container.wall_friction;
  wall.centre = {-0.5 * t, 0.5 * (wall_top - t)};
  BoxDef right = wall;
  right.centre.x = width + 0.5 * t;
  for (auto [def, id] :
       {std::pair{&base, &s.base}, std::pair{&wall, &s.left_wall},
        std::pair{&right, &s.right_wall}}) {
    BodyResult r = world->add_box(*def);
    if (!r.ok()) return invalid("container: " + r.error);
    *id = r.id;
  }
  double mass = 0.0;
  s.particles.reserve(placed.size());
  for (const auto& p : placed) {
    BodyResult r = world->add_particle(p, o.density, o.friction);
    if (!r.ok()) return invalid(r.error);
    s.particles.push_back(r.id);
    mass += world->mass(r.id);
  }

  // Fall and settle.
  const double dt = world->options().dt;
  const long armed_after = static_cast<long>(
      std::ceil(std::sqrt(2.0 * s.drop_top / world->gravity()) / dt));
  int quiet = 0;
  constexpr double kSleepSpeed = 0.01, kSleepTime = 0.5;  // b2_* constants
  const bool no_sleep_in_fall =
      world->gravity() * kSleepTime < 2.0 * kSleepSpeed;
  if (no_sleep_in_fall) world->set_sleeping_allowed(false);
  // The height rule: window means of the centre of mass's height.
  const long window = std::max(1L, std::lround(o.rest_window / dt));
  double height_sum = 0.0, previous_mean = 0.0;
  long in_window = 0;
  bool have_previous = false;
  auto centre_height = [&] {
    double moment = 0.0;
    for (BodyId id : s.particles)
      moment += world->mass(id) * world->centre_of_mass(id).y;
    return moment / mass;
  };
  for (long k = 1; k <= o.max_steps; ++k) {
    if (no_sleep_in_fall && k == armed_after) world->set_sleeping_allowed(true);
    RunStatus st = world->step();
    if (st.failed()) {
      st.steps = k;
      s.status = st;
      s.kinetic_energy = world->kinetic_energy();
      return s;
    }
    s.kinetic_energy = world->kinetic_energy();
    if (world->awake_count() == 0) {
      s.status = {Termination::kAllAsleep, "every particle asleep", k};
      return s;
    }
    if (k < armed_after) continue;
    const double rms = std::sqrt(2.0 * s.kinetic_energy / mass);
    quiet = rms < o.settle_speed ? quiet + 1 : 0;
    if (quiet >= o.quiet_steps) {
      std::ostringstream out;
      out << "rms speed below " << o.settle_speed << " m/s for "
          << o.quiet_steps << " steps";
      s.status = {Termination::kKineticEnergyLow, out.str(), k};
      return s;
    }
    if (o.rest == DepositionRest::kHeight) {
      height_sum += centre_height();
      if (++in_window < window) continue;
      const double mean = height_sum / static_cast<double>(in_window);
      height_sum = 0.0;
      in_window = 0;
      const double change = std::abs(mean - previous_mean);
      const bool steady =
          have_previous && change < o.rest_height_change * s.particle_size;
      previous_mean = mean;
      have_previous = true;
      if (steady) {
        std::ostringstream out;
        out << "mean centre height steady: changed " << change
            << " m between two " << o.rest_window << " s windows";
        s.status = {Termination::kHeightSteady, out.str(), k};
        return s;
      }
    }
  }
  std::ostringstream out;
  out << "not at rest after max_steps = " << o.max_steps << " steps";
  s.status = {Termination::kStepLimit, out.str(), o.max_steps};
  return s;
}

int trim(World* world, double height) {
  int removed = 0;
  for (BodyId id : world->particle_bodies()) {
    if (world->centre_of_mass(id).y > height) {
      world->remove_body(id);
      ++removed;
    }
  }
  return removed;
}

double highest_particle_top(const World& world) {
  double top = -INFINITY;
  for (BodyId id : world.particle_bodies()) top = std::max(top, world.top(id));
  return top;
}

}  // namespace rampart::dem
