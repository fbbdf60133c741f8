// Regular and random particle shapes (Li 2020, ch. 5). Sizes are
// bounding-circle diameters.
#pragma once

#include <cstdint>
#include <string>

#include "rampart/base/invalid.hpp"
#include "rampart/packing/packing.hpp"

namespace rampart::packing {

ParticleShape disc_shape(double diameter);
// Regular n-gon inscribed in a circle of the given diameter, one vertex
// on the +x axis.
ParticleShape regular_polygon_shape(int vertices, double diameter);
ParticleShape hexagon_shape(double diameter);

// `vertices` points at random angles on a circle of the given diameter,
// then compressed across the x axis by 1 / aspect_ratio, so the long axis
// keeps the diameter. Successive angles are at least a quarter of the
// regular spacing apart and no gap reaches pi: no near-duplicate
// vertices, and the circle's centre stays inside.
ParticleShape random_polygon_shape(int vertices, double diameter,
                                   double aspect_ratio, std::uint64_t seed);

enum class ShapeFamily { kDisc, kDodecagon, kHexagon, kNgon };
bool parse_shape_family(const std::string& name, ShapeFamily* family);

struct ShapeOptions {
  ShapeFamily family = ShapeFamily::kDodecagon;
  double size = 1.0;      // m; bounding-circle diameter
  double size_max = 1.0;  // m; > size: diameters uniform in [size, size_max]
  double aspect_ratio = 1.0;  // >= 1; random polygons only
  int vertices = 12;          // dodecagon / ngon, in [3, 64]
  std::uint64_t seed = 1;

  bool validate(Invalid* why = nullptr) const;
};

// `count` shapes (positions at the origin; deposition places them).
ParticleList make_particles(int count, const ShapeOptions& options);

}  // namespace rampart::packing
