#include "rampart/packing/chamfer.hpp"

#include <cmath>
#include <sstream>
#include <vector>

namespace rampart::packing {
namespace {

// The shortest edge a chamfered cell may keep, relative to the cell's
// size (the square root of its area): the tolerance the skin merges
// vertices at, far above the 1e-16 rounding of a coordinate.
constexpr double kResolvedEdge = 1e-9;

bool at_domain_corner(Vec2 v, const Rect& d) {
  return (v.x == d.x0 || v.x == d.x1) && (v.y == d.y0 || v.y == d.y1);
}

// The point at `f` of the way from v towards w. Both cells that share the
// edge evaluate this with the same operands, so they get the same bits.
Vec2 towards(Vec2 v, Vec2 w, double f) { return v + f * (w - v); }

// Every edge of a chamfered cell (the cut at a corner, f times the span of
// its neighbours; what is left of an edge, 1 - 2f times it) must be long
// against the rounding of its end points, or its direction is noise: a
// skin offsets along a random normal and the cell is no longer convex. An
// edge that min_edge merges away is no edge.
bool edges_resolved(const std::vector<Vec2>& v, std::size_t cell, double size,
                    double fraction, double min_edge, std::string* why) {
  const double shortest = kResolvedEdge * size;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double d = distance(v[k], v[(k + 1) % v.size()]);
    if (d >= shortest || d < min_edge) continue;
    std::ostringstream m;
    m.precision(12);
    m << "chamfer = " << fraction << ": leaves cell " << cell;
    m.precision(6);
    m << " an edge of " << d << " m, shorter than " << kResolvedEdge
      << " of the cell's size (" << size
      << " m), too short to have a direction; use 0, a chamfer that keeps "
         "every edge longer, or a min_edge that merges it";
    *why = m.str();
    return false;
  }
  return true;
}

}  // namespace

bool chamfer(const Packing& in, double fraction, Packing* out, std::string* why,
             double min_edge) {
  if (!(fraction >= 0.0 && fraction < 0.5)) {
    std::ostringstream m;
    m << "chamfer = " << fraction << ": must be in [0, 0.5)";
    *why = m.str();
    return false;
  }
  *out = in;
  if (fraction == 0.0) return true;
  out->chamfer = fraction;
  // new_edge[i][k]: index, in the chamfered cell i, of what was edge k.
  std::vector<std::vector<int>> new_edge(in.cells.size());
  for (std::size_t i = 0; i < in.cells.size(); ++i) {
    const ConvexPolygon& cell = in.cells[i];
    std::vector<Vec2> v;
    v.reserve(2 * cell.size());
    new_edge[i].resize(cell.size());
    for (std::size_t k = 0; k < cell.size(); ++k) {
      const Vec2 c = cell[k];
      if (at_domain_corner(c, in.domain)) {
        v.push_back(c);
      } else {
        v.push_back(towards(c, cell.at_cyclic(k, -1), fraction));
        v.push_back(towards(c, cell.at_cyclic(k, 1), fraction));
      }
      new_edge[i][k] = static_cast<int>(v.size()) - 1;
    }
    if (!edges_resolved(v, i, std::sqrt(cell.area()), fraction, min_edge, why))
      return false;
    // Merge vertices closer than min_edge into the midpoint of the pair
    // (computed from the original pair, so a shared edge's two cells get
    // the same point).
    const std::size_t n = v.size();
    std::vector<int> group(n);
    std::vector<Vec2> merged;
    for (std::size_t k = 0; k < n; ++k) {
      if (!merged.empty() && k > 0 && distance(v[k], v[k - 1]) < min_edge &&
          group[k - 1] == static_cast<int>(merged.size()) - 1 &&
          (k < 2 || group[k - 2] != group[k - 1])) {
        merged.back() = 0.5 * (v[k - 1] + v[k]);
        group[k] = group[k - 1];
        continue;
      }
      merged.push_back(v[k]);
      group[k] = static_cast<int>(merged.size()) - 1;
    }
    // The pair across the wrap-around (last, first).
    if (merged.size() > 3 && n > 1 && group[n - 1] != group[0] &&
        group[n - 1] != (n > 1 ? group[n - 2] : -1) && group[0] != group[1] &&
        distance(v[n - 1], v[0]) < min_edge) {
      merged[0] = 0.5 * (v[n - 1] + v[0]);
      merged.pop_back();
      group[n - 1] = 0;
    }
    for (std::size_t k = 0; k < in.cells[i].size(); ++k) {
      const int s = new_edge[i][k];
      const int e = static_cast<int>((static_cast<std::size_t>(s) + 1) % n);
      new_edge[i][k] = group[s] == group[e] ? -1 : group[s];
    }
    out->cells[i] = ConvexPolygon(std::move(merged));
  }
  for (Contact& c : out->contacts) {
    const ConvexPolygon& a = in.cells[c.a];
    const Vec2 v = a[c.edge_a];
    const Vec2 w = a.at_cyclic(c.edge_a, 1);
    c.p = towards(v, w, fraction);
    c.q = towards(w, v, fraction);
    c.edge_a = new_edge[c.a][c.edge_a];
    c.edge_b = new_edge[c.b][c.edge_b];
    if (c.edge_a < 0 || c.edge_b < 0) {
      c.p = c.q = 0.5 * (c.p + c.q);
    } else if (min_edge > 0) {
      // A merged corner moves an end by less than min_edge / 2; the
      // contact follows cell a (cell b's end may differ by as much).
      c.p = out->cells[c.a][c.edge_a];
      c.q = out->cells[c.a].at_cyclic(c.edge_a, 1);
    }
  }
  return true;
}

double void_ratio(const Packing& p) {
  const double solid = p.cell_area_sum();
  return (p.domain.area() - solid) / solid;
}

}  // namespace rampart::packing
