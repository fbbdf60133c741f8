#include "rampart/packing/descriptors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rampart/packing/chamfer.hpp"

namespace rampart::packing {
namespace {

struct EdgeLine {
  Vec2 n;  // outward unit normal
  double b;
};

std::vector<EdgeLine> edge_lines(const ConvexPolygon& p) {
  std::vector<EdgeLine> lines;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2 e = p.at_cyclic(k, 1) - p[k];
    const double l = length(e);
    if (l == 0.0) continue;
    const Vec2 n{e.y / l, -e.x / l};
    lines.push_back({n, dot(n, p[k])});
  }
  return lines;
}

double det3(const double m[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Circle circle_from(Vec2 a, Vec2 b) {
  return {0.5 * (a + b), 0.5 * distance(a, b)};
}

Circle circle_from(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2.0 * cross(ab, ac);
  if (d == 0.0) {
    // Collinear: the widest pair spans the circle.
    Circle best = circle_from(a, b);
    for (const Circle& k : {circle_from(a, c), circle_from(b, c)})
      if (k.radius > best.radius) best = k;
    return best;
  }
  const double ab2 = dot(ab, ab), ac2 = dot(ac, ac);
  const Vec2 o{(ac.y * ab2 - ab.y * ac2) / d, (ab.x * ac2 - ac.x * ab2) / d};
  return {a + o, length(o)};
}

bool covers(const Circle& c, Vec2 p) {
  return distance(c.centre, p) <= c.radius * (1.0 + 1e-12) + 1e-300;
}

}  // namespace

Circle largest_inscribed_circle(const ConvexPolygon& polygon) {
  const std::vector<EdgeLine> lines = edge_lines(polygon);
  const std::size_t m = lines.size();
  Circle best;
  const double scale = std::sqrt(polygon.area());
  // The centre c and radius r with n_i.c + r = b_i on three edges; keep
  // the largest circle feasible for every edge.
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t k = j + 1; k < m; ++k) {
        const EdgeLine* l[3] = {&lines[i], &lines[j], &lines[k]};
        double a[3][3];
        for (int r = 0; r < 3; ++r)
          a[r][0] = l[r]->n.x, a[r][1] = l[r]->n.y, a[r][2] = 1.0;
        const double d = det3(a);
        if (std::abs(d) < 1e-12) continue;
        double sol[3];
        for (int col = 0; col < 3; ++col) {
          double t[3][3];
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) t[r][c] = c == col ? l[r]->b : a[r][c];
          sol[col] = det3(t) / d;
        }
        const Vec2 centre{sol[0], sol[1]};
        const double radius = sol[2];
        if (radius <= best.radius) continue;
        bool inside = true;
        for (const EdgeLine& e : lines)
          if (dot(e.n, centre) + radius > e.b + 1e-12 * scale) {
            inside = false;
            break;
          }
        if (inside) best = {centre, radius};
      }
  return best;
}

double inscribed_radius(const ConvexPolygon& polygon) {
  return largest_inscribed_circle(polygon).radius;
}

Circle smallest_enclosing_circle(const ConvexPolygon& polygon) {
  const std::vector<Vec2>& p = polygon.vertices();
  if (p.empty()) return {};
  // Iterative Welzl: expected linear time; vertex order is deterministic
  // and convex polygons are small, so no shuffle is needed for speed.
  Circle c{p[0], 0.0};
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (covers(c, p[i])) continue;
    c = {p[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (covers(c, p[j])) continue;
      c = circle_from(p[i], p[j]);
      for (std::size_t k = 0; k < j; ++k)
        if (!covers(c, p[k])) c = circle_from(p[i], p[j], p[k]);
    }
  }
  return c;
}

double circularity(const ConvexPolygon& polygon) {
  const double outer = smallest_enclosing_circle(polygon).radius;
  return outer > 0.0 ? inscribed_radius(polygon) / outer : 0.0;
}

double min_feret(const ConvexPolygon& polygon) {
  double best = std::numeric_limits<double>::infinity();
  for (const EdgeLine& e : edge_lines(polygon)) {
    double width = 0.0;
    for (const Vec2& v : polygon.vertices())
      width = std::max(width, e.b - dot(e.n, v));
    best = std::min(best, width);
  }
  return std::isfinite(best) ? best : 0.0;
}

double max_feret(const ConvexPolygon& polygon) {
  double best = 0.0;
  const auto& v = polygon.vertices();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j)
      best = std::max(best, distance(v[i], v[j]));
  return best;
}

double aspect_ratio(const ConvexPolygon& polygon) {
  double best_width = std::numeric_limits<double>::infinity();
  double length_along = 0.0;
  for (const EdgeLine& e : edge_lines(polygon)) {
    double width = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const Vec2 t{-e.n.y, e.n.x};
    for (const Vec2& v : polygon.vertices()) {
      width = std::max(width, e.b - dot(e.n, v));
      lo = std::min(lo, dot(t, v));
      hi = std::max(hi, dot(t, v));
    }
    if (width < best_width) {
      best_width = width;
      length_along = hi - lo;
    }
  }
  return best_width > 0.0 && std::isfinite(best_width)
             ? length_along / best_width
             : 0.0;
}

double circularity(const ParticleShape& s) {
  return s.kind == ShapeKind::kDisc ? 1.0 : circularity(s.polygon);
}
double min_feret(const ParticleShape& s) {
  return s.kind == ShapeKind::kDisc ? 2.0 * s.radius : min_feret(s.polygon);
}
double aspect_ratio(const ParticleShape& s) {
  return s.kind == ShapeKind::kDisc ? 1.0 : aspect_ratio(s.polygon);
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) throw std::invalid_argument("percentile of no values");
  std::sort(values.begin(), values.end());
  const double pos =
      std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] +
         (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

Grading grading(const std::vector<double>& d) {
  Grading g;
  g.d10 = percentile(d, 0.10);
  g.d30 = percentile(d, 0.30);
  g.d60 = percentile(d, 0.60);
  g.uniformity = g.d60 / g.d10;
  g.curvature = g.d30 * g.d30 / (g.d60 * g.d10);
  return g;
}

Grading grading(const ParticleList& particles) {
  std::vector<double> d;
  d.reserve(particles.size());
  for (const Particle& p : particles) d.push_back(min_feret(p.shape));
  return grading(d);
}

Grading grading(const Packing& packing) {
  std::vector<double> d;
  d.reserve(packing.cells.size());
  for (const ConvexPolygon& c : packing.cells) d.push_back(min_feret(c));
  return grading(d);
}

double void_ratio_in(const ParticleList& particles, const Rect& region) {
  double solid = 0.0;
  for (const Particle& p : particles) {
    if (p.shape.kind == ShapeKind::kDisc)
      solid += disc_rect_intersection_area(p.position, p.shape.radius, region);
    else
      solid += p.world_polygon().clipped(region).area();
  }
  return (region.area() - solid) / solid;
}

double void_ratio_in(const Packing& packing, const Rect& region) {
  double solid = 0.0;
  for (const ConvexPolygon& c : packing.cells)
    solid += c.clipped(region).area();
  return (region.area() - solid) / solid;
}

Rect AreaGrid::cell_rect(int i, int j) const {
  return {region.x0 + i * cell, region.y0 + j * cell,
          std::min(region.x1, region.x0 + (i + 1) * cell),
          std::min(region.y1, region.y0 + (j + 1) * cell)};
}

double AreaGrid::void_ratio(int i, int j) const {
  const double s = solid[static_cast<std::size_t>(j) * nx + i];
  return s > 0.0 ? (cell_rect(i, j).area() - s) / s
                 : std::numeric_limits<double>::infinity();
}

AreaGrid solid_area_grid(const ParticleList& particles, const Rect& region,
                         double cell) {
  AreaGrid g;
  g.region = region;
  g.cell = cell;
  // A region a whole number of cells wide is not given a sliver column
  // by rounding.
  g.nx = std::max(1, static_cast<int>(std::ceil(region.width() / cell - 1e-9)));
  g.ny =
      std::max(1, static_cast<int>(std::ceil(region.height() / cell - 1e-9)));
  g.solid.assign(static_cast<std::size_t>(g.nx) * g.ny, 0.0);
  auto column = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x - region.x0) / cell)), 0,
                      g.nx - 1);
  };
  auto row = [&](double y) {
    return std::clamp(static_cast<int>(std::floor((y - region.y0) / cell)), 0,
                      g.ny - 1);
  };
  for (const Particle& p : particles) {
    const bool disc = p.shape.kind == ShapeKind::kDisc;
    const ConvexPolygon polygon = disc ? ConvexPolygon() : p.world_polygon();
    Rect box{p.position.x, p.position.y, p.position.x, p.position.y};
    if (disc) {
      box = {p.position.x - p.shape.radius, p.position.y - p.shape.radius,
             p.position.x + p.shape.radius, p.position.y + p.shape.radius};
    } else {
      for (const Vec2& v : polygon.vertices()) {
        box.x0 = std::min(box.x0, v.x);
        box.y0 = std::min(box.y0, v.y);
        box.x1 = std::max(box.x1, v.x);
        box.y1 = std::max(box.y1, v.y);
      }
    }
    if (box.x1 <= region.x0 || box.x0 >= region.x1 || box.y1 <= region.y0 ||
        box.y0 >= region.y1)
      continue;
    for (int j = row(box.y0); j <= row(box.y1); ++j)
      for (int i = column(box.x0); i <= column(box.x1); ++i) {
        const Rect r = g.cell_rect(i, j);
        g.solid[static_cast<std::size_t>(j) * g.nx + i] +=
            disc ? disc_rect_intersection_area(p.position, p.shape.radius, r)
                 : polygon.clipped(r).area();
      }
  }
  return g;
}

PackingStatistics packing_statistics(const Packing& p) {
  PackingStatistics s;
  double circ = 0.0;
  for (const auto& cell : p.cells) circ += circularity(cell);
  const double n = static_cast<double>(p.cells.size());
  const double mean_area = p.cell_area_sum() / n;
  double var = 0.0;
  for (const auto& cell : p.cells)
    var += (cell.area() - mean_area) * (cell.area() - mean_area);
  s.cells = p.cells.size();
  s.contacts = p.contacts.size();
  s.domain_area = p.domain.area();
  s.cell_area_sum = p.cell_area_sum();
  s.void_ratio = void_ratio(p);
  s.mean_area = mean_area;
  s.area_cv = std::sqrt(var / n) / mean_area;
  s.mean_circularity = circ / n;
  s.grading = grading(p);
  return s;
}

}  // namespace rampart::packing
