#include "rampart/packing/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "random.hpp"

namespace rampart::packing {
namespace {

ParticleShape polygon_shape(std::vector<Vec2> v) {
  ParticleShape s;
  s.kind = ShapeKind::kPolygon;
  ConvexPolygon p(std::move(v));
  const Vec2 c = p.centroid();
  s.polygon = p.translated({-c.x, -c.y});
  return s;
}

}  // namespace

ParticleShape disc_shape(double diameter) {
  ParticleShape s;
  s.kind = ShapeKind::kDisc;
  s.radius = 0.5 * diameter;
  return s;
}

ParticleShape regular_polygon_shape(int n, double diameter) {
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * k / n;
    v.push_back({0.5 * diameter * std::cos(a), 0.5 * diameter * std::sin(a)});
  }
  return polygon_shape(std::move(v));
}

ParticleShape hexagon_shape(double diameter) {
  return regular_polygon_shape(6, diameter);
}

ParticleShape random_polygon_shape(int n, double diameter, double aspect_ratio,
                                   std::uint64_t seed) {
  Random rng(seed);
  const double spacing = 2.0 * M_PI / n;
  // Uniform random angles conditioned on a minimum gap: the gaps are the
  // minimum plus uniform spacings of what is left of the circle (unit
  // exponentials, normalised), then a random rotation.
  const double min_gap = 0.25 * spacing;
  std::vector<double> gap(static_cast<std::size_t>(n));
  for (;;) {
    double sum = 0.0;
    for (double& g : gap) sum += (g = -std::log(1.0 - rng.uniform()));
    double widest = 0.0;
    for (double& g : gap) {
      g = min_gap + (2.0 * M_PI - n * min_gap) * g / sum;
      widest = std::max(widest, g);
    }
    if (widest < M_PI) break;
  }
  std::vector<double> angle(static_cast<std::size_t>(n));
  double a = rng.uniform(0.0, 2.0 * M_PI);
  for (int k = 0; k < n; ++k) {
    angle[k] = a;
    a += gap[k];
  }
  std::vector<Vec2> v;
  for (double a : angle)
    v.push_back({0.5 * diameter * std::cos(a),
                 0.5 * diameter * std::sin(a) / aspect_ratio});
  return polygon_shape(std::move(v));
}

bool parse_shape_family(const std::string& name, ShapeFamily* f) {
  if (name == "disc")
    *f = ShapeFamily::kDisc;
  else if (name == "dodecagon")
    *f = ShapeFamily::kDodecagon;
  else if (name == "hexagon")
    *f = ShapeFamily::kHexagon;
  else if (name == "ngon")
    *f = ShapeFamily::kNgon;
  else
    return false;
  return true;
}

bool ShapeOptions::validate(Invalid* why) const {
  if (!(size > 0.0) || !std::isfinite(size))
    return refuse(why, "size", size, "must be a positive length");
  if (!(size_max >= size) || !std::isfinite(size_max))
    return refuse(why, "size_max", size_max,
                  "must be >= size (" + invalid_value_text(size) + ")");
  if (!(aspect_ratio >= 1.0) || !std::isfinite(aspect_ratio))
    return refuse(why, "aspect_ratio", aspect_ratio, "must be >= 1");
  if (vertices < 3 || vertices > 64)
    return refuse(why, "vertices", vertices, "must be in [3, 64]");
  return true;
}

ParticleList make_particles(int count, const ShapeOptions& o) {
  Random rng(o.seed);
  ParticleList out;
  out.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    const double d =
        o.size_max > o.size ? rng.uniform(o.size, o.size_max) : o.size;
    Particle p;
    p.id = i;
    switch (o.family) {
      case ShapeFamily::kDisc:
        p.shape = disc_shape(d);
        break;
      case ShapeFamily::kHexagon:
        p.shape = hexagon_shape(d);
        break;
      case ShapeFamily::kNgon:
        p.shape = regular_polygon_shape(o.vertices, d);
        break;
      case ShapeFamily::kDodecagon:
        p.shape =
            random_polygon_shape(o.vertices, d, o.aspect_ratio, rng.bits());
        break;
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace rampart::packing
