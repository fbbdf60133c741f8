#include "rampart/compare/figures/particle_map.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "figures/cairo_render.hpp"
#include "figures/map_frame.hpp"
#include "rampart/base/angles.hpp"

namespace rampart::compare {
namespace {

using nlohmann::json;

void spin_colour(cairo_t* cr, double s) {
  s = std::clamp(s, -1.0, 1.0);
  const double fade = 1.0 - std::abs(s);
  if (s >= 0)
    cairo_set_source_rgb(cr, 1.0, fade, fade);
  else
    cairo_set_source_rgb(cr, fade, fade, 1.0);
}

// What the map shows, for its legend: the colour scale and each line drawn.
std::vector<MapLegendEntry> legend_of(const ParticleMapOptions& o) {
  using Mark = MapLegendEntry::Mark;
  std::vector<MapLegendEntry> l;
  const auto fixed = [](double v, const char* format) {
    char text[48];
    std::snprintf(text, sizeof text, format, v);
    return std::string(text);
  };
  if (o.colour == ParticleColour::kRotation) {
    l.push_back({"rotated clockwise", 0.0, 0.0, 1.0, Mark::kDisc});
    l.push_back({"rotated anticlockwise", 1.0, 0.0, 0.0, Mark::kDisc});
  } else {
    l.push_back({"6 or more contacts", 0.0, 0.4, 0.0, Mark::kDisc});
  }
  if (o.mechanism.is_object() && o.mechanism.contains("lines"))
    l.push_back(
        {"DLO slip lines" +
             (o.phi_deg > 0 ? fixed(o.phi_deg, " at phi = %.1f") : "") +
             (std::isfinite(o.mechanism_K) ? fixed(o.mechanism_K, ", K = %.3f")
                                           : std::string()) +
             " (width: jump)",
         0.0, 0.55, 0.0, Mark::kLine});
  if (o.rankine_angle_deg > 0)
    l.push_back(
        {"Rankine rupture line" + fixed(o.rankine_angle_deg, ", %.1f deg"), 0.9,
         0.5, 0.0, Mark::kDashedLine});
  if (o.measured_angle_deg > 0)
    l.push_back(
        {"measured rupture line" + fixed(o.measured_angle_deg, ", %.1f deg"),
         0.75, 0.0, 0.75, Mark::kLine});
  return l;
}

void draw(const json& snap, const ParticleMapOptions& o, const Frame& f,
          cairo_t* cr) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  std::vector<double> rot;
  for (const json& p : snap["particles"])
    rot.push_back(std::abs(p["rotation"].get<double>()));
  const double scale = percentile95(std::move(rot));
  const double r = 0.5 * o.particle_size * f.scale;
  // Contact numbers: contacts with a positive normal force, per particle
  // (boundaries included, counted once per body pair by the recorder).
  std::map<int, int> contacts;
  if (o.colour == ParticleColour::kContactNumber)
    for (const json& c : snap["contacts"]) {
      if (!(c["normal_force"].get<double>() > 0)) continue;
      for (const char* side : {"a", "b"}) {
        const int id = c[side].get<int>();
        if (id >= 0) ++contacts[id];
      }
    }
  for (const json& p : snap["particles"]) {
    const double x = f.X(p["position"][0].get<double>()),
                 y = f.Y(p["position"][1].get<double>());
    if (o.colour == ParticleColour::kContactNumber) {
      const auto it = contacts.find(p["id"].get<int>());
      const double level =
          std::min(1.0, (it == contacts.end() ? 0 : it->second) / 6.0);
      cairo_set_source_rgb(cr, 1.0 - 0.9 * level, 1.0 - 0.5 * level,
                           1.0 - 0.9 * level);
    } else {
      spin_colour(cr, scale > 0 ? p["rotation"].get<double>() / scale : 0.0);
    }
    cairo_arc(cr, x, y, r, 0, 2 * M_PI);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 0.4);
    cairo_stroke(cr);
  }
  if (o.force_chains) {
    std::map<int, std::pair<double, double>> at;
    for (const json& p : snap["particles"])
      at[p["id"].get<int>()] = {p["position"][0].get<double>(),
                                p["position"][1].get<double>()};
    double fmax = 0;
    for (const json& c : snap["contacts"])
      if (c["a"].get<int>() >= 0 && c["b"].get<int>() >= 0)
        fmax = std::max(fmax, c["normal_force"].get<double>());
    cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 0.8);
    for (const json& c : snap["contacts"]) {
      const int a = c["a"].get<int>(), b = c["b"].get<int>();
      if (a < 0 || b < 0 || fmax <= 0) continue;
      const auto pa = at.find(a), pb = at.find(b);
      if (pa == at.end() || pb == at.end()) continue;
      cairo_set_line_width(cr,
                           0.2 + 3.0 * c["normal_force"].get<double>() / fmax);
      cairo_move_to(cr, f.X(pa->second.first), f.Y(pa->second.second));
      cairo_line_to(cr, f.X(pb->second.first), f.Y(pb->second.second));
      cairo_stroke(cr);
    }
  }
  if (o.arrows) {
    std::vector<double> mag;
    for (const json& p : snap["particles"])
      mag.push_back(std::hypot(p["displacement"][0].get<double>(),
                               p["displacement"][1].get<double>()));
    const double m95 = percentile95(std::move(mag));
    if (m95 > 0) {
      const double len = 1.5 * o.particle_size / m95;  // metres per metre
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 0.6);
      for (const json& p : snap["particles"]) {
        double dx = p["displacement"][0].get<double>(),
               dy = p["displacement"][1].get<double>();
        const double m = std::hypot(dx, dy);
        if (m < 0.05 * m95) continue;
        if (m > 2 * m95) {
          dx *= 2 * m95 / m;
          dy *= 2 * m95 / m;
        }
        const double x = p["position"][0].get<double>(),
                     y = p["position"][1].get<double>();
        cairo_move_to(cr, f.X(x), f.Y(y));
        cairo_line_to(cr, f.X(x + len * dx), f.Y(y + len * dy));
        cairo_stroke(cr);
      }
    }
  }
  if (o.mechanism.is_object() && o.mechanism.contains("lines")) {
    double jmax = 0;
    for (const json& l : o.mechanism["lines"])
      jmax = std::max(jmax, std::hypot(l["shear"].get<double>(),
                                       l["normal"].get<double>()));
    cairo_set_source_rgba(cr, 0.0, 0.55, 0.0, 0.9);
    for (const json& l : o.mechanism["lines"]) {
      const double j =
          std::hypot(l["shear"].get<double>(), l["normal"].get<double>());
      if (jmax <= 0 || j < 1e-6 * jmax) continue;
      cairo_set_line_width(cr, 0.8 + 3.5 * j / jmax);
      cairo_move_to(cr, f.X(l["a"][0].get<double>()),
                    f.Y(l["a"][1].get<double>()));
      cairo_line_to(cr, f.X(l["b"][0].get<double>()),
                    f.Y(l["b"][1].get<double>()));
      cairo_stroke(cr);
    }
  }
  if (o.measured_angle_deg > 0) {
    const double a = rad(o.measured_angle_deg);
    const double L = (f.x1 - f.x0) * 2;
    cairo_set_source_rgb(cr, 0.75, 0.0, 0.75);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, f.X(0), f.Y(o.toe_y));
    cairo_line_to(cr, f.X(L * std::cos(a)), f.Y(o.toe_y + L * std::sin(a)));
    cairo_stroke(cr);
  }
  if (o.rankine_angle_deg > 0) {
    const double a = rad(o.rankine_angle_deg);
    const double L = (f.x1 - f.x0) * 2;
    const double dash[] = {8, 5};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0.9, 0.5, 0.0);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, f.X(0), f.Y(o.toe_y));
    cairo_line_to(cr, f.X(L * std::cos(a)), f.Y(o.toe_y + L * std::sin(a)));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  draw_base_and_title(cr, f, o.title);
  draw_map_legend(cr, f, legend_of(o));
}

}  // namespace

double measured_rupture_angle_deg(const json& snap, double wall_displacement,
                                  double toe_y, double d) {
  std::map<long, double> lowest;  // column -> lowest moving centre
  for (const json& p : snap.at("particles")) {
    const double m = std::hypot(p["displacement"][0].get<double>(),
                                p["displacement"][1].get<double>());
    if (!(m > 0.5 * wall_displacement)) continue;
    const double x = p["position"][0].get<double>(),
                 y = p["position"][1].get<double>();
    if (x <= 0 || y < toe_y) continue;
    const long col = static_cast<long>(std::floor(x / d));
    const auto it = lowest.find(col);
    if (it == lowest.end() || y < it->second) lowest[col] = y;
  }
  double sxy = 0, sxx = 0;
  for (const auto& [col, y] : lowest) {
    const double x = (col + 0.5) * d;
    sxy += x * (y - toe_y);
    sxx += x * x;
  }
  if (!(sxx > 0)) return std::numeric_limits<double>::quiet_NaN();
  return deg(std::atan(sxy / sxx));
}

std::string write_particle_map(const json& snapshot,
                               const ParticleMapOptions& options,
                               const std::filesystem::path& stem) {
  const Frame f = frame_of(snapshot, options.particle_size);
  return write_cairo_figure(stem, f.width(), f.height(), [&](cairo_t* cr) {
    draw(snapshot, options, f, cr);
  });
}

}  // namespace rampart::compare
