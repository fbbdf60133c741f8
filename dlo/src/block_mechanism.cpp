#include "rampart/dlo/block_mechanism.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace rampart::dlo {
namespace {

nlohmann::json point(Vec2 v) { return nlohmann::json::array({v.x, v.y}); }

// Diverging colour for s in [-1, 1]: blue (-1) through white to red (1).
std::string spin_colour(double s) {
  s = std::clamp(s, -1.0, 1.0);
  const int fade = static_cast<int>(std::lround(255 * (1 - std::abs(s))));
  char buf[16];
  if (s >= 0)
    std::snprintf(buf, sizeof buf, "#ff%02x%02x", fade, fade);
  else
    std::snprintf(buf, sizeof buf, "#%02x%02xff", fade, fade);
  return buf;
}

}  // namespace

nlohmann::json block_mechanism_json(const BlockProblem& p,
                                    const BlockResult& r) {
  nlohmann::json blocks = nlohmann::json::array();
  for (std::size_t k = 0; k < p.blocks.size() && k < r.motion.size(); ++k)
    blocks.push_back({{"id", k},
                      {"centroid", point(p.blocks[k].centroid())},
                      {"velocity", point(r.motion[k].velocity)},
                      {"spin", r.motion[k].spin}});
  nlohmann::json interfaces = nlohmann::json::array();
  for (std::size_t i = 0; i < p.interfaces.size() && i < r.interfaces.size();
       ++i) {
    const BlockInterface& f = p.interfaces[i];
    const InterfaceResult& x = r.interfaces[i];
    interfaces.push_back({{"a", f.a},
                          {"b", f.b},
                          {"p", point(f.p)},
                          {"q", point(f.q)},
                          {"normal_force", x.normal_force},
                          {"shear_force", x.shear_force},
                          {"opening", x.opening},
                          {"sliding", x.sliding}});
  }
  return {{"format", "rampart.block-mechanism"},
          {"version", 1},
          {"lambda", r.lambda},
          {"driven_velocity", point(r.driven_velocity)},
          {"blocks", blocks},
          {"interfaces", interfaces}};
}

std::string block_mechanism_svg(const BlockProblem& p, const BlockResult& r) {
  double x0 = std::numeric_limits<double>::max(), y0 = x0;
  double x1 = -x0, y1 = -x0, area = 0.0;
  for (const ConvexPolygon& b : p.blocks) {
    for (std::size_t i = 0; i < b.size(); ++i) {
      x0 = std::min(x0, b[i].x);
      x1 = std::max(x1, b[i].x);
      y0 = std::min(y0, b[i].y);
      y1 = std::max(y1, b[i].y);
    }
    area += b.area();
  }
  const double size = std::sqrt(area / static_cast<double>(p.blocks.size()));
  const double margin = 2 * size;
  const double scale = 1200.0 / std::max(x1 - x0 + 2 * margin, 1e-12);
  auto X = [&](double x) { return (x - x0 + margin) * scale; };
  auto Y = [&](double y) { return (y1 - y + margin) * scale; };
  // Colours and arrows scale with the 95th percentile of |spin| and speed
  // over the moving blocks: a few blocks flicked off the surface at high
  // speed would otherwise shrink every other arrow to nothing.
  std::vector<double> spins, speeds;
  for (const BlockMotion& m : r.motion) {
    const double v = std::hypot(m.velocity.x, m.velocity.y);
    if (v > 1e-9) speeds.push_back(v);
    if (std::abs(m.spin) > 1e-12) spins.push_back(std::abs(m.spin));
  }
  auto p95 = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    const std::size_t k = (v.size() - 1) * 95 / 100;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
  };
  const double max_spin = p95(spins), max_speed = p95(speeds);
  char buf[256];
  std::string svg;
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" "
                "height=\"%.0f\">\n",
                X(x1) + margin * scale, Y(y0) + margin * scale);
  svg += buf;
  svg +=
      "<defs><marker id=\"head\" markerWidth=\"6\" markerHeight=\"6\" "
      "refX=\"5\" refY=\"3\" orient=\"auto\"><path d=\"M0,0 L6,3 L0,6 z\" "
      "fill=\"#000\"/></marker></defs>\n";
  for (std::size_t k = 0; k < p.blocks.size(); ++k) {
    const double s = (k < r.motion.size() && max_spin > 0)
                         ? r.motion[k].spin / max_spin
                         : 0.0;
    svg += "<polygon points=\"";
    const ConvexPolygon& b = p.blocks[k];
    for (std::size_t i = 0; i < b.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.2f,%.2f ", X(b[i].x), Y(b[i].y));
      svg += buf;
    }
    svg += "\" fill=\"" + spin_colour(s) +
           "\" stroke=\"#777\" stroke-width=\"0.5\"/>\n";
  }
  for (const BlockInterface& f : p.interfaces) {
    if (f.b >= 0) continue;
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
                  "stroke=\"%s\" stroke-width=\"2\"/>\n",
                  X(f.p.x), Y(f.p.y), X(f.q.x), Y(f.q.y),
                  f.b == kDrivenBody ? "#1f4fd0" : "#000");
    svg += buf;
  }
  if (max_speed > 0) {
    const double arrow = 2 * size / max_speed;
    for (std::size_t k = 0; k < r.motion.size(); ++k) {
      Vec2 v = r.motion[k].velocity;
      const double speed = std::hypot(v.x, v.y);
      if (speed < 1e-3 * max_speed) continue;
      if (speed > 2 * max_speed) v = (2 * max_speed / speed) * v;
      const Vec2 c = p.blocks[k].centroid();
      std::snprintf(buf, sizeof buf,
                    "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
                    "stroke=\"#000\" stroke-width=\"1\" "
                    "marker-end=\"url(#head)\"/>\n",
                    X(c.x), Y(c.y), X(c.x + arrow * v.x), Y(c.y + arrow * v.y));
      svg += buf;
    }
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace rampart::dlo
