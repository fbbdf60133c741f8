#include "figures/map_frame.hpp"

#include <algorithm>
#include <cmath>

namespace rampart::compare {

using nlohmann::json;

Frame frame_of(const json& snap, double d) {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  bool first = true;
  for (const json& p : snap.at("particles")) {
    const double x = p["position"][0].get<double>(),
                 y = p["position"][1].get<double>();
    if (first) {
      x0 = x1 = x;
      y0 = y1 = y;
      first = false;
    }
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  x0 = std::min(x0 - d, 0.0);
  y0 = std::min(y0 - d, 0.0);
  x1 += d;
  y1 += d;
  const double scale = 1200.0 / (x1 - x0);
  return {x0, y0, x1, y1, scale, 20};
}

double percentile95(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t k = (v.size() - 1) * 95 / 100;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

void draw_particle_outlines(cairo_t* cr, const json& snap, const Frame& f,
                            double d, double fill_alpha) {
  const double r = 0.5 * d * f.scale;
  cairo_set_line_width(cr, 0.4);
  for (const json& p : snap["particles"]) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, f.X(p["position"][0].get<double>()),
              f.Y(p["position"][1].get<double>()), r, 0, 2 * M_PI);
    cairo_set_source_rgba(cr, 1, 1, 1, fill_alpha);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_stroke(cr);
  }
}

void draw_base_and_title(cairo_t* cr, const Frame& f,
                         const std::string& title) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, f.X(f.x0), f.Y(0));
  cairo_line_to(cr, f.X(f.x1), f.Y(0));
  cairo_stroke(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, f.margin, f.height() - 8);
  cairo_show_text(cr, title.c_str());
  // The length scale.
  const double target = 0.1 * (f.x1 - f.x0);
  if (!(target > 0)) return;
  const double power = std::pow(10.0, std::floor(std::log10(target)));
  double bar = power;
  for (double m : {2.0, 5.0, 10.0})
    if (m * power <= target) bar = m * power;
  const double right = f.width() - f.margin, y = f.height() - 12;
  const double left = right - bar * f.scale;
  cairo_set_line_width(cr, 2.0);
  cairo_move_to(cr, left, y);
  cairo_line_to(cr, right, y);
  cairo_move_to(cr, left, y - 5);
  cairo_line_to(cr, left, y + 5);
  cairo_move_to(cr, right, y - 5);
  cairo_line_to(cr, right, y + 5);
  cairo_stroke(cr);
  char text[32];
  std::snprintf(text, sizeof text, "%g m", bar);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text, &e);
  cairo_move_to(cr, left - e.x_advance - 6, y + 4);
  cairo_show_text(cr, text);
}

void draw_map_legend(cairo_t* cr, const Frame& f,
                     const std::vector<MapLegendEntry>& entries) {
  if (entries.empty()) return;
  cairo_set_font_size(cr, 13);
  double widest = 0;
  for (const MapLegendEntry& e : entries) {
    cairo_text_extents_t t;
    cairo_text_extents(cr, e.label.c_str(), &t);
    widest = std::max(widest, t.x_advance);
  }
  const double w = widest + 50, h = 20.0 * entries.size() + 10;
  const double x = f.width() - f.margin - w, y = f.margin;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, x, y, w, h);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);
  double ly = y + 15;
  for (const MapLegendEntry& e : entries) {
    cairo_set_source_rgb(cr, e.r, e.g, e.b);
    if (e.mark == MapLegendEntry::Mark::kDisc) {
      cairo_arc(cr, x + 20, ly, 6, 0, 2 * M_PI);
      cairo_fill(cr);
    } else {
      const double dash[] = {8, 5};
      cairo_set_dash(cr, dash,
                     e.mark == MapLegendEntry::Mark::kDashedLine ? 2 : 0, 0);
      cairo_set_line_width(cr, 2.5);
      cairo_move_to(cr, x + 8, ly);
      cairo_line_to(cr, x + 34, ly);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x + 42, ly + 4);
    cairo_show_text(cr, e.label.c_str());
    ly += 20;
  }
}

}  // namespace rampart::compare
