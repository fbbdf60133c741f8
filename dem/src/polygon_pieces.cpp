#include "polygon_pieces.hpp"

#include <box2d/box2d.h>

#include <cassert>
#include <cmath>
#include <sstream>

namespace rampart::dem {

static_assert(kMaxPolygonVertices == b2_maxPolygonVertices,
              "Box2D built with another b2_maxPolygonVertices");
static_assert(static_cast<float>(kLinearSlop) == b2_linearSlop,
              "Box2D built with another b2_linearSlop");

using packing::ConvexPolygon;
using packing::Vec2;

std::vector<ConvexPolygon> split_convex_polygon(const ConvexPolygon& polygon,
                                                int max_vertices) {
  assert(max_vertices >= 3);
  const int n = static_cast<int>(polygon.size());
  if (n <= max_vertices) return {polygon};
  // A fan of sub-polygons from vertex 0: piece k holds vertex 0 and the
  // chain v[a_k] .. v[a_{k+1}], i.e. a_{k+1} - a_k triangles of the fan.
  const int triangles = n - 2;
  const int per_piece = max_vertices - 2;
  const int pieces = (triangles + per_piece - 1) / per_piece;
  std::vector<ConvexPolygon> out;
  out.reserve(pieces);
  int a = 1;
  for (int k = 0; k < pieces; ++k) {
    const int t = triangles / pieces + (k < triangles % pieces ? 1 : 0);
    std::vector<Vec2> v;
    v.reserve(t + 2);
    v.push_back(polygon[0]);
    for (int i = a; i <= a + t; ++i) v.push_back(polygon[i]);
    out.emplace_back(std::move(v));
    a += t;
  }
  return out;
}

namespace {

bool fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}

}  // namespace

bool check_representable(const packing::ParticleShape& shape,
                         std::string* why) {
  std::ostringstream out;
  if (shape.kind == packing::ShapeKind::kDisc) {
    if (!std::isfinite(shape.radius) || shape.radius < kLinearSlop) {
      out << "disc radius " << shape.radius << " m is below Box2D's "
          << kLinearSlop << " m linear slop";
      return fail(why, out.str());
    }
    return true;
  }
  const ConvexPolygon& p = shape.polygon;
  const int n = static_cast<int>(p.size());
  if (n < 3) {
    out << "polygon has " << n << " vertices; at least 3 are needed";
    return fail(why, out.str());
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(p[i].x) || !std::isfinite(p[i].y)) {
      out << "vertex " << i << " is not finite";
      return fail(why, out.str());
    }
  }
  // Box2D welds in float over all pairs (b2PolygonShape::Set); the same
  // float test here means what passes is never welded.
  const float weld = 0.5f * b2_linearSlop;
  for (int i = 0; i < n; ++i) {
    const b2Vec2 vi(static_cast<float>(p[i].x), static_cast<float>(p[i].y));
    for (int j = i + 1; j < n; ++j) {
      const b2Vec2 vj(static_cast<float>(p[j].x), static_cast<float>(p[j].y));
      if (b2DistanceSquared(vi, vj) < weld * weld) {
        out << "vertices " << i << " and " << j << " are "
            << distance(p[i], p[j]) << " m apart; Box2D merges vertices "
            << "closer than " << kWeldDistance << " m";
        return fail(why, out.str());
      }
    }
  }
  const double area = p.signed_area();
  if (!(area > 0.0)) {
    out << "zero or negative area " << area
        << " m^2 (vertices must be counter-clockwise, not collinear)";
    return fail(why, out.str());
  }
  if (area < kMinParticleArea) {
    out << "too small: area " << area << " m^2 is below " << kMinParticleArea
        << " m^2, where Box2D's " << kLinearSlop
        << " m contact slop swamps the shape";
    return fail(why, out.str());
  }
  if (!p.is_convex_ccw(1e-9)) {
    out << "polygon is not convex (Box2D would take its hull)";
    return fail(why, out.str());
  }
  const auto pieces = split_convex_polygon(p);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const double a = pieces[k].area();
    if (a < kMinPieceArea) {
      out << "fixture piece " << k << " of " << pieces.size() << " has area "
          << a << " m^2, below " << kMinPieceArea
          << " m^2 (Box2D asserts on near-zero areas)";
      return fail(why, out.str());
    }
  }
  return true;
}

}  // namespace rampart::dem
