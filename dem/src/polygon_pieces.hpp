// Turning packing shapes into shapes Box2D 2.4.1 accepts. Box2D polygons
// hold at most 8 vertices, weld vertices closer than 2.5 mm and assert
// (abort the process) on degenerate input, so every shape is checked here
// first and larger polygons are split into convex pieces on one body.
#pragma once

#include <string>
#include <vector>

#include "rampart/packing/geometry.hpp"
#include "rampart/packing/packing.hpp"

namespace rampart::dem {

// Debian's Box2D 2.4.1 compile-time constants, in double (the engine's
// own values are checked against these where Box2D is compiled in).
inline constexpr int kMaxPolygonVertices = 8;  // b2_maxPolygonVertices
inline constexpr double kLinearSlop = 0.005;   // m; b2_linearSlop
inline constexpr double kWeldDistance = 0.5 * kLinearSlop;  // m

// A particle smaller than this is swamped by the 5 mm contact slop Box2D
// lets bodies overlap by (a 1 cm square).
inline constexpr double kMinParticleArea = 4.0 * kLinearSlop * kLinearSlop;
// Box2D asserts on pieces of area <= b2_epsilon (1.2e-7 m2) in float; a
// margin of ~10x keeps float rounding clear of it.
inline constexpr double kMinPieceArea = 1e-6;  // m2

// Splits a convex counter-clockwise polygon into convex pieces of at most
// `max_vertices` vertices by diagonals from vertex 0 (a fan of
// sub-polygons). The pieces use the original vertices only, so their
// union is the polygon exactly and shared diagonals match bit for bit;
// triangles are shared out evenly, so a 12-gon gives two 7-gons. A polygon
// that fits comes back whole. Requires max_vertices >= 3.
std::vector<packing::ConvexPolygon> split_convex_polygon(
    const packing::ConvexPolygon& polygon,
    int max_vertices = kMaxPolygonVertices);

// True when Box2D can represent the shape as given (after splitting), with
// no welding, no assertion and no silent change: finite coordinates, at
// least 3 vertices, all pairwise at least kWeldDistance apart in float,
// convex and counter-clockwise, area >= kMinParticleArea, every piece of
// area >= kMinPieceArea; discs of radius >= kLinearSlop. Otherwise `why`
// says what is wrong (without the particle id; the World adds it).
bool check_representable(const packing::ParticleShape& shape, std::string* why);

}  // namespace rampart::dem
