#include "rampart/packing/packing_check.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

namespace rampart::packing {
namespace {

std::string at(const char* list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

std::string point_text(Vec2 p) {
  return "[" + invalid_value_text(p.x) + ", " + invalid_value_text(p.y) + "]";
}

// Rounding in the file and in the clipping that made the cells stays far
// below this (coordinates are written at round-trip precision).
double length_tolerance(const Rect& d) {
  return 1e-9 * (d.width() + d.height());
}

// A contact end may sit off its edge's line by the skin plus this fraction
// of the edge's and the contact's lengths. Without merged corners the ends
// lie on the line to rounding; merging corners shorter than min_edge (in
// the tessellation and the chamfer) moves them by up to min_edge / 2 and
// tilts the edge, which min_edge is not in the file to bound. Over 6400
// packings this library made (chamfer 0 to 0.45, skin 0 to 0.03 m,
// min_edge 0 to 0.05 m) the worst end sat 0.37 of the sum off; a contact
// filed under the wrong edge of a cell sits about a whole edge off.
constexpr double kContactOffsetTolerance = 0.5;

bool inside(const Rect& d, Vec2 p, double tol) {
  return std::isfinite(p.x) && std::isfinite(p.y) && p.x >= d.x0 - tol &&
         p.x <= d.x1 + tol && p.y >= d.y0 - tol && p.y <= d.y1 + tol;
}

bool check_point(const Rect& d, Vec2 p, const std::string& field,
                 Invalid* why) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    return refuse(why, field, point_text(p), "must be finite");
  if (!inside(d, p, length_tolerance(d)))
    return refuse(why, field, point_text(p), "lies outside the domain");
  return true;
}

bool check_header(const Packing& p, Invalid* why) {
  const Rect& d = p.domain;
  if (!std::isfinite(d.x0) || !std::isfinite(d.y0) || !std::isfinite(d.x1) ||
      !std::isfinite(d.y1) || !(d.width() > 0 && d.height() > 0) ||
      !std::isfinite(d.width()) || !std::isfinite(d.height()))
    return refuse(why, "domain",
                  "must be finite with positive width and height");
  // The fraction of each edge cut off at each end: half would cut it away.
  if (!(p.chamfer >= 0 && p.chamfer < 0.5))
    return refuse(why, "chamfer", p.chamfer, "must be in [0, 0.5)");
  if (!(p.skin >= 0) || !std::isfinite(p.skin))
    return refuse(why, "skin", p.skin, "must be finite and >= 0");
  if (!p.seeds.empty() && p.seeds.size() != p.cells.size())
    return refuse(why, "cells", "either every cell or none has a seed");
  return true;
}

bool check_cell(const Packing& p, std::size_t i, Invalid* why) {
  const ConvexPolygon& c = p.cells[i];
  const std::string field = at("cells", i);
  if (c.size() < 3)
    return refuse(why, field + ".vertices", c.size(),
                  "must have at least 3 vertices");
  for (std::size_t k = 0; k < c.size(); ++k)
    if (!check_point(p.domain, c[k], field + ".vertices" + at("", k), why))
      return false;
  if (!c.is_convex_ccw(1e-9) || !(c.signed_area() > 0))
    return refuse(why, field + ".vertices",
                  "polygon must be convex and counter-clockwise");
  if (i < p.seeds.size() &&
      !check_point(p.domain, p.seeds[i], field + ".seed", why))
    return false;
  return true;
}

double distance_to_line(Vec2 x, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len = length(d);
  if (!(len > 0)) return distance(x, a);
  return std::abs(cross(d, x - a)) / len;
}

// The contact's segment lies along the named edge, at most the skin away
// (a skin offsets the cells inward while the contacts keep the
// tessellation's segment); edge -1 is an edge the chamfer cut away.
bool check_contact_edge(const Packing& p, const Contact& k, bool side_a,
                        const std::string& field, Invalid* why) {
  const int cell = side_a ? k.a : k.b;
  const int edge = side_a ? k.edge_a : k.edge_b;
  const ConvexPolygon& c = p.cells[static_cast<std::size_t>(cell)];
  const int n = static_cast<int>(c.size());
  if (edge < -1 || edge >= n)
    return refuse(why, field, edge,
                  "must be an edge of cell " + std::to_string(cell) +
                      " (0 to " + std::to_string(n - 1) +
                      "), or -1 for one cut away");
  if (edge < 0) return true;
  const Vec2 v = c[static_cast<std::size_t>(edge)];
  const Vec2 w = c.at_cyclic(static_cast<std::size_t>(edge), 1);
  const double off =
      std::max(distance_to_line(k.p, v, w), distance_to_line(k.q, v, w));
  if (off > p.skin + kContactOffsetTolerance * (length(w - v) + k.length()) +
                length_tolerance(p.domain))
    return refuse(why, field, edge,
                  "the contact's segment lies " + invalid_value_text(off) +
                      " m off edge " + std::to_string(edge) + " of cell " +
                      std::to_string(cell));
  return true;
}

bool check_contact(const Packing& p, std::size_t i, Invalid* why) {
  const Contact& k = p.contacts[i];
  const std::string field = at("contacts", i);
  const int n = static_cast<int>(p.cells.size());
  if (k.a < 0 || k.a >= n)
    return refuse(why, field + ".a", k.a, "must be a cell id");
  if (k.b < 0 || k.b >= n)
    return refuse(why, field + ".b", k.b, "must be a cell id");
  if (k.a == k.b) return refuse(why, field + ".b", k.b, "must differ from a");
  if (!check_point(p.domain, k.p, field + ".segment[0]", why) ||
      !check_point(p.domain, k.q, field + ".segment[1]", why))
    return false;
  return check_contact_edge(p, k, true, field + ".edge_a", why) &&
         check_contact_edge(p, k, false, field + ".edge_b", why);
}

double overlap_area(const ConvexPolygon& a, const ConvexPolygon& b) {
  ConvexPolygon x = a;
  for (std::size_t k = 0; k < b.size() && !x.empty(); ++k) {
    const Vec2 v = b[k], w = b.at_cyclic(k, 1);
    const Vec2 n{w.y - v.y, v.x - w.x};  // outward for a CCW polygon
    x = x.clipped(HalfPlane{n, dot(n, v)});
  }
  return x.empty() ? 0.0 : x.area();
}

bool check_overlaps(const Packing& p, Invalid* why) {
  const double solid = p.cell_area_sum();
  if (solid > p.domain.area() * (1 + 1e-9))
    return refuse(why, "cells", solid,
                  "total area exceeds the domain's " +
                      invalid_value_text(p.domain.area()) + " m2");
  std::vector<Rect> box;
  for (const ConvexPolygon& c : p.cells) box.push_back(c.bounding_box());
  std::vector<std::size_t> order(p.cells.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return box[i].x0 < box[j].x0;
  });
  for (std::size_t s = 0; s < order.size(); ++s) {
    const std::size_t i = order[s];
    for (std::size_t t = s + 1; t < order.size(); ++t) {
      const std::size_t j = order[t];
      if (box[j].x0 > box[i].x1) break;
      if (box[j].y0 > box[i].y1 || box[j].y1 < box[i].y0) continue;
      const double a = overlap_area(p.cells[i], p.cells[j]);
      const double smaller = std::min(p.cells[i].area(), p.cells[j].area());
      if (a > 1e-9 * smaller)
        return refuse(why, at("cells", std::max(i, j)) + ".vertices",
                      "overlaps cell " + std::to_string(std::min(i, j)) +
                          " by " + invalid_value_text(a) + " m2");
    }
  }
  return true;
}

}  // namespace

bool check_packing(const Packing& p, Invalid* why) {
  if (!check_header(p, why)) return false;
  for (std::size_t i = 0; i < p.cells.size(); ++i)
    if (!check_cell(p, i, why)) return false;
  for (std::size_t i = 0; i < p.contacts.size(); ++i)
    if (!check_contact(p, i, why)) return false;
  return check_overlaps(p, why);
}

}  // namespace rampart::packing
