#include "rampart/dlo/mechanism.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rampart::dlo {
namespace {

const char* kind_name(EdgeKind k) {
  switch (k) {
    case EdgeKind::kFree:
      return "free";
    case EdgeKind::kFixed:
      return "fixed";
    case EdgeKind::kSymmetry:
      return "symmetry";
    case EdgeKind::kMoving:
      return "moving";
  }
  return "?";
}

}  // namespace

Vec2 jump_of(const DloLine& l) {
  const Vec2 t = (1.0 / packing::distance(l.a, l.b)) * (l.b - l.a);
  return {l.shear * t.x - l.normal * t.y, l.shear * t.y + l.normal * t.x};
}

Vec2 velocity_at(const Problem&, const std::vector<DloLine>& lines, Vec2 at) {
  Vec2 v{0, 0};
  for (const DloLine& l : lines) {
    // Lines are stored with a.x <= b.x; vertical ones are never crossed.
    if (!(l.a.x < at.x && at.x < l.b.x)) continue;
    const double t = (at.x - l.a.x) / (l.b.x - l.a.x);
    const double y = l.a.y + t * (l.b.y - l.a.y);
    if (y < at.y) v = v + jump_of(l);
  }
  return v;
}

std::vector<VelocitySample> sample_velocities(const Problem& p,
                                              const std::vector<DloLine>& lines,
                                              int count) {
  const packing::Rect box = packing::ConvexPolygon(p.vertices).bounding_box();
  const double x0 = box.x0, x1 = box.x1, y0 = box.y0, y1 = box.y1;
  const double h = std::sqrt((x1 - x0) * (y1 - y0) / std::max(1, count));
  const int nx = std::max(1, static_cast<int>((x1 - x0) / h));
  const int ny = std::max(1, static_cast<int>((y1 - y0) / h));
  std::vector<VelocitySample> out;
  const std::size_t n = p.vertices.size();
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // Cell centres, nudged off the node lattice so no sample sits on a line
      // end.
      const Vec2 at{x0 + (i + 0.5 + 1e-3) * (x1 - x0) / nx,
                    y0 + (j + 0.5 + 1e-3) * (y1 - y0) / ny};
      bool inside = true;
      for (std::size_t k = 0; k < n && inside; ++k)
        inside = packing::cross(p.vertices[(k + 1) % n] - p.vertices[k],
                                at - p.vertices[k]) > 0.0;
      if (inside) out.push_back({at, velocity_at(p, lines, at)});
    }
  return out;
}

nlohmann::json mechanism_json(const Problem& p, const DloResult& r,
                              int samples) {
  using nlohmann::json;
  json doc{{"format", "rampart.mechanism"}, {"version", 1}};
  json domain = json::array(), edges = json::array();
  for (const Vec2& v : p.vertices) domain.push_back({v.x, v.y});
  for (const BoundaryEdge& e : p.edges) edges.push_back(kind_name(e.kind));
  doc["domain"] = domain;
  doc["edges"] = edges;
  doc["block_velocity"] = {p.block_velocity.x, p.block_velocity.y};
  json lines = json::array();
  for (const DloLine& l : r.mechanism)
    lines.push_back({{"a", {l.a.x, l.a.y}},
                     {"b", {l.b.x, l.b.y}},
                     {"shear", l.shear},
                     {"normal", l.normal},
                     {"edge", l.edge}});
  doc["lines"] = lines;
  json vs = json::array();
  for (const VelocitySample& s : sample_velocities(p, r.mechanism, samples))
    vs.push_back(
        {{"at", {s.at.x, s.at.y}}, {"velocity", {s.velocity.x, s.velocity.y}}});
  doc["velocity_samples"] = vs;
  return doc;
}

std::string mechanism_svg(const Problem& p, const DloResult& r) {
  const packing::Rect box = packing::ConvexPolygon(p.vertices).bounding_box();
  const double x0 = box.x0, x1 = box.x1, y0 = box.y0, y1 = box.y1;
  const double ppm = 900.0 / std::max(x1 - x0, y1 - y0), m = 20.0;
  auto X = [&](double x) { return m + (x - x0) * ppm; };
  auto Y = [&](double y) { return m + (y1 - y) * ppm; };
  double biggest = 0.0;
  for (const DloLine& l : r.mechanism)
    biggest = std::max(biggest, std::hypot(l.shear, l.normal));
  std::ostringstream s;
  s.precision(6);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
    << (x1 - x0) * ppm + 2 * m << "\" height=\"" << (y1 - y0) * ppm + 2 * m
    << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  const std::size_t n = p.vertices.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = p.vertices[k], b = p.vertices[(k + 1) % n];
    const EdgeKind kind = p.edges[k].kind;
    const char* colour = kind == EdgeKind::kMoving ? "#1f4fbf"
                         : kind == EdgeKind::kFree ? "#999999"
                                                   : "#000000";
    const double width = kind == EdgeKind::kMoving ? 5.0 : 2.0;
    s << "<line x1=\"" << X(a.x) << "\" y1=\"" << Y(a.y) << "\" x2=\"" << X(b.x)
      << "\" y2=\"" << Y(b.y) << "\" stroke=\"" << colour
      << "\" stroke-width=\"" << width << "\"/>\n";
  }
  s << "<g stroke=\"#c0392b\" stroke-linecap=\"round\">\n";
  for (const DloLine& l : r.mechanism) {
    const double w = 0.5 + 4.0 * std::hypot(l.shear, l.normal) / biggest;
    s << "<line x1=\"" << X(l.a.x) << "\" y1=\"" << Y(l.a.y) << "\" x2=\""
      << X(l.b.x) << "\" y2=\"" << Y(l.b.y) << "\" stroke-width=\"" << w
      << "\"/>\n";
  }
  s << "</g>\n</svg>\n";
  return s.str();
}

}  // namespace rampart::dlo
