#include "rampart/packing/skin.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rampart/packing/descriptors.hpp"

namespace rampart::packing {
namespace {

// Outward unit normal of edge k of a CCW polygon.
Vec2 outward_normal(const ConvexPolygon& p, std::size_t k) {
  const Vec2 e = p.at_cyclic(k, 1) - p[k];
  const double l = length(e);
  return {e.y / l, -e.x / l};
}

// Index of the edge of `shrunk` lying on the offset of edge k of
// `original` (same outward normal), or -1 if that edge vanished.
int matching_edge(const ConvexPolygon& original, std::size_t k,
                  const ConvexPolygon& shrunk) {
  const Vec2 n = outward_normal(original, k);
  for (std::size_t j = 0; j < shrunk.size(); ++j) {
    if (distance(shrunk[j], shrunk.at_cyclic(j, 1)) == 0.0) continue;
    if (dot(outward_normal(shrunk, j), n) > 1.0 - 1e-9)
      return static_cast<int>(j);
  }
  return -1;
}

}  // namespace

ConvexPolygon offset_inward(const ConvexPolygon& polygon, double t) {
  ConvexPolygon result = polygon;
  for (std::size_t k = 0; k < polygon.size() && !result.empty(); ++k) {
    const Vec2 n = outward_normal(polygon, k);
    result = result.clipped(HalfPlane{n, dot(n, polygon[k]) - t});
  }
  if (result.empty() || result.signed_area() <= 0.0) return {};
  return result;
}

bool shrink_by_skin(const Packing& in, double t, Packing* out, std::string* why,
                    double min_edge) {
  if (!(t >= 0.0) || !std::isfinite(t)) {
    std::ostringstream m;
    m << "skin = " << t << ": must be a finite thickness >= 0";
    *why = m.str();
    return false;
  }
  *out = in;
  if (t == 0.0) return true;
  out->skin = in.skin + t;
  for (std::size_t i = 0; i < in.cells.size(); ++i) {
    // Vertices closer than this would be merged by any consumer; a cell
    // whose inscribed radius is barely above t would shrink to a sliver.
    ConvexPolygon s = offset_inward(in.cells[i], t)
                          .without_near_duplicates(std::max(
                              1e-9 * std::sqrt(in.cells[i].area()), min_edge));
    if (s.size() < 3) {
      std::ostringstream m;
      m << "skin = " << t << ": would collapse cell " << i
        << " (inscribed radius " << inscribed_radius(in.cells[i])
        << " m); the skin must be smaller than every cell's inscribed radius";
      *why = m.str();
      return false;
    }
    out->cells[i] = std::move(s);
  }
  // An edge the chamfer cut away (-1) stays cut away: it has no normal to
  // match, and edge -1 read as an index is no edge at all.
  for (Contact& c : out->contacts) {
    if (c.edge_a >= 0)
      c.edge_a = matching_edge(in.cells[c.a], c.edge_a, out->cells[c.a]);
    if (c.edge_b >= 0)
      c.edge_b = matching_edge(in.cells[c.b], c.edge_b, out->cells[c.b]);
  }
  return true;
}

}  // namespace rampart::packing
