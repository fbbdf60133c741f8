#include "rampart/compare/figures/field_maps.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figures/cairo_render.hpp"
#include "figures/map_frame.hpp"
#include "rampart/packing/delaunay.hpp"

namespace rampart::compare {
namespace {

using nlohmann::json;
using packing::Vec2;

Vec2 vec(const json& a) { return {a[0].get<double>(), a[1].get<double>()}; }

// Light yellow (t = 0) to dark brown (t = 1).
void void_colour(cairo_t* cr, double t) {
  t = std::clamp(t, 0.0, 1.0);
  cairo_set_source_rgb(cr, 1.0 - 0.55 * t, 0.97 - 0.72 * t, 0.80 - 0.75 * t);
}

std::string format(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A horizontal colour bar with its end values, bottom right above the
// title line.
void colour_bar(cairo_t* cr, const Frame& f, double lo, double hi) {
  const double w = 200, h = 10;
  const double x = f.width() - f.margin - w - 45, y = f.height() - 20;
  for (int i = 0; i < 100; ++i) {
    void_colour(cr, i / 99.0);
    cairo_rectangle(cr, x + i * w / 100, y, w / 100 + 0.5, h);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 11);
  cairo_move_to(cr, x - 40, y + h);
  cairo_show_text(cr, format("%.3f", lo).c_str());
  cairo_move_to(cr, x + w + 4, y + h);
  cairo_show_text(cr, format("%.3f", hi).c_str());
}

}  // namespace

std::vector<StrainTriangle> volumetric_strain_rates(const json& snapshot,
                                                    double max_edge) {
  const json& particles = snapshot.at("particles");
  std::vector<Vec2> at, velocity;
  for (const json& p : particles) {
    at.push_back(vec(p.at("position")));
    velocity.push_back(p.contains("velocity") ? vec(p["velocity"])
                                              : Vec2{0, 0});
  }
  std::vector<StrainTriangle> out;
  for (const std::array<int, 3>& t : packing::delaunay_triangles(at)) {
    const Vec2 p0 = at[t[0]], e1 = at[t[1]] - p0, e2 = at[t[2]] - p0;
    const Vec2 e3 = at[t[2]] - at[t[1]];
    if (std::max({std::hypot(e1.x, e1.y), std::hypot(e2.x, e2.y),
                  std::hypot(e3.x, e3.y)}) > max_edge)
      continue;
    const double det = e1.x * e2.y - e1.y * e2.x;
    if (!(std::abs(det) > 0)) continue;
    const Vec2 dv1 = velocity[t[1]] - velocity[t[0]],
               dv2 = velocity[t[2]] - velocity[t[0]];
    // L [e1 e2] = [dv1 dv2]; trace(L) = L_xx + L_yy.
    const double l_xx = (dv1.x * e2.y - dv2.x * e1.y) / det;
    const double l_yy = (dv2.y * e1.x - dv1.y * e2.x) / det;
    StrainTriangle s;
    s.particles = t;
    s.centroid = {p0.x + (e1.x + e2.x) / 3.0, p0.y + (e1.y + e2.y) / 3.0};
    s.area = 0.5 * std::abs(det);
    s.volumetric_rate = l_xx + l_yy;
    out.push_back(s);
  }
  return out;
}

std::string write_void_ratio_map(const json& snap, const FieldMapOptions& o,
                                 const std::filesystem::path& stem) {
  const Frame f = frame_of(snap, o.particle_size);
  const json& g = snap.at("void_ratio_grid");
  const int nx = g.at("nx").get<int>(), ny = g.at("ny").get<int>();
  const double x0 = g.at("x0").get<double>(), x1 = g.at("x1").get<double>(),
               cell = g.at("cell").get<double>();
  std::vector<double> values;
  for (const json& e : g.at("e"))
    if (e.is_number()) values.push_back(e.get<double>());
  const double lo =
      values.empty() ? 0.0 : *std::min_element(values.begin(), values.end());
  const double hi = std::max(lo + 1e-9, percentile95(values));
  const std::string title =
      !o.title.empty() ? o.title
                       : "local void ratio in cells of " +
                             format("%.3g", cell / o.particle_size) +
                             " particle sizes; d/H = " +
                             format("%g", snap.value("d_over_H", 0.0)) +
                             " (light: e = smallest, dark: 95th percentile)";
  return write_cairo_figure(stem, f.width(), f.height(), [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const json& e = g["e"][static_cast<std::size_t>(j) * nx + i];
        if (!e.is_number()) continue;
        void_colour(cr, (e.get<double>() - lo) / (hi - lo));
        const double cx0 = x0 + i * cell, cx1 = std::min(x1, cx0 + cell);
        cairo_rectangle(cr, f.X(cx0), f.Y(j * cell + cell),
                        (cx1 - cx0) * f.scale, cell * f.scale);
        cairo_fill(cr);
      }
    draw_particle_outlines(cr, snap, f, o.particle_size, 0.0);
    colour_bar(cr, f, lo, hi);
    draw_base_and_title(cr, f, title);
  });
}

std::string write_volumetric_strain_map(const json& snap,
                                        const FieldMapOptions& o,
                                        const std::filesystem::path& stem) {
  const Frame f = frame_of(snap, o.particle_size);
  const std::vector<StrainTriangle> tris =
      volumetric_strain_rates(snap, 2.5 * o.particle_size);
  std::vector<double> mags;
  for (const StrainTriangle& t : tris)
    mags.push_back(std::abs(t.volumetric_rate * o.time_step));
  const double m95 = percentile95(mags);
  const std::string title =
      !o.title.empty()
          ? o.title
          : "volumetric strain per time step (Delaunay of centroids); red "
            "dilation, blue contraction; full circle at |strain| = " +
                format("%.2g", m95) +
                "; d/H = " + format("%g", snap.value("d_over_H", 0.0));
  return write_cairo_figure(stem, f.width(), f.height(), [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw_particle_outlines(cr, snap, f, o.particle_size, 1.0);
    const double r_max = 0.6 * o.particle_size * f.scale;
    for (const StrainTriangle& t : tris) {
      const double strain = t.volumetric_rate * o.time_step;
      if (!(m95 > 0) || std::abs(strain) < 0.02 * m95) continue;
      const double r = r_max * std::sqrt(std::min(1.0, std::abs(strain) / m95));
      if (strain > 0)
        cairo_set_source_rgba(cr, 0.85, 0.1, 0.1, 0.75);
      else
        cairo_set_source_rgba(cr, 0.1, 0.2, 0.85, 0.75);
      cairo_new_sub_path(cr);
      cairo_arc(cr, f.X(t.centroid.x), f.Y(t.centroid.y), r, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    draw_base_and_title(cr, f, title);
  });
}

}  // namespace rampart::compare
