#include "rampart/packing/seeds.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rampart/base/angles.hpp"
#include "random.hpp"

namespace rampart::packing {

bool parse_seed_kind(const std::string& name, SeedKind* kind) {
  if (name == "uniform")
    *kind = SeedKind::kUniform;
  else if (name == "halton")
    *kind = SeedKind::kHalton;
  else if (name == "grid")
    *kind = SeedKind::kGrid;
  else if (name == "rotated-grid")
    *kind = SeedKind::kRotatedGrid;
  else
    return false;
  return true;
}

const char* seed_kind_name(SeedKind kind) {
  switch (kind) {
    case SeedKind::kUniform:
      return "uniform";
    case SeedKind::kHalton:
      return "halton";
    case SeedKind::kGrid:
      return "grid";
    case SeedKind::kRotatedGrid:
      return "rotated-grid";
  }
  return "?";
}

bool SeedOptions::validate(Invalid* why) const {
  if (count < 1) return refuse(why, "count", count, "must be at least 1");
  // A million cells is a backfill of a thousand particles a side, far
  // past any wall or biaxial sample; more would only exhaust memory.
  if (count > kMaxSeedCount)
    return refuse(why, "count", count,
                  "must be at most " + std::to_string(kMaxSeedCount));
  if (!(jitter >= 0.0 && jitter <= 1.0))
    return refuse(why, "jitter", jitter, "must be in [0, 1]");
  if (!std::isfinite(angle_deg)) return refuse(why, "angle", "must be finite");
  return true;
}

double radical_inverse(std::uint64_t i, unsigned base) {
  double inv = 1.0 / base;
  double f = inv;
  double r = 0.0;
  while (i > 0) {
    r += f * static_cast<double>(i % base);
    i /= base;
    f *= inv;
  }
  return r;
}

namespace {

std::vector<Vec2> uniform_seeds(const Rect& d, int count, Random& rng) {
  std::vector<Vec2> s(static_cast<std::size_t>(count));
  for (Vec2& p : s) {
    p.x = rng.uniform(d.x0, d.x1);
    p.y = rng.uniform(d.y0, d.y1);
  }
  return s;
}

// A leaped start keeps the low discrepancy of the sequence while letting
// the integer seed pick a different, reproducible point set.
std::vector<Vec2> halton_seeds(const Rect& d, int count, Random& rng) {
  const std::uint64_t start = 1 + rng.below(1u << 20);
  std::vector<Vec2> s(static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < s.size(); ++k) {
    s[k].x = d.x0 + d.width() * radical_inverse(start + k, 2);
    s[k].y = d.y0 + d.height() * radical_inverse(start + k, 3);
  }
  return s;
}

// Block-centred lattice point plus a jitter of up to half a block each way
// (jitter = 1: anywhere in the block).
Vec2 jittered(Vec2 centre, double bx, double by, double jitter, Random& rng) {
  return {centre.x + jitter * bx * (rng.uniform() - 0.5),
          centre.y + jitter * by * (rng.uniform() - 0.5)};
}

std::vector<Vec2> grid_seeds(const Rect& d, int count, double jitter,
                             Random& rng) {
  const int nx = std::max(
      1,
      static_cast<int>(std::lround(std::sqrt(count * d.width() / d.height()))));
  const int ny = std::max(1, static_cast<int>(std::lround(double(count) / nx)));
  const double bx = d.width() / nx;
  const double by = d.height() / ny;
  std::vector<Vec2> s;
  s.reserve(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s.push_back(jittered({d.x0 + (i + 0.5) * bx, d.y0 + (j + 0.5) * by}, bx,
                           by, jitter, rng));
  return s;
}

// Square lattice in a frame rotated by `angle` about the domain centre,
// covering the domain; lattice points outside the domain are dropped.
std::vector<Vec2> rotated_grid_seeds(const Rect& d, int count, double angle_deg,
                                     double jitter, Random& rng) {
  const double angle = rad(angle_deg);
  const double block = std::sqrt(d.area() / count);
  const Vec2 centre{0.5 * (d.x0 + d.x1), 0.5 * (d.y0 + d.y1)};
  const double half_diag = 0.5 * std::hypot(d.width(), d.height());
  const int n = static_cast<int>(std::ceil(half_diag / block)) + 1;
  std::vector<Vec2> s;
  for (int j = -n; j < n; ++j) {
    for (int i = -n; i < n; ++i) {
      const Vec2 local = jittered({(i + 0.5) * block, (j + 0.5) * block}, block,
                                  block, jitter, rng);
      const Vec2 p = centre + rotate(local, angle);
      if (p.x > d.x0 && p.x < d.x1 && p.y > d.y0 && p.y < d.y1) s.push_back(p);
    }
  }
  return s;
}

}  // namespace

std::vector<Vec2> make_seeds(const Rect& domain, const SeedOptions& o) {
  Random rng(o.seed);
  switch (o.kind) {
    case SeedKind::kUniform:
      return uniform_seeds(domain, o.count, rng);
    case SeedKind::kHalton:
      return halton_seeds(domain, o.count, rng);
    case SeedKind::kGrid:
      return grid_seeds(domain, o.count, o.jitter, rng);
    case SeedKind::kRotatedGrid:
      return rotated_grid_seeds(domain, o.count, o.angle_deg, o.jitter, rng);
  }
  return {};
}

}  // namespace rampart::packing
