// Small scene builders shared by the dem tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "deposition.hpp"
#include "polygon_pieces.hpp"
#include "rampart/dem/world.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/shapes.hpp"
#include "rampart/packing/skin.hpp"
#include "rampart/packing/voronoi.hpp"
#include "ramps.hpp"

namespace rampart::dem::test {

using packing::ConvexPolygon;
using packing::Particle;
using packing::ParticleShape;
using packing::ShapeKind;

inline constexpr double kMu = 0.4663;  // inter-particle friction, 25 deg
inline constexpr double kPi = std::numbers::pi;

// A Halton tessellation of `domain` with `count` cells; fails the calling
// test if it fails.
inline packing::Packing halton_tessellation(const packing::Rect& domain,
                                            int count) {
  packing::SeedOptions so;
  so.kind = packing::SeedKind::kHalton;
  so.count = count;
  packing::TessellationReport report;
  packing::Packing tess =
      packing::tessellate(domain, packing::make_seeds(domain, so), {}, &report);
  EXPECT_TRUE(report.ok) << report.error;
  return tess;
}

// The same shrunk by the skin: an in-situ packing.
inline packing::Packing skin_shrunk_voronoi(const packing::Rect& domain,
                                            int count, double skin) {
  packing::Packing shrunk;
  std::string why;
  EXPECT_TRUE(packing::shrink_by_skin(halton_tessellation(domain, count), skin,
                                      &shrunk, &why))
      << why;
  return shrunk;
}

inline Vec2 rot(Vec2 v, double a) {
  return {std::cos(a) * v.x - std::sin(a) * v.y,
          std::sin(a) * v.x + std::cos(a) * v.y};
}

inline Particle polygon_particle(int id, std::vector<Vec2> vertices,
                                 Vec2 position, double angle = 0.0) {
  Particle p;
  p.id = id;
  p.shape.kind = ShapeKind::kPolygon;
  p.shape.polygon = ConvexPolygon(std::move(vertices));
  p.position = position;
  p.angle = angle;
  return p;
}

inline Particle square(int id, double side, Vec2 position, double angle = 0.0) {
  const double h = 0.5 * side;
  return polygon_particle(id, {{-h, -h}, {h, -h}, {h, h}, {-h, h}}, position,
                          angle);
}

inline Particle shaped(int id, ParticleShape shape, Vec2 position,
                       double angle = 0.0) {
  Particle p;
  p.id = id;
  p.shape = std::move(shape);
  p.position = position;
  p.angle = angle;
  return p;
}

// Polar moment of area about the centroid, from the vertex formula.
inline double polar_moment_about_centroid(const ConvexPolygon& p) {
  double j = 0.0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % n];
    const double c = a.x * b.y - b.x * a.y;
    j += c * (a.x * a.x + a.x * b.x + b.x * b.x + a.y * a.y + a.y * b.y +
              b.y * b.y);
  }
  j /= 12.0;
  const Vec2 g = p.centroid();
  return j - p.area() * dot(g, g);
}

inline WorldOptions options_with_gravity(double g) {
  WorldOptions o;
  o.gravity = g;
  return o;
}

// A quick deposition: frictionless walls, testing friction, a short fall.
inline DepositionOptions small_deposition(std::uint64_t seed,
                                          double width = 8.0) {
  DepositionOptions d;
  d.container.width = width;
  d.container.wall_friction = 0.0;
  d.seed = seed;
  d.friction = kMu;
  d.drop_clearance = 2.0;  // a short fall for a small scene (Li 2020: 10)
  d.max_steps = 3000;
  return d;
}

inline packing::ParticleList dodecagons(int count, std::uint64_t seed) {
  packing::ShapeOptions s;
  s.family = packing::ShapeFamily::kDodecagon;
  s.seed = seed;
  return packing::make_particles(count, s);
}

}  // namespace rampart::dem::test
