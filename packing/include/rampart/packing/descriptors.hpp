// Shape and size descriptors (Li 2020, ch. 4; grading eqs 5.3-5.4).
#pragma once

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "rampart/packing/packing.hpp"

namespace rampart::packing {

struct Circle {
  Vec2 centre;
  double radius = 0.0;
};

// Largest circle inside a convex polygon (exact: the optimum touches three
// edge lines, or two parallel ones and a third).
Circle largest_inscribed_circle(const ConvexPolygon& polygon);
double inscribed_radius(const ConvexPolygon& polygon);
// Smallest circle containing the vertices (Welzl's move-to-front).
Circle smallest_enclosing_circle(const ConvexPolygon& polygon);

// Inscribed radius / enclosing radius: cos(pi/n) for a regular n-gon.
double circularity(const ConvexPolygon& polygon);
// Smallest caliper width; for a convex polygon one side lies on a caliper.
double min_feret(const ConvexPolygon& polygon);
// Largest caliper width (the diameter of the vertex set).
double max_feret(const ConvexPolygon& polygon);
// Length / width of the bounding rectangle aligned with the minimum
// caliper: 1 for regular polygons with an even number of sides.
double aspect_ratio(const ConvexPolygon& polygon);

// Descriptors of a particle shape (discs: circularity 1, width = diameter).
double circularity(const ParticleShape& shape);
double min_feret(const ParticleShape& shape);
double aspect_ratio(const ParticleShape& shape);

// Grading from the cumulative count distribution of minimum diameters.
// Percentiles interpolate linearly between order statistics: D_p is the
// value at position p (n - 1) of the sorted sizes (0-based).
struct Grading {
  double d10 = 0.0;
  double d30 = 0.0;
  double d60 = 0.0;
  double uniformity = 0.0;  // U = D60 / D10 (eq 5.3)
  double curvature = 0.0;   // Z = D30^2 / (D60 D10) (eq 5.4)
};
double percentile(std::vector<double> values, double p);
Grading grading(const std::vector<double>& min_diameters);
Grading grading(const ParticleList& particles);
Grading grading(const Packing& packing);
// {"D10", "D30", "D60", "U", "Z"}.
void to_json(nlohmann::json& j, const Grading& g);

// A tessellation's cells at a glance (summary.json of a packing).
struct PackingStatistics {
  std::size_t cells = 0;
  std::size_t contacts = 0;
  double domain_area = 0.0;       // m2
  double cell_area_sum = 0.0;     // m2
  double void_ratio = 0.0;        // (domain - cell area) / cell area
  double mean_area = 0.0;         // m2 per cell
  double area_cv = 0.0;           // standard deviation / mean of the areas
  double mean_circularity = 0.0;  // of the cells
  Grading grading;
};
// Requires at least one cell.
PackingStatistics packing_statistics(const Packing& packing);
// Under the field names, the grading as above.
void to_json(nlohmann::json& j, const PackingStatistics& s);

// Void ratio inside `region`: (region area - solid area in it) / solid
// area in it, from exact polygon and disc intersection areas.
double void_ratio_in(const ParticleList& particles, const Rect& region);
double void_ratio_in(const Packing& packing, const Rect& region);

// The solid area of the particles in each cell of a grid laid over
// `region`: square cells of side `cell` from the region's bottom left, the
// last column and row cut at its edges; row-major from the bottom (cell
// (i, j) at solid[j * nx + i]). Exact intersection areas; each particle is
// clipped against only the cells its bounding box touches.
struct AreaGrid {
  Rect region;
  double cell = 1.0;
  int nx = 0, ny = 0;
  std::vector<double> solid;
  Rect cell_rect(int i, int j) const;
  // (cell area - solid) / solid; +inf for an empty cell.
  double void_ratio(int i, int j) const;
};
AreaGrid solid_area_grid(const ParticleList& particles, const Rect& region,
                         double cell);

}  // namespace rampart::packing
